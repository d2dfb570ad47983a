// coopnav/calibration/homography.hpp — the plane-to-image homography of one
// view (Eq. 2.26: q [u v 1]^T = H [x y 1]^T).
//
// Estimated by the normalised direct linear transform (Hartley's conditioning,
// SVD of the 2n x 9 system), then refined by Gauss-Newton on the image-space
// reprojection error (Zhang's maximum-likelihood homography).
//
// Not real-time code: allocates O(n) for the DLT matrix; time O(n) per
// Gauss-Newton iteration (at most kHomographyRefineIterations).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace coopnav::calibration {

inline constexpr int kMinHomographyPoints = 4;
inline constexpr int kHomographyRefineIterations = 20;

enum class HomographyStatus {
  kOk,
  kTooFewPoints,    // fewer than kMinHomographyPoints, or sizes differ
  kDegenerate,      // points (nearly) collinear: the DLT has no unique solution
};

// H maps pattern (x, y, 1) to image (u, v, 1) up to scale; on success H(2, 2) = 1
// (the pattern is in front of the camera, so H(2, 2) is far from 0).
HomographyStatus estimate_homography(const std::vector<Eigen::Vector2d>& pattern_xy_m,
                                     const std::vector<Eigen::Vector2d>& image_px,
                                     Eigen::Matrix3d& H_image_pattern);

// Applies H to a plane point (no distortion). Constant time, real-time safe.
Eigen::Vector2d apply_homography(const Eigen::Matrix3d& H, const Eigen::Vector2d& xy) noexcept;

}  // namespace coopnav::calibration
