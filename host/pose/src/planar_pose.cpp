// The two-branch planar pose: Kamata's closed form and the homography
// analysis's two candidates, LM refinement of both branches, choice by
// reprojection error and (when close) by a previous pose; see the header.
#include "coopnav/pose/planar_pose.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace coopnav::pose {
namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

constexpr double kMinDepth_m = 1e-9;
constexpr double kInitialLambda = 1e-3;
constexpr double kMaxLambda = 1e8;
constexpr double kConvergedDecrement = 1e-8;  // Gauss–Newton decrement below this fraction of the SSR: converged
constexpr double kConvergedStepSq = 1e-20;    // |xi|² below this: converged

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

bool all_finite(const ModelPoints& p, const ImagePoints& x) noexcept {
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    if (!p[i].allFinite() || !x[i].allFinite()) return false;
  }
  return true;
}

// Corner cross products c_i = e_i × e_{i+1} (e_i = q_{i+1} − q_i), the
// perimeter, and twice the signed area of the quadrilateral q_0..q_3.
struct QuadShape {
  std::array<double, 4> corner{};
  double perimeter = 0.0;
  double twice_area = 0.0;
};

QuadShape quad_shape(const std::array<Eigen::Vector2d, 4>& q) noexcept {
  QuadShape s;
  std::array<Eigen::Vector2d, 4> e;
  for (std::size_t i = 0; i < 4; ++i) {
    e[i] = q[(i + 1) % 4] - q[i];
    s.perimeter += e[i].norm();
    s.twice_area += cross2(q[i], q[(i + 1) % 4]);
  }
  for (std::size_t i = 0; i < 4; ++i) s.corner[i] = cross2(e[i], e[(i + 1) % 4]);
  return s;
}

// +1 or −1: the model's winding seen from +z; 0 if the model is unusable.
int model_winding(const ModelPoints& p, const PlanarPoseConfig& c) noexcept {
  std::array<Eigen::Vector2d, 4> q;
  for (std::size_t i = 0; i < 4; ++i) q[i] = p[i].head<2>();
  const QuadShape s = quad_shape(q);
  if (!(s.perimeter > 0.0)) return 0;
  for (const Eigen::Vector3d& v : p) {
    if (std::abs(v.z()) > c.p4p.max_model_plane_offset * s.perimeter) return 0;
  }
  const double tol = c.p4p.min_model_triangle_shape * s.perimeter * s.perimeter;
  const int sign = s.corner[0] > 0.0 ? 1 : -1;
  for (const double k : s.corner) {
    if (!(std::abs(k) > tol) || (k > 0.0 ? 1 : -1) != sign) return 0;
  }
  return sign;
}

// The image quadrilateral against the model's winding. Seen from the front
// (marker z towards the camera) the image's y axis points down while the
// marker's points up, so the image winding is the opposite of the model's.
PlanarPoseStatus check_image(const ImagePoints& x, int model_sign, const PlanarPoseConfig& c) noexcept {
  const QuadShape s = quad_shape(x);
  const double p2 = s.perimeter * s.perimeter;
  if (!(p2 > 0.0)) return PlanarPoseStatus::kEdgeOn;
  const double corner_tol = c.min_image_corner * p2;
  for (const double k : s.corner) {
    if (std::abs(k) >= corner_tol && (k > 0.0 ? 1 : -1) == model_sign) return PlanarPoseStatus::kVerticesOutOfOrder;
  }
  if (std::abs(s.twice_area) < c.min_image_area * p2) return PlanarPoseStatus::kEdgeOn;
  for (const double k : s.corner) {
    if (std::abs(k) < corner_tol) return PlanarPoseStatus::kVerticesCollinear;
  }
  return PlanarPoseStatus::kOk;
}

// Normal equations of the reprojection residuals at (R, t) for z = 0 model points.
struct Normal {
  Matrix6d H = Matrix6d::Zero();
  Vector6d g = Vector6d::Zero();
  double ssr = 0.0;
};

