// coopnav/calibration/homography.hpp — the plane-to-image homography of one
// calibration view (Eq. 2.26: q [u v 1]^T = H [x y 1]^T) as Zhang's method
// wants it: the normalised DLT of vision::estimate_homography (the project's
// one DLT), then Gauss-Newton on the image-space reprojection error (Zhang's
// maximum-likelihood homography).
//
// Memory: fixed-size Eigen only (8x8 normal equations); no heap. Time O(n)
// per Gauss-Newton iteration, at most kHomographyRefineIterations. Meant for
// calibration (start-up), not the real-time loop.
#pragma once

#include <span>

#include <Eigen/Core>

#include "coopnav/vision/homography.hpp"

namespace coopnav::calibration {

using vision::HomographyStatus;
using vision::kMinHomographyPoints;
inline constexpr int kHomographyRefineIterations = 20;

// H maps pattern (x, y, 1) to image (u, v, 1) up to scale, H(2, 2) = 1; written
// only on kOk. The statuses are vision::estimate_homography's.
HomographyStatus estimate_view_homography(std::span<const Eigen::Vector2d> pattern_xy_m,
                                          std::span<const Eigen::Vector2d> image_px,
                                          Eigen::Matrix3d& H_image_pattern) noexcept;

}  // namespace coopnav::calibration
