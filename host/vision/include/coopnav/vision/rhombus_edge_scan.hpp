// coopnav/vision/rhombus_edge_scan.hpp — the column scan of thesis Table 4.1:
// from a seed P0 inside the marker, step right (then left) by Δx; at each step
// search up and down for the last member pixel, locate the boundary points U_k
// (upper) and D_k (lower) to sub-pixel precision, stop when |U_k - D_k| <
// MIN_LEN or the next P_k is not a member; P_{k+1} = (U_k + D_k)/2 ± (Δx, 0).
//
// Sub-pixel boundary: along the column, the membership score is interpolated
// linearly between the two pixels where it crosses the local mid-level
// (mean of the score `level_offset_px` inside and outside the boundary), so
// a lighting gradient does not bias the crossing and an anti-aliased edge is
// located to a fraction of a pixel.
//
// Memory: writes into the caller's fixed-capacity buffer. Time: O(area of the
// marker in pixels / Δx). No allocation, no exceptions, real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "coopnav/vision/rhombus_membership.hpp"

namespace coopnav::vision {

// Most columns one scan can record (bounds the detector's buffers).
inline constexpr std::size_t kMaxRhombusColumns = 2048;

struct BoundaryPair {
  Eigen::Vector2d upper_px;  // U_k
  Eigen::Vector2d lower_px;  // D_k
};

struct EdgeScanConfig {
  int step_px = 1;          // Δx
  double min_len_px = 3.0;  // MIN_LEN
  int level_offset_px = 3;  // where the inside / outside score levels are read
};

enum class EdgeScanStatus : std::uint8_t {
  kOk = 0,
  kSeedOutside,       // P0 is not a member pixel (or not in the image)
  kTouchesBorder,     // the member region reaches the image border: a partial marker
  kCapacityExceeded,  // more than out.size() columns
};

// Pairs are written left to right into out[0 .. count); `count` is set on every
// return (the pairs found before a failure stay readable, e.g. for a bounding box).
EdgeScanStatus scan_rhombus_edges(const cv::Mat& image, const RhombusMembership& membership,
                                  const EdgeScanConfig& config, const Eigen::Vector2d& seed_px,
                                  std::span<BoundaryPair> out, std::size_t& count) noexcept;

}  // namespace coopnav::vision
