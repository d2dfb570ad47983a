// Kamata's P4P, thesis §2.6. Symbols follow the thesis: ATR, CTB, BTA, a_ij,
// b1..b9, c_ij; the ideal-position image coordinates (thesis: Bx_i, By_i) are
// Bx[i], By[i]. See the header for the k = -1 sign convention.
#include "coopnav/pose/kamata_p4p.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

namespace coopnav::pose {
namespace {

// The thesis's focal length k for normalised coordinates of a camera looking
// along +z (see the header): J = -k·B/Bz = B/Bz, image point (x, y) = ray (x, y, -k).
constexpr double kThesisFocal = -1.0;

bool all_finite(const ModelPoints& p, const ImagePoints& x) noexcept {
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    if (!p[i].allFinite() || !x[i].allFinite()) return false;
  }
  return true;
}

constexpr std::array<std::array<std::size_t, 3>, 4> kTriples{{{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}};

double longest_side_m(const ModelPoints& p) noexcept {
  double longest = 0.0;
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    for (std::size_t j = i + 1; j < kP4PPointCount; ++j) longest = std::max(longest, (p[i] - p[j]).norm());
  }
  return longest;
}

P4PStatus check_model(const ModelPoints& p, const P4PTolerances& tol) noexcept {
  const double side_m = longest_side_m(p);
  if (!(side_m > 0.0)) return P4PStatus::kModelCollinear;
  for (const auto& t : kTriples) {
    const double twice_area = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm();
    if (twice_area / (side_m * side_m) < tol.min_model_triangle_shape) return P4PStatus::kModelCollinear;
  }
  const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]).normalized();
  if (std::abs(n.dot(p[3] - p[0])) / side_m > tol.max_model_plane_offset) return P4PStatus::kModelNotPlanar;
  return P4PStatus::kOk;
}

bool image_edge_on(const ImagePoints& x, const P4PTolerances& tol) noexcept {
  std::array<Eigen::Vector3d, kP4PPointCount> r;
  for (std::size_t i = 0; i < kP4PPointCount; ++i) r[i] = Eigen::Vector3d(x[i].x(), x[i].y(), 1.0).normalized();
  double max_volume = 0.0;
  for (const auto& t : kTriples) {
    max_volume = std::max(max_volume, std::abs(r[t[0]].dot(r[t[1]].cross(r[t[2]]))));
  }
  return max_volume < tol.min_image_ray_volume;
}

// ATR: the marker points in standard position (Eq. 2.35–2.51).
Eigen::Matrix4d compute_ATR(const ModelPoints& R) noexcept {
  const double dx10 = R[1].x() - R[0].x(), dy10 = R[1].y() - R[0].y(), dz10 = R[1].z() - R[0].z();
  const double dx20 = R[2].x() - R[0].x(), dy20 = R[2].y() - R[0].y(), dz20 = R[2].z() - R[0].z();
  // atan2 picks the quadrant that puts P1 on +x and P2 on +y (the thesis's tan^-1).
  const double theta = (dy10 == 0.0 && dx10 == 0.0) ? 0.0 : std::atan2(dy10, dx10);  // Eq. 2.35
  const double ct = std::cos(theta), st = std::sin(theta);
  const double beta = std::atan2(-dz10, dx10 * ct + dy10 * st);  // Eq. 2.36
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double alpha = std::atan2((dx20 * ct + dy20 * st) * sb + dz20 * cb, -dx20 * st + dy20 * ct);  // Eq. 2.37
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double Rx0 = R[0].x(), Ry0 = R[0].y(), Rz0 = R[0].z();

  Eigen::Matrix4d A;
  A(0, 0) = cb * ct;                                         // Eq. 2.38
  A(0, 1) = cb * st;                                         // Eq. 2.39
  A(0, 2) = -sb;                                             // Eq. 2.40
  A(0, 3) = -Rx0 * cb * ct - Ry0 * cb * st + Rz0 * sb;       // Eq. 2.41
  A(1, 0) = -ca * st + sa * sb * ct;                         // Eq. 2.42
  A(1, 1) = ca * ct + sa * sb * st;                          // Eq. 2.43
  A(1, 2) = sa * cb;                                         // Eq. 2.44
  A(1, 3) = -Rx0 * A(1, 0) - Ry0 * A(1, 1) - Rz0 * A(1, 2);  // Eq. 2.45
  A(2, 0) = sa * st + ca * sb * ct;                          // Eq. 2.46
  A(2, 1) = -sa * ct + ca * sb * st;                         // Eq. 2.47
  A(2, 2) = ca * cb;                                         // Eq. 2.48
  A(2, 3) = -Rx0 * A(2, 0) - Ry0 * A(2, 1) - Rz0 * A(2, 2);  // Eq. 2.49
  A(3, 0) = A(3, 1) = A(3, 2) = 0.0;                         // Eq. 2.50
  A(3, 3) = 1.0;                                             // Eq. 2.51
  return A;
}

