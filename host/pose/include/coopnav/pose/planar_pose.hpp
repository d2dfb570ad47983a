// coopnav/pose/planar_pose.hpp — the pose of a planar four-vertex marker with
// its two-fold ambiguity resolved.
//
// A planar target seen under perspective has, for the same image, two local
// minima of the reprojection error: the true pose and a "flipped" one whose
// face normal is mirrored through the line of sight (the tilt towards the
// camera's left reads as a tilt to its right). When the marker is small or far
// away the two explain the image almost equally well, and a single refinement
// settles in whichever basin its seed lies in. This solver:
//
//   1. computes Kamata's closed form (kamata_p4p.hpp, thesis §2.6, Eq. 2.34–2.74
//      and Eq. 4.1–4.2), retrying from each of the four vertices as P0 if the
//      closed form is degenerate for the first;
//   2. computes both candidates of a first-order analysis of the four-point
//      homography at the marker origin (planar_pose.cpp, analytic_pair(): in a
//      frame whose z axis is the origin's line of sight the top-left 2x2 block
//      of the rotation is fixed up to scale, and its third row and column up to
//      one common sign); each translation by linear least squares;
//   3. makes the candidate whose face normal is nearer Kamata's the "seed"
//      branch (PoseBranch::kSeed), and starts it from Kamata's pose instead if
//      that reprojects better; if the analysis fails, the second candidate is
//      the refined first one flipped: R' = S_v·R·diag(1, 1, −1), S_v = I − 2·v·vᵀ,
//      v the unit ray to the marker centre (same image to first order; the face
//      normal rotated by π about v) — flipped_planar_pose();
//   4. refines both (Levenberg–Marquardt on the eight reprojection residuals,
//      R <- exp(ω)·R, t <- t + v — a rotation about the marker origin, which
//      keeps the valley between the two minima straight — stopped when the
//      Gauss–Newton decrement gᵀH⁻¹g is below 1e-8 of the SSR, or at a cap);
//   5. picks the one with the smaller sum of squared residuals; when the two
//      are *close* — (SSR_other − SSR_best)/σ² below `close_chi2`, i.e. a
//      likelihood ratio above exp(−close_chi2/2) — and a previous pose is
//      passed in, the candidate whose face normal agrees better with the
//      previous one's is taken instead;
//   6. gives the covariance of the chosen pose, σ²·(JᵀJ)⁻¹ at the optimum (6x6,
//      in the coordinates xi = (ω, v) of step 4).
//
// Model points must lie in the marker frame's z = 0 plane, form a convex
// quadrilateral, and the marker's face is its +z side (rhombus_marker_model.hpp).
// Image points are undistorted normalised coordinates (x/z, y/z, OpenCV camera).
//
// solve_planar_pose(): O(1) — at most one Kamata solve per starting vertex (4),
// one 8x8 LU solve (the homography), at most seed_iterations + flip_iterations
// LM iterations (each: an 8x6 Jacobian and a 6x6 Cholesky solve), one 6x6
// inverse. Memory: the caller's result struct (608 bytes on x86-64) and about
// 2 KB of stack (three candidates with their normal equations), nothing else.
// No allocation, no exceptions, real-time safe. Every output field is finite
// on every status.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "coopnav/pose/kamata_p4p.hpp"

