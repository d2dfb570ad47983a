// V4l2Source's start-up errors name the configuration key, the path and the
// reason: a device that does not exist, a path that is not a character
// device, a character device that is not a V4L2 camera (/dev/null). No camera
// is needed.
#include <CppUTest/TestHarness.h>

#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopnav/camera/v4l2_formats.hpp"
#include "coopnav/camera/v4l2_source.hpp"

using namespace coopnav::camera;

namespace {

std::string open_error(const V4l2Spec& spec) {
  try {
    V4l2Source source(spec);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_GROUP(V4l2Source){};

TEST(V4l2Source, MissingDeviceNamesKeyPathAndReason) {
  const std::string e = open_error({"camera_floor.device", "/dev/nonexistent", 320, 240});
  CHECK_TEXT(e.rfind("camera_floor.device '/dev/nonexistent': does not exist", 0) == 0, e.c_str());
  CHECK_TEXT(contains(e, "No such file or directory"), e.c_str());
  const std::string m = open_error({"camera_marker.device", "/dev/nonexistent", 640, 480});
  CHECK_TEXT(m.rfind("camera_marker.device '/dev/nonexistent': does not exist", 0) == 0, m.c_str());
}

TEST(V4l2Source, EmptyDeviceAndRegularFileAreRefused) {
  const std::string empty = open_error({"camera_floor.device", "", 320, 240});
  CHECK_TEXT(contains(empty, "camera_floor.device '': no device configured"), empty.c_str());
  char path[] = "/tmp/coopnav_v4l2_XXXXXX";
  const int fd = mkstemp(path);
  CHECK(fd >= 0);
  close(fd);
  const std::string file = open_error({"camera_marker.device", path, 320, 240});
  std::remove(path);
  CHECK_TEXT(contains(file, std::string("camera_marker.device '") + path + "': is not a character device"),
             file.c_str());
}

TEST(V4l2Source, CharacterDeviceThatIsNotACameraIsRefused) {
  // /dev/null passes the node checks; OpenCV's V4L2 backend refuses it.
  check_device_node({"camera_floor.device", "/dev/null", 320, 240});
  const std::string e = open_error({"camera_floor.device", "/dev/null", 320, 240});
  CHECK_TEXT(contains(e, "camera_floor.device '/dev/null': cannot be opened as a V4L2 capture device"), e.c_str());
}

TEST(V4l2Source, WhatACameraOffersIsDescribedForTheError) {
  // A character device that is not a camera lists nothing; a missing one too.
  CHECK_TRUE(list_offered_formats("/dev/null").empty());
  CHECK_TRUE(list_offered_formats("/dev/nonexistent").empty());
  STRCMP_EQUAL("it lists no capture formats", describe_offered_formats({}).c_str());
  const std::vector<OfferedFormat> webcam{{"YUYV", "YUYV 4:2:2", {"640x480", "320x240"}},
                                          {"MJPG", "Motion-JPEG", {"1280x720", "640x480"}},
                                          {"GREY", "8-bit Greyscale", {}}};
  STRCMP_EQUAL("it offers YUYV 640x480 320x240; MJPG 1280x720 640x480; GREY (no sizes listed)",
               describe_offered_formats(webcam).c_str());
}
