#include "coopnav/camera/v4l2_sink.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "coopnav/camera/frame_convert.hpp"
#include "v4l2_ioctl.hpp"

namespace coopnav::camera {

namespace {

std::string errno_text(int e) { return std::string(" (") + std::strerror(e) + ")"; }

using detail::fourcc_text;
using detail::xioctl;

}  // namespace

void V4l2Sink::fail(const std::string& reason) const {
  throw std::runtime_error(spec_.name + " '" + spec_.device + "': " + reason);
}

V4l2Sink::V4l2Sink(const V4l2SinkSpec& spec) : spec_(spec) {
  if (spec_.device.empty()) fail("no device configured");
  if (spec_.width_px <= 0 || spec_.height_px <= 0 || spec_.width_px % 2 != 0) {
    fail("size " + std::to_string(spec_.width_px) + "x" + std::to_string(spec_.height_px) +
         " is not a YUYV size (positive, even width)");
  }
  if (spec_.fps <= 0) fail("frame rate " + std::to_string(spec_.fps) + " is not positive");
  struct stat st {};
  if (::stat(spec_.device.c_str(), &st) != 0) {
    const int e = errno;
    fail(std::string(e == ENOENT ? "does not exist" : "cannot be examined") + errno_text(e) +
         "; `v4l2-ctl --list-devices` lists the V4L2 devices (a loopback device needs the v4l2loopback module)");
  }
  if (!S_ISCHR(st.st_mode)) fail("is not a character device (a V4L2 output is /dev/videoN)");
  fd_ = ::open(spec_.device.c_str(), O_RDWR | O_CLOEXEC);
  if (fd_ < 0) {
    const int e = errno;
    fail("cannot be opened" + errno_text(e) + (e == EACCES ? ": add the user to the `video` group" : ""));
  }
  try {
    v4l2_capability cap{};
    if (xioctl(fd_, VIDIOC_QUERYCAP, &cap) != 0) {
      fail("is not a V4L2 device (VIDIOC_QUERYCAP" + errno_text(errno) + ")");
    }
    const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
    if ((caps & V4L2_CAP_VIDEO_OUTPUT) == 0) {
      fail(std::string("is not a V4L2 video output (driver '") + reinterpret_cast<const char*>(cap.driver) + "'" +
           ((caps & V4L2_CAP_VIDEO_CAPTURE) != 0
                ? "; it is a capture device now: a v4l2loopback device with exclusive_caps=1 that another "
                  "writer already feeds looks like this"
                : "") +
           ")");
    }
    if ((caps & V4L2_CAP_READWRITE) == 0) fail("is a video output without write() (V4L2_CAP_READWRITE)");

    v4l2_format fmt{};
    fmt.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
    fmt.fmt.pix.width = static_cast<std::uint32_t>(spec_.width_px);
    fmt.fmt.pix.height = static_cast<std::uint32_t>(spec_.height_px);
    fmt.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
    fmt.fmt.pix.field = V4L2_FIELD_NONE;
    fmt.fmt.pix.bytesperline = static_cast<std::uint32_t>(2 * spec_.width_px);
    fmt.fmt.pix.sizeimage = fmt.fmt.pix.bytesperline * static_cast<std::uint32_t>(spec_.height_px);
    fmt.fmt.pix.colorspace = V4L2_COLORSPACE_SMPTE170M;  // BT.601, as encode_yuyv() writes it
    const std::string wanted = std::to_string(spec_.width_px) + "x" + std::to_string(spec_.height_px) + " YUYV";
    if (xioctl(fd_, VIDIOC_S_FMT, &fmt) != 0) fail("refuses the format " + wanted + errno_text(errno));
    if (fmt.fmt.pix.width != static_cast<std::uint32_t>(spec_.width_px) ||
        fmt.fmt.pix.height != static_cast<std::uint32_t>(spec_.height_px) ||
        fmt.fmt.pix.pixelformat != V4L2_PIX_FMT_YUYV) {
      fail("does not take " + wanted + ": it set " + std::to_string(fmt.fmt.pix.width) + "x" +
           std::to_string(fmt.fmt.pix.height) + " " + fourcc_text(fmt.fmt.pix.pixelformat));
    }
    const std::uint32_t stride = fmt.fmt.pix.bytesperline == 0 ? fmt.fmt.pix.width * 2 : fmt.fmt.pix.bytesperline;
    if (stride < fmt.fmt.pix.width * 2) fail("reports " + std::to_string(stride) + " bytes per line for " + wanted);

    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
    parm.parm.output.timeperframe.numerator = 1;
    parm.parm.output.timeperframe.denominator = static_cast<std::uint32_t>(spec_.fps);
    if (xioctl(fd_, VIDIOC_S_PARM, &parm) != 0 && errno != ENOTTY && errno != EINVAL) {
      fail("refuses the frame interval 1/" + std::to_string(spec_.fps) + " s" + errno_text(errno));
    }

    // This opener becomes v4l2loopback's writer (see the header); a driver
    // that wants buffers first refuses it, and write(2) then streams alone.
    int type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
    (void)xioctl(fd_, VIDIOC_STREAMON, &type);

    storage_.create(1, static_cast<int>(stride) * spec_.height_px, CV_8UC1);
    storage_.setTo(0);
    yuyv_ = cv::Mat(spec_.height_px, spec_.width_px, CV_8UC2, storage_.data, stride);
  } catch (...) {
    ::close(fd_);
    fd_ = -1;
    throw;
  }
}

V4l2Sink::~V4l2Sink() {
  if (fd_ >= 0) ::close(fd_);
}

void V4l2Sink::write(const cv::Mat& frame) {
  const ConvertResult r = encode_yuyv(frame, yuyv_);
  if (r != ConvertResult::kOk) {
    fail(std::string("cannot write a ") + std::to_string(frame.cols) + "x" + std::to_string(frame.rows) +
         " frame of type " + std::to_string(frame.type()) + " as " + std::to_string(spec_.width_px) + "x" +
         std::to_string(spec_.height_px) + " YUYV: " + to_string(r) +
         " (BGR CV_8UC3 or gray CV_8UC1 of the configured size)");
  }
  const auto bytes = static_cast<std::size_t>(storage_.total());
  ssize_t n = 0;
  do {
    n = ::write(fd_, storage_.data, bytes);
  } while (n < 0 && errno == EINTR);
  if (n < 0) fail("write() of frame " + std::to_string(frames_written_ + 1) + " failed" + errno_text(errno));
  if (static_cast<std::size_t>(n) != bytes) {
    fail("took " + std::to_string(n) + " of the " + std::to_string(bytes) + " bytes of frame " +
         std::to_string(frames_written_ + 1));
  }
  ++frames_written_;
}

}  // namespace coopnav::camera