// False if a point is at depth <= kMinDepth_m (then `n` is unspecified).
bool evaluate(const ModelPoints& p, const ImagePoints& x, const Eigen::Matrix3d& R, const Eigen::Vector3d& t,
              Normal& n) noexcept {
  n.H.setZero();
  n.g.setZero();
  n.ssr = 0.0;
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    const Eigen::Vector3d Rp = R.col(0) * p[i].x() + R.col(1) * p[i].y();
    const Eigen::Vector3d q = Rp + t;
    if (!(q.z() > kMinDepth_m)) return false;
    const double iz = 1.0 / q.z();
    const double u = q.x() * iz, v = q.y() * iz;
    const Eigen::Vector2d r(u - x[i].x(), v - x[i].y());
    n.ssr += r.squaredNorm();
    // d(u, v)/dq, then d q / d(ω, v) = [−[R·p]x, I] for R <- exp(ω)·R,
    // t <- t + v: a row a of d/dq gives a·(−[R·p]x) = (R·p × a)ᵀ.
    const Eigen::Vector3d du(iz, 0.0, -u * iz), dv(0.0, iz, -v * iz);
    Eigen::Matrix<double, 2, 6> J;
    J.block<1, 3>(0, 0) = Rp.cross(du).transpose();
    J.block<1, 3>(0, 3) = du.transpose();
    J.block<1, 3>(1, 0) = Rp.cross(dv).transpose();
    J.block<1, 3>(1, 3) = dv.transpose();
    n.H.noalias() += J.transpose() * J;
    n.g.noalias() += J.transpose() * r;
  }
  return true;
}

// Rodrigues: exp([w]x).
Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w) noexcept {
  const double th2 = w.squaredNorm();
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  double a, b;  // sin θ / θ, (1 − cos θ) / θ²
  if (th2 < 1e-12) {
    a = 1.0 - th2 / 6.0;
    b = 0.5 - th2 / 24.0;
  } else {
    const double th = std::sqrt(th2);
    a = std::sin(th) / th;
    b = (1.0 - std::cos(th)) / th2;
  }
  return Eigen::Matrix3d::Identity() + a * W + b * (W * W);
}

struct Candidate {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  double ssr = std::numeric_limits<double>::infinity();
  bool valid = false;
  Normal n{};  // normal equations at (R, t) once refined
};

// Levenberg–Marquardt (Marquardt's diagonal scaling) on R <- exp(ω)·R,
// t <- t + v. Converged when the Gauss–Newton decrement gᵀH⁻¹g — the SSR
// decrease the *undamped* linear model predicts at the current pose — is
// below kConvergedDecrement of the SSR, or at the cap. (Testing the damped
// step's predicted decrease instead stopped early after a rejected step,
// when the grown damping shrinks the step, up to 0.9 mm short of the minimum
// in tests/bench/bench_p4p.cpp's views.) On return c.n holds the normal
// equations at c's pose. Returns iterations used.
int refine(const ModelPoints& p, const ImagePoints& x, Candidate& c, int max_iterations) noexcept {
  if (!evaluate(p, x, c.R, c.t, c.n)) {
    c.valid = false;
    return 0;
  }
  c.ssr = c.n.ssr;
  c.valid = true;
  double lambda = kInitialLambda;
  int it = 0;
  bool moved = true;  // the pose changed since the last convergence test
  Normal trial;
  while (it < max_iterations) {
    if (moved) {
      const Eigen::LLT<Matrix6d> llt(c.n.H);
      if (llt.info() == Eigen::Success) {
        const double decrement = c.n.g.dot(llt.solve(c.n.g));
        if (!(decrement > kConvergedDecrement * c.ssr)) break;
      }
      moved = false;
    }
    ++it;
    Matrix6d A = c.n.H;
    A.diagonal() *= 1.0 + lambda;
    const Vector6d xi = -A.llt().solve(c.n.g);
    if (!xi.allFinite() || xi.squaredNorm() < kConvergedStepSq) break;
    const Eigen::Matrix3d R = so3_exp(xi.head<3>()) * c.R;
    const Eigen::Vector3d t = c.t + xi.tail<3>();
    if (evaluate(p, x, R, t, trial) && trial.ssr <= c.ssr) {
      c.R = R;
      c.t = t;
      c.ssr = trial.ssr;
      c.n = trial;
      moved = true;
      lambda = std::max(lambda * 0.1, 1e-12);
    } else {
      lambda *= 10.0;
      if (lambda > kMaxLambda) break;
    }
  }
  return it;
}

