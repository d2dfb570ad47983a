// coopnav/camera/v4l2_sink.hpp — a V4L2 video *output* device that frames
// are written to, as YUYV 4:2:2 (what a UVC webcam gives): the digital twin
// writes its rendered camera frames here, and a V4L2 loopback device (tools/vcan-vm
// --v4l2, docs/twin.md) hands them to `coopnav run`'s V4l2Source as if they
// came from a webcam.
//
// The constructor opens the device (read-write, blocking), checks that it is
// a V4L2 video output that takes write(2), sets width x height YUYV
// (bytesperline = 2 x width or the driver's, progressive) and the frame
// interval 1/fps. Each failure throws std::runtime_error
//   "<name> '/dev/video10': <reason>"
// naming the sink (V4l2SinkSpec::name, e.g. "twin.camera_floor"), the path and
// the reason (no such device, not a character device, no permission, not a
// video output — a v4l2loopback device with exclusive_caps=1 that another
// writer feeds shows as a capture device —, size or format refused). The
// frame rate is advisory (the driver reports it to the reader; a driver
// without VIDIOC_S_PARM is accepted): write() does not pace, the caller does.
//
// write() converts one BGR (CV_8UC3) or gray (CV_8UC1) frame of the
// configured size into the preallocated YUYV frame (encode_yuyv(),
// frame_convert.hpp) and hands it to the driver with one write(2); a frame of
// another size or type, or a failed or short write(2), throws the same
// std::runtime_error.
//
// Why write(2) and not mapped buffers, and why a VIDIOC_STREAMON without
// buffers first (its refusal is ignored): v4l2loopback 0.12.7 (Debian 12)
// hands an output writer back, on VIDIOC_DQBUF, the buffer it has just
// queued, so a writer that fills the buffers the driver gives it overwrites
// the frame the reader has yet to read (a reader then gets a frame twice);
// its write(2) fills its ring in turn instead. And it takes an opener for the
// device's writer only on VIDIOC_STREAMON: after a writer that never called
// it has closed, the device keeps announcing itself as a capture device and
// no later writer could open it as an output. (tests/hil/test_v4l2_loopback_hil.cpp
// checks both: frame order, and writers opened and closed in turn.)
//
// Memory: one YUYV frame (bytesperline x height bytes) at construction;
// nothing per frame. Time O(pixels) per write() plus the driver's copy. Not
// real-time code (write(2) may block on the driver); one thread per sink.
#pragma once

#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace coopnav::camera {

struct V4l2SinkSpec {
  std::string name = "v4l2 output";  // named in every error
  std::string device;                // "/dev/video10"
  int width_px = 640;
  int height_px = 480;
  int fps = 30;
};

class V4l2Sink {
 public:
  explicit V4l2Sink(const V4l2SinkSpec& spec);
  ~V4l2Sink();
  V4l2Sink(const V4l2Sink&) = delete;
  V4l2Sink& operator=(const V4l2Sink&) = delete;

  void write(const cv::Mat& frame);

  std::uint64_t frames_written() const noexcept { return frames_written_; }
  const V4l2SinkSpec& spec() const noexcept { return spec_; }

 private:
  [[noreturn]] void fail(const std::string& reason) const;

  V4l2SinkSpec spec_;
  int fd_ = -1;
  cv::Mat storage_;  // one frame as the driver takes it: bytesperline x height bytes
  cv::Mat yuyv_;     // CV_8UC2 width x height view of storage_ (row step bytesperline)
  std::uint64_t frames_written_ = 0;
};

}  // namespace coopnav::camera
