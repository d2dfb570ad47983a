#include "coopnav/camera/v4l2_formats.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <utility>

#include "v4l2_ioctl.hpp"

namespace coopnav::camera {

namespace {

constexpr std::uint32_t kMaxEntries = 64;

using detail::xioctl;

// The fourcc without its padding spaces ("Y8  " -> "Y8").
std::string fourcc_name(std::uint32_t f) {
  std::string s = detail::fourcc_text(f);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string size_text(std::uint32_t w, std::uint32_t h) { return std::to_string(w) + "x" + std::to_string(h); }

std::vector<std::string> sizes_of(int fd, std::uint32_t pixel_format) {
  std::vector<std::string> sizes;
  for (std::uint32_t i = 0; i < kMaxEntries; ++i) {
    v4l2_frmsizeenum s{};
    s.index = i;
    s.pixel_format = pixel_format;
    if (xioctl(fd, VIDIOC_ENUM_FRAMESIZES, &s) != 0) break;
    if (s.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
      sizes.push_back(size_text(s.discrete.width, s.discrete.height));
    } else {
      sizes.push_back(size_text(s.stepwise.min_width, s.stepwise.min_height) + ".." +
                      size_text(s.stepwise.max_width, s.stepwise.max_height));
      break;  // a range is the only entry
    }
  }
  return sizes;
}

}  // namespace

std::vector<OfferedFormat> list_offered_formats(const std::string& device) {
  std::vector<OfferedFormat> out;
  const int fd = ::open(device.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return out;
  for (std::uint32_t i = 0; i < kMaxEntries; ++i) {
    v4l2_fmtdesc d{};
    d.index = i;
    d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (xioctl(fd, VIDIOC_ENUM_FMT, &d) != 0) break;
    OfferedFormat f;
    f.fourcc = fourcc_name(d.pixelformat);
    f.description = reinterpret_cast<const char*>(d.description);
    f.sizes = sizes_of(fd, d.pixelformat);
    out.push_back(std::move(f));
  }
  ::close(fd);
  return out;
}

std::string describe_offered_formats(const std::vector<OfferedFormat>& formats) {
  if (formats.empty()) return "it lists no capture formats";
  std::string s = "it offers ";
  for (std::size_t i = 0; i < formats.size(); ++i) {
    if (i > 0) s += "; ";
    s += formats[i].fourcc;
    if (formats[i].sizes.empty()) s += " (no sizes listed)";
    for (const std::string& size : formats[i].sizes) s += " " + size;
  }
  return s;
}

}  // namespace coopnav::camera
