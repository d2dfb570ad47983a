#include "coopnav/loop/floor_observer.hpp"

#include <algorithm>
#include <stdexcept>

#include "coopnav/loop/odometry_history.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/image_line.hpp"
#include "coopnav/vision/line_refine.hpp"

namespace coopnav::loop {

vision::HoughConfig floor_hough_config(const FloorObserverConfig& c) noexcept {
  vision::HoughConfig h;
  h.width_px = c.width_px;
  h.height_px = c.height_px;
  h.rho_resolution_px = 1.0;
  h.theta_bins = 180;
  h.vote_threshold = c.hough_votes;
  h.contrast_offset_rho_bins = std::max(8, (8 * c.width_px + 80) / 160);
  return h;
}

int default_hough_votes(int width_px, int height_px) noexcept {
  return std::max(10, std::min(width_px, height_px) / 3);
}

int floor_decimation(int width_px) noexcept { return width_px > 640 ? 2 : 1; }

namespace {

// The configuration at the processing size (see FloorObserverConfig::decimation).
FloorObserverConfig work_config(const FloorObserverConfig& c) {
  if (c.decimation < 1 || c.decimation > 8 || c.width_px / std::max(1, c.decimation) < 8 ||
      c.height_px / std::max(1, c.decimation) < 8) {
    throw std::invalid_argument("floor observer: decimation must be 1..8 and leave at least 8x8 pixels");
  }
  FloorObserverConfig w = c;
  w.width_px = c.width_px / c.decimation;
  w.height_px = c.height_px / c.decimation;
  w.hough_votes = std::max(1, c.hough_votes / c.decimation);
  w.H_floor_image = c.H_floor_image * vision::decimation_matrix(c.decimation);
  return w;
}

}  // namespace

FloorObserver::FloorObserver(const FloorObserverConfig& config)
    : config_(config), work_(work_config(config)), hough_(floor_hough_config(work_)) {
  if (config.threshold < 0 || config.threshold > 255) {
    throw std::invalid_argument("floor observer: threshold must be 0..255");
  }
  binary_.create(work_.height_px, work_.width_px, CV_8UC1);
  if (config.local_threshold.enabled()) {
    const int block = std::max(3, (config.local_threshold.block_px / config.decimation) | 1);
    local_.emplace(work_.width_px, work_.height_px, block, config.local_threshold.percent,
                   vision::Polarity::kDarkIsSet);
  }
  // A joint's width in pixels grows with the resolution: the band with it (5 px at 160 px wide).
  refine_band_px_ = kLineRefineBandPx * std::max(1.0, work_.width_px / 160.0);
  if (vision::has_lens_distortion(config.lens) || config.decimation > 1) {
    CameraIntrinsics k = config.lens;
    if (!vision::has_lens_distortion(k)) k = {1.0, 1.0, 0.0, 0.0};  // a plain decimation: any pinhole
    k.width_px = config.width_px;
    k.height_px = config.height_px;
    undistort_.emplace(k, std::uint8_t{255}, config.decimation);  // outside the frame: bright, never a dark joint
    undistorted_.create(work_.height_px, work_.width_px, CV_8UC1);
  }
}

FloorObservation FloorObserver::observe(const cv::Mat& frame, estimation::EkfSlam& filter,
                                        const coopnav::Pose2D& motion_since_frame) noexcept {
  FloorObservation o;
  if (frame.type() != CV_8UC1 || frame.cols != config_.width_px || frame.rows != config_.height_px) return o;
  if (undistort_ && !undistort_->apply(frame, undistorted_)) return o;
  const cv::Mat& gray = undistort_ ? undistorted_ : frame;
  if (local_) {
    if (local_->apply(gray, binary_) != vision::ThresholdStatus::kOk) return o;
  } else {
    vision::ThresholdConfig tc;
    tc.threshold = config_.threshold;
    tc.polarity = vision::Polarity::kDarkIsSet;
    if (vision::binarize(gray, tc, binary_) != vision::ThresholdStatus::kOk) return o;
  }
  if (hough_.detect(binary_, lines_) != vision::HoughStatus::kOk) return o;
  o.frame_ok = true;
  o.hough_dropped = lines_.dropped;
  o.lines_detected = static_cast<int>(lines_.lines.size());
  filter.begin_frame();  // footnote 5: one update per line per frame
  for (std::size_t i = 0; i < lines_.lines.size(); ++i) {
    double rho_px = lines_.lines[i].rho_px, theta_rad = lines_.lines[i].theta_rad;
    vision::refine_line(binary_, refine_band_px_, rho_px, theta_rad);
    // §3.4.2: two image points of the line -> floor of M -> (ρM, αM).
    Eigen::Vector2d p0, p1;
    vision::RobotFloorLine line;
    if (!vision::clip_line_to_image(rho_px, theta_rad, gray.cols, gray.rows, p0, p1) ||
        vision::image_line_to_robot_floor(work_.H_floor_image, rho_px, theta_rad, gray.cols, gray.rows, line) !=
            vision::LineConversionStatus::kOk) {
      ++o.conversions_rejected;
      continue;
    }
    Eigen::Matrix2d Q = vision::floor_line_covariance(work_.H_floor_image, p0, p1, line, config_.noise);
    const estimation::Line2D z = transport_line({line.rho_m, line.alpha_rad}, motion_since_frame, Q);
    ++o.lines_used;
    switch (filter.process_line({z, Q})) {  // Eq. 3.21 measurement
      case estimation::LineOutcome::kUpdated: ++o.updates; break;
      case estimation::LineOutcome::kNewLandmark: ++o.new_landmarks; break;
      default: ++o.rejected; break;
    }
  }
  return o;
}

}  // namespace coopnav::loop
