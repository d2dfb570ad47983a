#include "coopnav/camera/v4l2_source.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "coopnav/camera/v4l2_formats.hpp"

namespace coopnav::camera {

namespace {

[[noreturn]] void fail(const V4l2Spec& spec, const std::string& reason) {
  throw std::runtime_error(spec.config_key + " '" + spec.device + "': " + reason);
}

std::string size_text(int width_px, int height_px) {
  return std::to_string(width_px) + "x" + std::to_string(height_px);
}

}  // namespace

void check_device_node(const V4l2Spec& spec) {
  if (spec.device.empty()) fail(spec, "no device configured");
  struct stat st {};
  if (::stat(spec.device.c_str(), &st) != 0) {
    const int e = errno;
    fail(spec, std::string(e == ENOENT ? "does not exist" : "cannot be examined") + " (" + std::strerror(e) +
                   "); is the camera plugged in? `v4l2-ctl --list-devices` lists the V4L2 devices");
  }
  if (!S_ISCHR(st.st_mode)) fail(spec, "is not a character device (a V4L2 camera is /dev/videoN)");
  const int fd = ::open(spec.device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    fail(spec, std::string("cannot be opened (") + std::strerror(e) + ")" +
                   (e == EACCES ? ": add the user to the `video` group" : ""));
  }
  ::close(fd);
}

V4l2Source::V4l2Source(const V4l2Spec& spec) {
  check_device_node(spec);
  if (!capture_.open(spec.device, cv::CAP_V4L2)) {
    fail(spec, "cannot be opened as a V4L2 capture device by OpenCV (not a camera, or busy)");
  }
  capture_.set(cv::CAP_PROP_FRAME_WIDTH, spec.width_px);
  capture_.set(cv::CAP_PROP_FRAME_HEIGHT, spec.height_px);
  const int width = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH));
  const int height = static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT));
  if (width != spec.width_px || height != spec.height_px) {
    capture_.release();  // the listing opens the device itself
    fail(spec, "gives " + size_text(width, height) + ", not the configured " +
                   size_text(spec.width_px, spec.height_px) + " (width_px, height_px); " +
                   describe_offered_formats(list_offered_formats(spec.device)));
  }
  cv::Mat first;
  if (!capture_.read(first) || first.empty()) fail(spec, "opened, but delivered no frame");
  if (first.cols != spec.width_px || first.rows != spec.height_px) {
    fail(spec, "delivered a " + size_text(first.cols, first.rows) + " frame, not the configured " +
                   size_text(spec.width_px, spec.height_px));
  }
}

bool V4l2Source::read(cv::Mat& raw) {
  if (!capture_.read(raw) || raw.empty()) return false;
  const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
  exposure_ns_ = ms > 0.0 ? static_cast<std::int64_t>(ms * 1e6) : -1;
  return true;
}

}  // namespace coopnav::camera
