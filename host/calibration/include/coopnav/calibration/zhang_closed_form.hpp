// coopnav/calibration/zhang_closed_form.hpp — Zhang's closed-form solution
// (thesis §2.5): intrinsics from the homographies of >= 2 views of a plane
// (Eq. 2.27-2.33) and each view's extrinsics from its homography.
//
// Not real-time code: allocates O(views) (the 2n x 6 matrix V); time O(views).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace coopnav::calibration {

inline constexpr int kMinClosedFormViews = 2;

enum class ClosedFormStatus {
  kOk,
  kTooFewViews,         // fewer than kMinClosedFormViews homographies
  kDegenerateViews,     // V b = 0 has no unique solution: the views are (nearly) parallel
  kNotPositiveDefinite  // B = A^-T A^-1 from the SVD is not positive definite (noise or degeneracy)
};

struct ClosedFormIntrinsics {
  // A of Eq. 2.24: [alpha gamma u0; 0 beta v0; 0 0 1].
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  // Ratio of the second smallest to the largest singular value of V (scaled
  // to the conditioned image coordinates): how far the solution is from a
  // two-dimensional null space; tiny for near-parallel views.
  double null_space_margin = 0.0;
};

// Intrinsics from homographies H_image_pattern (Eq. 2.28-2.33). With exactly
// two views the row [0 1 0 0 0 0] b = 0 (gamma = 0) is added to V. The image
// size conditions the pixel coordinates (centre and scale) before the SVD;
// the result is in pixels.
ClosedFormStatus zhang_intrinsics(const std::vector<Eigen::Matrix3d>& H_image_pattern, int width_px, int height_px,
                                  ClosedFormIntrinsics& out);

// Extrinsics of one view from its homography and A (Zhang 2000, §3.1):
// r1 = s A^-1 h1, r2 = s A^-1 h2, t = s A^-1 h3, r3 = r1 x r2, then the
// nearest rotation (SVD). The sign of s puts the pattern in front (t_z > 0).
// Constant time, no allocation.
Eigen::Isometry3d zhang_extrinsics(const Eigen::Matrix3d& A, const Eigen::Matrix3d& H_image_pattern) noexcept;

}  // namespace coopnav::calibration