// The homography x ~ H·(X, Y, 1) through the four correspondences (h33 = 1,
// an 8x8 linear system). False if singular.
bool four_point_homography(const ModelPoints& p, const ImagePoints& x, Eigen::Matrix3d& H) noexcept {
  Eigen::Matrix<double, 8, 8> A;
  Eigen::Matrix<double, 8, 1> b;
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    const double X = p[i].x(), Y = p[i].y(), u = x[i].x(), v = x[i].y();
    const auto r = static_cast<Eigen::Index>(2 * i);
    A.row(r) << X, Y, 1.0, 0.0, 0.0, 0.0, -u * X, -u * Y;
    A.row(r + 1) << 0.0, 0.0, 0.0, X, Y, 1.0, -v * X, -v * Y;
    b(r) = u;
    b(r + 1) = v;
  }
  const Eigen::PartialPivLU<Eigen::Matrix<double, 8, 8>> lu(A);
  const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
  H << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  return H.allFinite();
}

// t minimising the algebraic error of x_i ~ R·p_i + t (8 linear equations, 3 unknowns).
bool translation_given_rotation(const ModelPoints& p, const ImagePoints& x, const Eigen::Matrix3d& R,
                                Eigen::Vector3d& t) noexcept {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    const Eigen::Vector3d q = R * p[i];
    // t_x − u·t_z = u·q_z − q_x ; t_y − v·t_z = v·q_z − q_y
    const Eigen::Vector3d a1(1.0, 0.0, -x[i].x()), a2(0.0, 1.0, -x[i].y());
    N.noalias() += a1 * a1.transpose() + a2 * a2.transpose();
    r += a1 * (x[i].x() * q.z() - q.x()) + a2 * (x[i].y() * q.z() - q.y());
  }
  t = N.ldlt().solve(r);
  return t.allFinite();
}

