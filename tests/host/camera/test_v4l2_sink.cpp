// V4l2Sink's start-up errors name the sink, the path and the reason: no
// device configured, a size YUYV cannot have, a device that does not exist, a
// path that is not a character device, a character device that is not a V4L2
// output (/dev/null). The frames themselves are tested on real loopback
// devices by tests/hil/test_v4l2_loopback_hil.cpp.
#include <CppUTest/TestHarness.h>

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "coopnav/camera/v4l2_sink.hpp"

using namespace coopnav::camera;

namespace {

std::string open_error(const V4l2SinkSpec& spec) {
  try {
    V4l2Sink sink(spec);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool starts_with(const std::string& text, const std::string& part) { return text.rfind(part, 0) == 0; }
bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

V4l2SinkSpec spec_of(const std::string& device) {
  V4l2SinkSpec s;
  s.name = "twin.camera_floor";
  s.device = device;
  return s;
}

}  // namespace

TEST_GROUP(V4l2Sink){};

TEST(V4l2Sink, MissingOrEmptyDeviceNamesSinkPathAndReason) {
  const std::string e = open_error(spec_of("/dev/nonexistent"));
  CHECK_TEXT(starts_with(e, "twin.camera_floor '/dev/nonexistent': does not exist"), e.c_str());
  CHECK_TEXT(contains(e, "No such file or directory"), e.c_str());
  const std::string empty = open_error(spec_of(""));
  CHECK_TEXT(starts_with(empty, "twin.camera_floor '': no device configured"), empty.c_str());
}

TEST(V4l2Sink, SizeAndRateThatYuyvCannotHaveAreRefused) {
  V4l2SinkSpec s = spec_of("/dev/null");
  s.width_px = 641;
  const std::string odd = open_error(s);
  CHECK_TEXT(contains(odd, "'/dev/null': size 641x480 is not a YUYV size"), odd.c_str());
  s.width_px = 640;
  s.fps = 0;
  const std::string rate = open_error(s);
  CHECK_TEXT(contains(rate, "frame rate 0 is not positive"), rate.c_str());
}

TEST(V4l2Sink, RegularFileAndNonV4l2DeviceAreRefused) {
  char path[] = "/tmp/coopnav_v4l2_sink_XXXXXX";
  const int fd = mkstemp(path);
  CHECK(fd >= 0);
  close(fd);
  const std::string file = open_error(spec_of(path));
  std::remove(path);
  CHECK_TEXT(contains(file, std::string("twin.camera_floor '") + path + "': is not a character device"), file.c_str());
  const std::string null = open_error(spec_of("/dev/null"));
  CHECK_TEXT(starts_with(null, "twin.camera_floor '/dev/null': is not a V4L2 device (VIDIOC_QUERYCAP"), null.c_str());
}
