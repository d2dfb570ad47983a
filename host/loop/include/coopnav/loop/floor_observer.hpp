// coopnav/loop/floor_observer.hpp — step 3 of the host cycle (docs/mission.md): one
// floor-camera frame into EKF-SLAM updates.
//
//   gray → [lens distortion removed: UndistortMap] → threshold (dark joints set) → Hough (ρ, θ) → least-squares
//   refinement of each line → two image points per line → image-to-floor
//   homography (Eq. 3.28) → (ρM, αM) in the robot frame (§3.4.2) → Q_t from
//   the segment (floor_line_covariance.hpp) → association and update, or a
//   new landmark (EkfSlam::process_line, Eq. 3.25–3.27).
//
// The SLAM experiment (sim/slam_experiment) and the host loop use this one
// pipeline.
//
// Memory: the Hough accumulator (HoughDetector) and one binary image of the
// camera's size, allocated by the constructor; with a distorted lens also the
// undistortion map (6 bytes per pixel) and one undistorted gray image. observe() does not allocate,
// throw or block: real-time safe. O(pixels · (θ bins + lines)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/common/pose2d.hpp"
#include "coopnav/estimation/ekf_slam.hpp"
#include "coopnav/vision/floor_line_covariance.hpp"
#include "coopnav/vision/hough.hpp"
#include "coopnav/vision/local_threshold.hpp"
#include "coopnav/vision/threshold.hpp"
#include "coopnav/vision/undistort_map.hpp"

namespace coopnav::loop {

inline constexpr double kLineRefineBandPx = 5.0;  // half-width of the refinement band at 160 px wide

struct FloorObserverConfig {
  int width_px = 160;
  int height_px = 120;
  int threshold = 100;  // gray level; darker pixels are joints
  // When enabled, instead of `threshold`: darker than percent % of the local
  // mean (uneven light). The block is in full-resolution pixels (scaled to
  // the processing size inside, kept odd and at least 3).
  vision::LocalThresholdConfig local_threshold{};
  int hough_votes = 40;                                         // Hough peak threshold
  Eigen::Matrix3d H_floor_image = Eigen::Matrix3d::Identity();  // undistorted image px -> robot floor (m)
  // The frames' lens: with distortion coefficients the frame is remapped to
  // its pinhole part (same fx, fy, cx, cy) before the threshold; width and
  // height are taken from width_px, height_px. All zero: used as it comes.
  CameraIntrinsics lens{};
  // Work on a copy decimated by this factor (1 = the frame itself): the map
  // (UndistortMap) samples each d x d block's centre; H_floor_image stays in
  // full-resolution undistorted pixels and hough_votes counts full-resolution
  // pixels (both are scaled inside). floor_decimation() is the loop's choice.
  int decimation = 1;
  vision::FloorLineNoise noise{};
};

struct FloorObservation {
  int lines_detected = 0;                            // Hough lines in the frame
  int lines_used = 0;                                // handed to the filter
  int conversions_rejected = 0;                      // lines that did not map to the floor
  int updates = 0, new_landmarks = 0, rejected = 0;  // the filter's outcomes
  std::size_t hough_dropped = 0;
  bool frame_ok = false;  // false: wrong size/type, nothing done
};

// The loop's decimation for a floor camera: 2 above 640 px wide (a
// 1280x720 webcam frame is processed at 640x360), else 1.
int floor_decimation(int width_px) noexcept;

// A Hough threshold for a camera: a joint crossing a third of the image's smaller side.
int default_hough_votes(int width_px, int height_px) noexcept;

// The Hough detector's configuration FloorObserver uses: 1 px x 1° cells,
// the vote threshold, and a contrast offset that grows with the image width
// (8 bins at 160 px): a joint's width in pixels grows with the resolution, and
// the contrast test compares a peak with cells beyond half that width.
vision::HoughConfig floor_hough_config(const FloorObserverConfig& config) noexcept;

class FloorObserver {
 public:
  // Allocates. Throws std::invalid_argument on a bad size or threshold (start-up).
  explicit FloorObserver(const FloorObserverConfig& config);

  // One frame (CV_8UC1 of the configured size) into `filter`. Real-time safe.
  // `motion_since_frame`: the robot's motion from the frame's exposure to the
  // filter's current pose (OdometryHistory::motion_since); each line is carried
  // into the current robot frame by it (transport_line) before the update.
  FloorObservation observe(const cv::Mat& gray, estimation::EkfSlam& filter,
                           const coopnav::Pose2D& motion_since_frame = {}) noexcept;

  const FloorObserverConfig& config() const noexcept { return config_; }

 private:
  FloorObserverConfig config_;
  FloorObserverConfig work_;  // at the processing size: decimated size, votes and homography
  vision::HoughDetector hough_;
  vision::HoughLines lines_{};
  cv::Mat binary_;
  std::optional<vision::LocalMeanThreshold> local_;  // local_threshold enabled
  double refine_band_px_ = kLineRefineBandPx;        // scaled with the processing width
  std::optional<vision::UndistortMap> undistort_;    // a distorted lens or a decimation only
  cv::Mat undistorted_;
};

}  // namespace coopnav::loop