// CTB: the ideal camera, P0's image at the origin and P1's on +x (Eq. 2.52–2.55).
Eigen::Matrix4d compute_CTB(const ImagePoints& I) noexcept {
  const double k = kThesisFocal;
  const double Ix0 = I[0].x(), Iy0 = I[0].y(), Ix1 = I[1].x(), Iy1 = I[1].y();
  const double phi = std::atan(-Ix0 / k);  // Eq. 2.52
  const double cf = std::cos(phi), sf = std::sin(phi);
  const double omega = std::atan(Iy0 * cf / k);  // Eq. 2.53
  const double cw = std::cos(omega), sw = std::sin(omega);
  // Eq. 2.54; atan2 picks the quadrant that puts P1's ideal image on +x.
  const double rho = std::atan2(Iy1 * cw + Ix1 * sf * sw - k * cf * sw, Ix1 * cf + k * sf);
  const double cr = std::cos(rho), sr = std::sin(rho);

  Eigen::Matrix4d C;  // Eq. 2.55
  C << cf * cr + sf * sw * sr, -cf * sr + sf * sw * cr, sf * cw, 0.0, cw * sr, cw * cr, -sw, 0.0,
      -sf * cr + cf * sw * sr, sf * sr + cf * sw * cr, cf * cw, 0.0, 0.0, 0.0, 0.0, 1.0;
  return C;
}

}  // namespace

const char* to_string(P4PStatus s) noexcept {
  switch (s) {
    case P4PStatus::kOk: return "ok";
    case P4PStatus::kNonFiniteInput: return "non-finite input";
    case P4PStatus::kModelCollinear: return "three model points collinear";
    case P4PStatus::kModelNotPlanar: return "model points not coplanar";
    case P4PStatus::kMarkerEdgeOn: return "marker seen edge-on";
    case P4PStatus::kDegenerateB9: return "b9 ~ 0 (degenerate view)";
    case P4PStatus::kFieldOfViewTooWide: return "image rays more than 90 degrees apart";
    case P4PStatus::kPointBehindCamera: return "model point behind the camera";
  }
  return "unknown";
}

