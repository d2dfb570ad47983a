// coopnav/vision/rhombus_detector.hpp — finds the four vertices of the rhombus
// marker in a camera frame (thesis §4.4, Tables 4.1 and 4.2, Fig. 4.3) and
// tracks it from frame to frame.
//
// One detect() call:
//  1. seed P0: the previous detection's centroid (tracking, thesis §4.4);
//  2. if P0 is not a member pixel or the attempt fails: re-acquire by a bounded
//     search — rings around the previous P0, then a coarse grid over the image —
//     with at most config.max_attempts attempts per frame;
//  3. an attempt: column scan (rhombus_edge_scan.hpp), four edge lines and
//     vertices (rhombus_edge_lines.hpp), then a shape check that rejects what
//     is not one whole rhombus: a region that touches the image border (a
//     partial marker), edges that are not straight (rms above
//     max_line_rms_px), vertices that are not at the ends of the scanned region,
//     or a quadrilateral whose area differs from the scanned area.
//
// Memory: the boundary buffers (kMaxRhombusColumns pairs, ~100 KiB) are
// allocated once by the constructor; detect() does not allocate, throw or
// block. Time: O(marker area / Δx) per attempt, plus O(image area / grid²)
// member tests when re-acquiring. detect() is real-time safe.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "coopnav/shared/fixed_vector.hpp"
#include "coopnav/vision/rhombus_edge_lines.hpp"
#include "coopnav/vision/rhombus_edge_scan.hpp"
#include "coopnav/vision/rhombus_membership.hpp"

namespace coopnav::vision {

inline constexpr int kMaxRhombusAttemptsPerFrame = 16;

struct RhombusDetectorConfig {
  RhombusMembership membership = RhombusMembership::red_on_neutral();
  EdgeScanConfig scan{};
  EdgeLineConfig lines{};
  double max_line_rms_px = 0.6;                    // an edge whose points scatter more is not straight
  double max_area_mismatch = 0.08;                 // |quad area / scanned area - 1|
  double end_tolerance_px = 3.0;                   // side vertex to the end of the scanned columns (+ Δx, + 5 % width)
  int reacquire_rings = 6;                         // rings around the previous P0 ...
  int reacquire_ring_step_px = 6;                  // ... this far apart, 8 probes per ring
  int grid_step_px = 8;                            // then a grid over the whole image
  int max_attempts = kMaxRhombusAttemptsPerFrame;  // full attempts per frame (<= kMaxRhombusAttemptsPerFrame)
};

struct RhombusDetection {
  // Perimeter order left, top, right, bottom (as the marker model's points).
  std::array<Eigen::Vector2d, 4> vertices_px;
  Eigen::Vector2d centroid_px;
  std::array<double, 4> edge_rms_px{};  // indexed by RhombusEdge
  std::array<int, 4> edge_points{};
  int columns = 0;
  int attempts = 0;  // attempts this frame (1 when tracking succeeded at once)
};

enum class RhombusStatus : std::uint8_t { kFound = 0, kNotFound };

// Why the last attempt of a frame failed (diagnostics; kNone after kFound).
enum class RhombusReject : std::uint8_t {
  kNone = 0,
  kUnsupportedImage,  // not CV_8UC1 / CV_8UC3
  kNoMemberPixel,     // no seed found
  kTouchesBorder,     // partial marker
  kCapacityExceeded,  // more than kMaxRhombusColumns columns (counted)
  kTooFewColumns,
  kEdgesNotStraight,
  kBadVertices,
  kAreaMismatch,
};

const char* to_string(RhombusReject r) noexcept;

class RhombusDetector {
 public:
  // Allocates the buffers. Not real-time.
  explicit RhombusDetector(const RhombusDetectorConfig& config = RhombusDetectorConfig{});

  // Real-time safe. On kFound writes `out` and tracks its centroid.
  RhombusStatus detect(const cv::Mat& image, RhombusDetection& out) noexcept;

  void reset_tracking() noexcept { has_track_ = false; }
  void set_seed(const Eigen::Vector2d& p0_px) noexcept {
    p0_px_ = p0_px;
    has_track_ = true;
  }
  bool tracking() const noexcept { return has_track_; }
  RhombusReject last_reject() const noexcept { return last_reject_; }
  std::uint64_t capacity_exceeded_count() const noexcept { return capacity_exceeded_; }
  const RhombusDetectorConfig& config() const noexcept { return config_; }

 private:
  struct Box {
    double u_min, u_max, v_min, v_max;
  };
  bool attempt(const cv::Mat& image, const Eigen::Vector2d& seed, RhombusDetection& out) noexcept;
  bool validate(std::size_t count, const RhombusEdgeLines& e) noexcept;
  bool already_rejected(const Eigen::Vector2d& p) const noexcept;
  bool try_seed(const cv::Mat& image, const Eigen::Vector2d& p, RhombusDetection& out) noexcept;

  RhombusDetectorConfig config_;
  std::vector<BoundaryPair> pairs_;
  FixedVector<Box, kMaxRhombusAttemptsPerFrame> rejected_;
  int attempts_ = 0;
  Eigen::Vector2d p0_px_{0.0, 0.0};
  bool has_track_ = false;
  RhombusReject last_reject_ = RhombusReject::kNone;
  std::uint64_t capacity_exceeded_ = 0;
};

}  // namespace coopnav::vision