// The two candidate rotations from the homography's first-order behaviour at
// the marker origin. Let c be the origin's image, v = (c, 1)/|(c, 1)| its ray
// and Rv the rotation taking the camera's z axis onto v (columns a1, a2, v).
// In Rv's frame the marker origin is at depth d on the z axis and, to first
// order, a marker-plane displacement (X, Y) moves the image point in that
// frame by (1/d)·Q·(X, Y), Q the top-left 2x2 block of R' = Rvᵀ·R. The
// camera's image relates to that frame's by the homography Rv, whose 2x2
// Jacobian at the origin is M (columns (a_k,xy − c·a_k,z)/v_z), so
// Q/d = M⁻¹·J with J the 2x2 Jacobian of H at the origin. The 2x2 block of a
// rotation has largest singular value 1, which fixes d; its columns' third
// components (b1, b2) follow from unit length and orthogonality up to one
// common sign — the two candidates. Translations by translation_given_rotation.
// False if the view is degenerate for this construction.
bool analytic_pair(const ModelPoints& p, const ImagePoints& x, std::array<Eigen::Matrix3d, 2>& R,
                   std::array<Eigen::Vector3d, 2>& t) noexcept {
  Eigen::Matrix3d H;
  if (!four_point_homography(p, x, H)) return false;
  // The marker origin's image and the Jacobian there (h33 = 1).
  const Eigen::Vector2d c(H(0, 2), H(1, 2));
  Eigen::Matrix2d J;
  J << H(0, 0) - c.x() * H(2, 0), H(0, 1) - c.x() * H(2, 1), H(1, 0) - c.y() * H(2, 0), H(1, 1) - c.y() * H(2, 1);
  const Eigen::Vector3d v = Eigen::Vector3d(c.x(), c.y(), 1.0).normalized();
  const double k = 1.0 / (1.0 + v.z());
  Eigen::Matrix3d Rv;  // the rotation about e_z × v taking e_z onto v
  Rv << 1.0 - v.x() * v.x() * k, -v.x() * v.y() * k, v.x(), -v.x() * v.y() * k, 1.0 - v.y() * v.y() * k, v.y(), -v.x(),
      -v.y(), v.z();
  Eigen::Matrix2d M;
  for (int col = 0; col < 2; ++col) M.col(col) = (Rv.col(col).head<2>() - c * Rv(2, col)) / v.z();
  const double det_M = M.determinant();
  if (!(std::abs(det_M) > 1e-12)) return false;
  const Eigen::Matrix2d B = M.inverse() * J;
  // Largest singular value of B.
  const double f2 = B.squaredNorm(), det_B = B.determinant();
  const double sigma_max = std::sqrt(0.5 * (f2 + std::sqrt(std::max(0.0, f2 * f2 - 4.0 * det_B * det_B))));
  if (!(sigma_max > 0.0)) return false;
  const Eigen::Matrix2d Q = B / sigma_max;
  const double n1 = Q.col(0).squaredNorm(), n2 = Q.col(1).squaredNorm(), dot = Q.col(0).dot(Q.col(1));
  double b1, b2;  // b1·b2 = −dot; the larger from unit length, the other from orthogonality
  if (n1 <= n2) {
    b1 = std::sqrt(std::max(0.0, 1.0 - n1));
    b2 = b1 > 1e-9 ? -dot / b1 : std::sqrt(std::max(0.0, 1.0 - n2));
  } else {
    b2 = std::sqrt(std::max(0.0, 1.0 - n2));
    b1 = b2 > 1e-9 ? -dot / b2 : std::sqrt(std::max(0.0, 1.0 - n1));
  }
  for (std::size_t s = 0; s < 2; ++s) {
    const double sign = s == 0 ? 1.0 : -1.0;
    Eigen::Vector3d r1(Q(0, 0), Q(1, 0), sign * b1), r2(Q(0, 1), Q(1, 1), sign * b2);
    r1.normalize();
    r2 = (r2 - r1.dot(r2) * r1).normalized();  // Gram–Schmidt against rounding
    Eigen::Matrix3d Rp;
    Rp.col(0) = r1;
    Rp.col(1) = r2;
    Rp.col(2) = r1.cross(r2);
    R[s] = Rv * Rp;
    if (!R[s].allFinite() || !translation_given_rotation(p, x, R[s], t[s])) return false;
  }
  return true;
}