Eigen::Matrix3d orthonormalize_rotation(const Eigen::Matrix3d& m) noexcept {
  // Eq. 4.1: R = U D V^T; Eq. 4.2: D := I.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU();
  const Eigen::Matrix3d& V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0.0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

P4PStatus solve_kamata_p4p(const ModelPoints& p_marker_m, const ImagePoints& xn, Eigen::Isometry3d& T_camera_marker,
                           const P4PTolerances& tol) noexcept {
  if (!all_finite(p_marker_m, xn)) return P4PStatus::kNonFiniteInput;
  if (const P4PStatus s = check_model(p_marker_m, tol); s != P4PStatus::kOk) return s;
  if (image_edge_on(xn, tol)) return P4PStatus::kMarkerEdgeOn;

  const double k = kThesisFocal;
  const Eigen::Matrix4d ATR = compute_ATR(p_marker_m);
  const Eigen::Matrix4d CTB = compute_CTB(xn);

  // Standard-position points A_i = ATR · R_i (z = 0 for coplanar points).
  std::array<Eigen::Vector3d, kP4PPointCount> A;
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    A[i] = (ATR * p_marker_m[i].homogeneous()).head<3>();
  }
  // Ideal-position image points: (CTB)^T applied to the ray (Fx, Fy, -k), then
  // J = -k·B/Bz (thesis, after Eq. 2.55).
  const Eigen::Matrix3d R_CB = CTB.topLeftCorner<3, 3>();
  std::array<double, kP4PPointCount> Bx{}, By{};
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    const Eigen::Vector3d b = R_CB.transpose() * Eigen::Vector3d(xn[i].x(), xn[i].y(), -k);
    if (!(b.z() > 0.0)) return P4PStatus::kFieldOfViewTooWide;
    Bx[i] = -k * b.x() / b.z();
    By[i] = -k * b.y() / b.z();
  }

  const double Ax1 = A[1].x(), Ax2 = A[2].x(), Ay2 = A[2].y(), Ax3 = A[3].x(), Ay3 = A[3].y();
  const double b1 = k * (Ax2 * Ay3 - Ax3 * Ay2);                                // Eq. 2.56
  const double b2 = Bx[2] * Ax2 * Ay3 - Bx[3] * Ax3 * Ay2;                      // Eq. 2.57
  const double b3 = (Bx[2] - Bx[3]) * Ay2 * Ay3;                                // Eq. 2.58
  const double b4 = Bx[2] * Ay3 - Bx[3] * Ay2;                                  // Eq. 2.59
  const double b5 = By[2] * Ax2 * Ay3 - By[3] * Ax3 * Ay2;                      // Eq. 2.60
  const double b6 = (By[2] - By[3]) * Ay2 * Ay3;                                // Eq. 2.61
  const double b7 = By[2] * Ay3 - By[3] * Ay2;                                  // Eq. 2.62
  const double b8 = k * Ax1 * (b4 * b6 - b7 * b3) - Bx[1] * b1 * b6;            // Eq. 2.63
  const double b9 = Bx[1] * (Ax1 * (b4 * b6 - b7 * b3) - (b2 * b6 - b5 * b3));  // Eq. 2.64
  if (!(std::abs(Bx[1]) > tol.min_b9_factor_Bx1)) return P4PStatus::kDegenerateB9;
  if (!(std::abs(b9) > tol.min_b9_ratio * (std::abs(b8) + std::abs(b9)))) return P4PStatus::kDegenerateB9;

  const double b8_over_b9 = b8 / b9;
  const double c11_magnitude = std::sqrt(1.0 / (1.0 + b8_over_b9 * b8_over_b9));
  const double c11 = (k / Bx[1] <= b8_over_b9) ? c11_magnitude : -c11_magnitude;  // Eq. 2.65
  const double c31 = -b8 * c11 / b9;                                              // Eq. 2.66
  const double c34 = -Ax1 * (k * c11 / Bx[1] + c31);                              // Eq. 2.66
  // Eq. 2.68. Both forms are exact on consistent data; the thesis takes the
  // first unless b6 = 0. We take the one with the larger divisor, which is the
  // thesis's rule made robust to b6 ≈ 0 under noise.
  const double c32 =
      (std::abs(b6) >= std::abs(b3)) ? -(b5 * c31 + b7 * c34) / b6 : -(b1 * c11 + b2 * c31 + b4 * c34) / b3;
  const double c12 = (k * Ax2 * c11 + Bx[2] * Ax2 * c31 + Bx[2] * Ay2 * c32 + Bx[2] * c34) / (-k * Ay2);  // Eq. 2.67
  const double c22 = -By[2] * (Ax2 * c31 + Ay2 * c32 + c34) / (k * Ay2);                                  // Eq. 2.69
  const double c13 = -c22 * c31;                                                                          // Eq. 2.70
  const double c23 = c12 * c31 - c11 * c32;                                                               // Eq. 2.71
  const double c33 = c11 * c22;                                                                           // Eq. 2.73

  Eigen::Matrix4d BTA;  // c14 = c21 = c24 = c41 = c42 = c43 = 0 (Eq. 2.72), c44 = 1 (Eq. 2.74)
  BTA << c11, c12, c13, 0.0, 0.0, c22, c23, 0.0, c31, c32, c33, c34, 0.0, 0.0, 0.0, 1.0;

  const Eigen::Matrix4d CTR = CTB * BTA * ATR;  // Eq. 2.34
  if (!CTR.allFinite()) return P4PStatus::kDegenerateB9;

  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = orthonormalize_rotation(CTR.topLeftCorner<3, 3>());  // Eq. 4.1–4.2
  T.translation() = CTR.topRightCorner<3, 1>();
  for (const Eigen::Vector3d& p : p_marker_m) {
    if (!((T * p).z() >= tol.min_depth_m)) return P4PStatus::kPointBehindCamera;
  }
  T_camera_marker = T;
  return P4PStatus::kOk;
}

}  // namespace coopnav::pose
