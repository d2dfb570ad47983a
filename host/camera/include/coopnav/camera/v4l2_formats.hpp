// coopnav/camera/v4l2_formats.hpp — what a V4L2 capture device offers: its
// pixel formats (VIDIOC_ENUM_FMT) and, for each, its frame sizes
// (VIDIOC_ENUM_FRAMESIZES), so that a camera refusing the configured size or
// format can be answered with what it would accept.
//
// Start-up code (allocates; opens the device read-only for the listing).
// O(formats x sizes) ioctls, at most 64 formats and 64 sizes each.
#pragma once

#include <string>
#include <vector>

namespace coopnav::camera {

struct OfferedFormat {
  std::string fourcc;              // "YUYV", "MJPG", ...
  std::string description;         // the driver's, e.g. "YUYV 4:2:2"
  std::vector<std::string> sizes;  // "640x480", ...; a stepwise range as "160x120..1280x720"
};

// The capture formats and sizes `device` lists; empty when it cannot be
// opened or lists none (not a V4L2 capture device).
std::vector<OfferedFormat> list_offered_formats(const std::string& device);

// One line for an error message: "it offers YUYV 640x480 320x240; MJPG
// 1280x720 640x480", or "it lists no capture formats" for an empty list.
std::string describe_offered_formats(const std::vector<OfferedFormat>& formats);

}  // namespace coopnav::camera
