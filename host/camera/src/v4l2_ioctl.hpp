// Internal to host/camera: the V4L2 helpers the source's format listing and
// the loopback sink share. Start-up code.
#pragma once

#include <sys/ioctl.h>

#include <cerrno>
#include <cstdint>
#include <string>

namespace coopnav::camera::detail {

// ioctl, retried on EINTR.
inline int xioctl(int fd, unsigned long request, void* arg) {
  int r = 0;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r < 0 && errno == EINTR);
  return r;
}

// A V4L2 fourcc as its four characters ('?' for an unprintable byte).
inline std::string fourcc_text(std::uint32_t f) {
  std::string s;
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((f >> (8 * i)) & 0xFFU);
    s += (c >= 0x20 && c < 0x7F) ? c : '?';
  }
  return s;
}

}  // namespace coopnav::camera::detail
