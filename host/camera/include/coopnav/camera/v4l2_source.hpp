// coopnav/camera/v4l2_source.hpp — a V4L2 camera as a FrameSource
// (cv::VideoCapture with cv::CAP_V4L2 at the configured width and height).
//
// The constructor is the start-up check of `coopnav run`: a device that does
// not exist, is not a character device, cannot be opened (permission, busy,
// not a V4L2 capture device), does not accept the configured size, or gives no
// first frame of that size throws std::runtime_error
//   "camera_floor.device '/dev/video0': <reason>"
// naming the configuration key, the path and the reason; a refused size
// names the formats and sizes the camera lists (v4l2_formats.hpp).
//
// Memory: OpenCV's capture buffers (the driver's mmap ring) plus one raw
// frame, all at open. read() blocks up to one frame period (OpenCV's V4L2
// backend gives up after its own select() timeout, 10 s, when the camera
// stalls). Not real-time code: the capture thread uses it.
#pragma once

#include <cstdint>
#include <string>

#include <opencv2/videoio.hpp>

#include "coopnav/camera/frame_source.hpp"

namespace coopnav::camera {

struct V4l2Spec {
  std::string config_key;  // "camera_floor.device": named in every error
  std::string device;      // "/dev/video0"
  int width_px = 0;
  int height_px = 0;
};

class V4l2Source final : public FrameSource {
 public:
  explicit V4l2Source(const V4l2Spec& spec);
  bool read(cv::Mat& raw) override;
  // The driver's buffer timestamp of the last frame (OpenCV's
  // CAP_PROP_POS_MSEC of the V4L2 backend: the buffer's CLOCK_MONOTONIC
  // time for UVC cameras), -1 before the first frame or when it gives none.
  std::int64_t exposure_ns() const override { return exposure_ns_; }

 private:
  cv::VideoCapture capture_;
  std::int64_t exposure_ns_ = -1;
};

// The checks before OpenCV opens the device (exists, character device,
// openable read-write); throws the same std::runtime_error as the
// constructor. Exposed for the tests.
void check_device_node(const V4l2Spec& spec);

}  // namespace coopnav::camera
