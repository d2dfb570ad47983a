// coopnav/camera/frame_source.hpp — where a capture thread gets its frames
// from: a V4L2 camera (v4l2_source.hpp) or, in tests, a scripted source.
//
// read() blocks until the next frame (at most the device's timeout) and fills
// `raw` (reusing its buffer when the size and type repeat). Called from one
// capture thread only; not real-time code.
#pragma once

#include <opencv2/core.hpp>

namespace coopnav::camera {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // false: no frame this time (device error or timeout); the caller retries.
  virtual bool read(cv::Mat& raw) = 0;

 protected:
  FrameSource() = default;
  FrameSource(const FrameSource&) = default;
  FrameSource& operator=(const FrameSource&) = default;
};

}  // namespace coopnav::camera
