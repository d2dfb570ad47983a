// coopnav/vision/homography.hpp — plane-to-plane homography (Eq. 3.28:
// s [u v 1]^T = A [x y 1]^T between the floor and the image) estimated by the
// normalised DLT: Hartley normalisation of both point sets, the 2n x 9 DLT
// system solved as the null vector of its 9x9 normal matrix, denormalisation,
// and the scale fixed by a33 = 1 (thesis footnote 7).
//
// Memory: fixed-size Eigen only (9x9 normal matrix, 3x3 results); no heap.
// Complexity O(n) in the number of correspondences. No exceptions: errors are
// returned. Real-time safe, though it is meant for calibration.
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

namespace coopnav::vision {

// Fewest correspondences the DLT needs (8 unknowns, 2 equations each).
inline constexpr std::size_t kMinHomographyPoints = 4;

enum class HomographyStatus {
  kOk,
  kTooFewPoints,  // fewer than kMinHomographyPoints, or src and dst sizes differ
  kNonFinite,     // a coordinate is NaN or infinite
  kDegenerate,    // the points do not fix a homography: collinear (or 3 of 4
                  // collinear), coincident, or the solution is singular or has a33 = 0
};

// H_dst_src with dst ~ H_dst_src * [src; 1], H(2, 2) = 1, least squares in
// the algebraic (normalised DLT) sense when n > 4. H_dst_src is written only
// on kOk. The result agrees with cv::findHomography(src, dst, 0) (which adds a
// Levenberg-Marquardt refinement; identical on noise-free points).
HomographyStatus estimate_homography(std::span<const Eigen::Vector2d> src, std::span<const Eigen::Vector2d> dst,
                                     Eigen::Matrix3d& H_dst_src) noexcept;

// dst = H * [p; 1] divided by its third coordinate (the scale s of Eq. 3.28).
// Returns false (dst untouched) when that coordinate is ~0 (p maps to infinity).
bool apply_homography(const Eigen::Matrix3d& H, const Eigen::Vector2d& p, Eigen::Vector2d& dst) noexcept;

}  // namespace coopnav::vision
