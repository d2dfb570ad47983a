// coopnav/camera/frame_source.hpp — where a capture thread gets its frames
// from: a V4L2 camera (v4l2_source.hpp) or, in tests, a scripted source.
//
// read() blocks until the next frame (at most the device's timeout) and fills
// `raw` (reusing its buffer when the size and type repeat). Called from one
// capture thread only; not real-time code.
#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace coopnav::camera {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // false: no frame this time (device error or timeout); the caller retries.
  virtual bool read(cv::Mat& raw) = 0;
  // The exposure time of the frame the last read() returned, on
  // CLOCK_MONOTONIC (a V4L2 driver's buffer timestamp), or -1 when the source
  // does not know it.
  virtual std::int64_t exposure_ns() const { return -1; }

 protected:
  FrameSource() = default;
  FrameSource(const FrameSource&) = default;
  FrameSource& operator=(const FrameSource&) = default;
};

}  // namespace coopnav::camera