// ln det(JᵀJ) at a refined candidate: with a flat prior on the pose, the
// Laplace approximation of a minimum's evidence is
// exp(−SSR/2σ²)·det(JᵀJ/σ²)^(−1/2), so −2 ln(evidence) = SSR/σ² + ln det(JᵀJ)
// + a constant common to both candidates.
double log_det_information(const Candidate& c) noexcept {
  const Eigen::LLT<Matrix6d> llt(c.n.H);
  if (llt.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) noexcept {
  const double c = std::clamp(((a.transpose() * b).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c);
}

Eigen::Vector3d model_centroid(const ModelPoints& p) noexcept { return (p[0] + p[1] + p[2] + p[3]) / 4.0; }

Eigen::Isometry3d to_isometry(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = t;
  return T;
}

PlanarPoseStatus fail(PlanarPoseResult& out, PlanarPoseStatus s, PlanarPoseCounters* counters) noexcept {
  const P4PStatus p4p = out.p4p_status;
  out = PlanarPoseResult{};
  out.status = s;
  out.p4p_status = p4p;
  if (counters != nullptr) counters->count(out);
  return s;
}

}  // namespace

const char* to_string(PlanarPoseStatus s) noexcept {
  switch (s) {
    case PlanarPoseStatus::kOk: return "ok";
    case PlanarPoseStatus::kNonFiniteInput: return "non-finite input";
    case PlanarPoseStatus::kModelDegenerate: return "model not a convex quadrilateral in z = 0";
    case PlanarPoseStatus::kEdgeOn: return "marker seen edge-on";
    case PlanarPoseStatus::kVerticesCollinear: return "three image vertices collinear";
    case PlanarPoseStatus::kVerticesOutOfOrder: return "image vertices out of order";
    case PlanarPoseStatus::kSeedFailed: return "Kamata's P4P failed from every vertex";
    case PlanarPoseStatus::kRefineFailed: return "refinement failed";
  }
  return "unknown";
}

void PlanarPoseCounters::count(const PlanarPoseResult& r) noexcept {
  ++by_status[static_cast<std::size_t>(r.status)];
  if (r.status != PlanarPoseStatus::kOk) return;
  if (r.branch == PoseBranch::kFlipped) ++flipped_chosen;
  if (r.close) ++close;
  if (r.decision == BranchDecision::kClosePrevious) ++decided_by_previous;
  if (r.decision == BranchDecision::kSingle) ++single;
  if (r.seed == PoseSeed::kKamata) ++kamata_seeded;
}

Eigen::Isometry3d flipped_planar_pose(const ModelPoints& p, const Eigen::Isometry3d& T) noexcept {
  const Eigen::Vector3d c = T * model_centroid(p);
  const double norm = c.norm();
  if (!(norm > 0.0)) return T;
  const Eigen::Vector3d v = c / norm;
  const Eigen::Matrix3d S = Eigen::Matrix3d::Identity() - 2.0 * v * v.transpose();  // S_v
  Eigen::Matrix3d R = S * T.linear();
  R.col(2) = -R.col(2);  // · diag(1, 1, −1)
  // Rotate about the centre so the centre stays where it was.
  return to_isometry(R, c - R * model_centroid(p));
}

PlanarPoseStatus solve_planar_pose(const ModelPoints& p, const ImagePoints& x,
                                   const Eigen::Isometry3d* previous_T_camera_marker, const PlanarPoseConfig& config,
                                   PlanarPoseResult& out, PlanarPoseCounters* counters) noexcept {
  out.p4p_status = P4PStatus::kOk;
  if (!all_finite(p, x)) return fail(out, PlanarPoseStatus::kNonFiniteInput, counters);
  const int model_sign = model_winding(p, config);
  if (model_sign == 0) return fail(out, PlanarPoseStatus::kModelDegenerate, counters);
  if (const PlanarPoseStatus s = check_image(x, model_sign, config); s != PlanarPoseStatus::kOk) {
    return fail(out, s, counters);
  }

  // 1. Kamata's closed form from vertex 0 (else 1, 2, 3 as P0: the same pose,
  // relabelled points).
  Candidate kamata;
  {
    Eigen::Isometry3d T_kamata = Eigen::Isometry3d::Identity();
    bool seeded = false;
    for (std::size_t shift = 0; shift < kP4PPointCount && !seeded && config.kamata_seed; ++shift) {
      ModelPoints ps;
      ImagePoints xs;
      for (std::size_t i = 0; i < kP4PPointCount; ++i) {
        ps[i] = p[(i + shift) % kP4PPointCount];
        xs[i] = x[(i + shift) % kP4PPointCount];
      }
      const P4PStatus st = solve_kamata_p4p(ps, xs, T_kamata, config.p4p);
      if (shift == 0) out.p4p_status = st;
      seeded = st == P4PStatus::kOk;
    }
    Normal n;
    if (seeded && evaluate(p, x, T_kamata.linear(), T_kamata.translation(), n)) {
      kamata = Candidate{T_kamata.linear(), T_kamata.translation(), n.ssr, true};
    }
  }

  // 2–3. The two candidates of the homography analysis; the one nearer
  // Kamata's pose is the seed branch, started from Kamata's pose if that
  // reprojects better.
  Candidate a, b;
  std::array<Eigen::Matrix3d, 2> R_pair;
  std::array<Eigen::Vector3d, 2> t_pair;
  Normal n;
  if (config.homography_seed && analytic_pair(p, x, R_pair, t_pair)) {
    if (evaluate(p, x, R_pair[0], t_pair[0], n)) a = Candidate{R_pair[0], t_pair[0], n.ssr, true};
    if (evaluate(p, x, R_pair[1], t_pair[1], n)) b = Candidate{R_pair[1], t_pair[1], n.ssr, true};
  }
  if (kamata.valid) {
    // Kamata's branch is "a" (PoseBranch::kSeed): swap so that a is the pair member nearer it.
    if (b.valid && (!a.valid || b.R.col(2).dot(kamata.R.col(2)) > a.R.col(2).dot(kamata.R.col(2)))) std::swap(a, b);
    if (!a.valid || kamata.ssr < a.ssr) {
      a = kamata;
      out.seed = PoseSeed::kKamata;
    } else {
      out.seed = PoseSeed::kHomography;
    }
  } else {
    out.seed = PoseSeed::kHomography;
    if (!a.valid) std::swap(a, b);
  }
  if (!a.valid) return fail(out, PlanarPoseStatus::kSeedFailed, counters);

  // 4. Refine both.
  int iterations = refine(p, x, a, config.seed_iterations);
  if (!a.valid || !a.R.allFinite() || !a.t.allFinite() || !std::isfinite(a.ssr)) {
    return fail(out, PlanarPoseStatus::kRefineFailed, counters);
  }
  // No second candidate from the analysis: flip the refined first one.
  if (!b.valid) {
    const Eigen::Isometry3d T_flip = flipped_planar_pose(p, to_isometry(a.R, a.t));
    b = Candidate{T_flip.linear(), T_flip.translation()};
  }
  iterations += refine(p, x, b, config.flip_iterations);
  const bool b_usable = b.valid && b.R.allFinite() && b.t.allFinite() && std::isfinite(b.ssr) &&
                        rotation_angle_between(a.R, b.R) > config.distinct_rotation_rad;

  // 5. Choose.
  const double sigma2 = config.vertex_sigma * config.vertex_sigma;
  const Candidate* chosen = &a;
  const Candidate* other = &a;
  out.branch = PoseBranch::kSeed;
  out.decision = BranchDecision::kSingle;
  out.close = false;
  double score_a = 0.0, score_b = 0.0;  // −2 ln(evidence) up to a common constant (SSR alone if σ = 0)
  if (b_usable) {
    const double inv_sigma2 = sigma2 > 0.0 ? 1.0 / sigma2 : 1.0;
    score_a = a.ssr * inv_sigma2;
    score_b = b.ssr * inv_sigma2;
    if (config.volume_term && sigma2 > 0.0) {
      score_a += log_det_information(a);
      score_b += log_det_information(b);
    }
    const bool b_better = score_b < score_a;
    chosen = b_better ? &b : &a;
    other = b_better ? &a : &b;
    out.close = sigma2 > 0.0 && std::abs(score_b - score_a) < config.close_chi2;
    out.decision = out.close ? BranchDecision::kCloseReprojection : BranchDecision::kReprojection;
    if (out.close && previous_T_camera_marker != nullptr && previous_T_camera_marker->matrix().allFinite()) {
      out.decision = BranchDecision::kClosePrevious;
      const Eigen::Vector3d n_prev = previous_T_camera_marker->linear().col(2);
      if (other->R.col(2).dot(n_prev) > chosen->R.col(2).dot(n_prev)) std::swap(chosen, other);
    }
    out.branch = chosen == &b ? PoseBranch::kFlipped : PoseBranch::kSeed;
  }

  // 6. Covariance at the chosen optimum.
  const Eigen::LLT<Matrix6d> llt(chosen->n.H);
  if (llt.info() != Eigen::Success) return fail(out, PlanarPoseStatus::kRefineFailed, counters);
  const Matrix6d cov = sigma2 * llt.solve(Matrix6d::Identity());
  if (!cov.allFinite()) return fail(out, PlanarPoseStatus::kRefineFailed, counters);

  out.status = PlanarPoseStatus::kOk;
  out.T_camera_marker = to_isometry(chosen->R, chosen->t);
  out.T_alternative = to_isometry(other->R, other->t);
  out.rms = std::sqrt(chosen->ssr / static_cast<double>(kP4PPointCount));
  out.rms_alternative = std::sqrt(other->ssr / static_cast<double>(kP4PPointCount));
  out.delta_chi2 = chosen == other ? 0.0 : (chosen == &a ? score_b - score_a : score_a - score_b);
  out.covariance = 0.5 * (cov + cov.transpose());
  out.iterations = iterations;
  if (counters != nullptr) counters->count(out);
  return PlanarPoseStatus::kOk;
}

}  // namespace coopnav::pose