namespace coopnav::pose {

enum class PlanarPoseStatus : std::uint8_t {
  kOk = 0,
  kNonFiniteInput,      // a coordinate is NaN or infinite
  kModelDegenerate,     // model not in z = 0, three model points collinear, or not a convex quadrilateral
  kEdgeOn,              // the image quadrilateral has (almost) no area: the marker is seen edge-on
  kVerticesCollinear,   // three consecutive image vertices are (almost) collinear
  kVerticesOutOfOrder,  // the image quadrilateral is self-intersecting or concave, or wound as the back of the marker
  kSeedFailed,          // Kamata's P4P (all four starting vertices) and the homography analysis both failed
  kRefineFailed,        // the refined seed is not finite or puts a vertex behind the camera
};
inline constexpr std::size_t kPlanarPoseStatusCount = 8;

const char* to_string(PlanarPoseStatus s) noexcept;

// Which minimum was chosen: the one nearer Kamata's closed form (its normal), or the other.
enum class PoseBranch : std::uint8_t { kSeed = 0, kFlipped = 1 };

// Where the refinement of the seed branch's candidate started.
enum class PoseSeed : std::uint8_t { kKamata = 0, kHomography = 1 };

// How it was chosen.
enum class BranchDecision : std::uint8_t {
  kSingle = 0,         // the other candidate was invalid or converged onto the seed branch's minimum
  kReprojection,       // the chosen candidate's reprojection error is clearly the smaller
  kCloseReprojection,  // close, and no previous pose: the smaller reprojection error
  kClosePrevious,      // close: the candidate whose face normal is nearer the previous pose's
};

struct PlanarPoseConfig {
  // Vertex noise (1σ) in normalised image units (pixels / focal length), for
  // the covariance and the closeness test.
  double vertex_sigma = 0.5 / 600.0;
  // Close when (SSR_other − SSR_best) / σ² < close_chi2. 4: the worse candidate
  // is at least exp(−2) ≈ 14 % as likely as the better one.
  double close_chi2 = 4.0;
  // Two refined candidates whose rotations differ by less than this are one minimum.
  double distinct_rotation_rad = 0.01;
  int seed_iterations = 30;  // LM cap for the seed branch's candidate
  int flip_iterations = 30;  // LM cap for the other candidate
  // The candidates of the homography analysis (step 2); off: Kamata's pose and its flip only.
  bool homography_seed = true;
  // Kamata's closed form (step 1); off: the branches are labelled by the first candidate of step 2.
  bool kamata_seed = true;
  // Score a candidate by SSR/σ² + ln det(JᵀJ) (Laplace evidence) rather than SSR/σ² alone.
  // Measured in tests/bench/bench_p4p.cpp: no better than SSR alone, so off.
  bool volume_term = false;
  // Image shape tests, dimensionless (cross products / perimeter²):
  // |twice the area| below min_image_area: edge-on; a vertex's |cross| below
  // min_image_corner: collinear.
  double min_image_area = 1e-4;
  double min_image_corner = 1e-4;
  P4PTolerances p4p{};
};

struct PlanarPoseResult {
  PlanarPoseStatus status = PlanarPoseStatus::kOk;
  P4PStatus p4p_status = P4PStatus::kOk;  // Kamata's first status (kOk if the first vertex worked)
  PoseBranch branch = PoseBranch::kSeed;
  PoseSeed seed = PoseSeed::kKamata;
  BranchDecision decision = BranchDecision::kSingle;
  bool close = false;  // the reprojection errors did not separate the two candidates
  // Identity on failure.
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();
  // The other minimum (equal to T_camera_marker when decision == kSingle).
  Eigen::Isometry3d T_alternative = Eigen::Isometry3d::Identity();
  double rms = 0.0;              // reprojection RMS of the chosen pose, normalised units
  double rms_alternative = 0.0;  // of the alternative
  // (SSR_alternative − SSR_chosen) / σ²: how much better the chosen candidate
  // explains the image, in units of the noise (negative if the previous pose
  // overruled a slightly better reprojection; plain SSR difference if σ = 0;
  // 0 when decision == kSingle).
  double delta_chi2 = 0.0;
  // σ²·(JᵀJ)⁻¹ of xi = (ω, v) with R = exp(ω)·R_camera_marker (ω rad, camera
  // axes, about the marker origin) and t = t_camera_marker + v (metres). Zero on failure.
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  int iterations = 0;  // LM iterations spent on both candidates
};

// Counts of outcomes (for telemetry). Constant size, no allocation.
struct PlanarPoseCounters {
  std::array<std::uint32_t, kPlanarPoseStatusCount> by_status{};
  std::uint32_t flipped_chosen = 0;
  std::uint32_t close = 0;
  std::uint32_t decided_by_previous = 0;
  std::uint32_t single = 0;
  std::uint32_t kamata_seeded = 0;  // Kamata's pose was the start of its branch's refinement
  void count(const PlanarPoseResult& r) noexcept;
};

// Solves and, if `counters` is given, counts the outcome. `previous_T_camera_marker`
// (optional) is a pose the marker is expected near (e.g. the last one, moved
// into the current camera frame); it only decides close choices.
PlanarPoseStatus solve_planar_pose(const ModelPoints& p_marker_m, const ImagePoints& xn,
                                   const Eigen::Isometry3d* previous_T_camera_marker, const PlanarPoseConfig& config,
                                   PlanarPoseResult& out, PlanarPoseCounters* counters = nullptr) noexcept;

// The flipped candidate of step 3 above (also exposed for tests). O(1).
Eigen::Isometry3d flipped_planar_pose(const ModelPoints& p_marker_m, const Eigen::Isometry3d& T_camera_marker) noexcept;

}  // namespace coopnav::pose
