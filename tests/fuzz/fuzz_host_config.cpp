// Fuzz target: the host loop's configuration reader (host/loop
// host_config_file: parse_host_config) on arbitrary text; seeds are the
// shipped config/sim.yaml and config/robot.yaml.
//
// Invariants:
//  - accepted, or refused with a ConfigError "SOURCE:LINE: key '...': ..."
//    (fuzz_yaml.hpp); no other exception;
//  - an accepted configuration keeps what host_config_file.hpp promises:
//    durations in (0, kMaxDurationS], image sides in [1, kMaxImageSidePx],
//    the principal point inside the image, positive finite robot geometry,
//    a CAN interface name of at most kMaxInterfaceNameChars characters, a
//    mission of 1..kMaxLegs legs that MissionPath::build accepts, a floor
//    homography that is finite; and the floor observer and EKF settings the
//    host loop derives from it (floor_observer_config, ekf_slam_config) are
//    made without an exception other than the documented invalid_argument.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/navigation/mission_path.hpp"
#include "fuzz_yaml.hpp"

using namespace coopnav;

namespace {

void check_duration(std::int64_t ns, const char* what) {
  FUZZ_CHECK(ns > 0 && static_cast<double>(ns) <= loop::kMaxDurationS * 1e9,
             std::string(what) + " = " + std::to_string(ns) + " ns");
}

void check_camera(const CameraIntrinsics& k, const char* what) {
  FUZZ_CHECK(k.width_px >= 1 && k.width_px <= loop::kMaxImageSidePx && k.height_px >= 1 &&
                 k.height_px <= loop::kMaxImageSidePx,
             std::string(what) + " image size");
  FUZZ_CHECK(std::isfinite(k.fx) && k.fx > 0 && std::isfinite(k.fy) && k.fy > 0, std::string(what) + " fx, fy");
  FUZZ_CHECK(k.cx >= 0 && k.cx <= k.width_px && k.cy >= 0 && k.cy <= k.height_px, std::string(what) + " cx, cy");
  for (double d : {k.skew, k.k1, k.k2, k.p1, k.p2, k.k3})
    FUZZ_CHECK(std::isfinite(d), std::string(what) + " distortion");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // A folder that does not exist: a `calibration: FILE` key names no real file
  // unless it is absolute.
  const std::string source = "/nonexistent-coopnav-fuzz/host.yaml";
  loop::HostConfig c;
  if (!fuzz::accepted_or_refused(text, source, [&] { c = loop::parse_host_config(text, source); })) return 0;

  check_duration(c.loop.period_ns, "loop.period");
  FUZZ_CHECK(std::isfinite(c.robot.wheel_radius_m) && c.robot.wheel_radius_m > 0, "robot.wheel_radius_m");
  FUZZ_CHECK(std::isfinite(c.robot.baseline_m) && c.robot.baseline_m > 0, "robot.baseline_m");
  FUZZ_CHECK(c.robot.ticks_per_rev > 0, "robot.ticks_per_rev");
  FUZZ_CHECK(std::isfinite(c.robot.max_wheel_rad_s) && c.robot.max_wheel_rad_s > 0, "robot.max_wheel_rad_s");
  check_camera(c.camera_floor.intrinsics, "camera_floor");
  check_camera(c.camera_marker.intrinsics, "camera_marker");
  FUZZ_CHECK(c.camera_floor.H_floor_image.allFinite(), "camera_floor homography not finite");
  check_duration(c.camera_floor.frame_period_ns, "camera_floor.frame_period");
  check_duration(c.camera_marker.frame_period_ns, "camera_marker.frame_period");
  FUZZ_CHECK(c.can.interface.size() <= loop::kMaxInterfaceNameChars && !c.can.interface.empty(), "can.interface");
  check_duration(c.can.heartbeat_timeout_ns, "can.heartbeat_timeout");
  check_duration(c.ir.repeat_period_ns, "ir.repeat_period");
  check_duration(c.mission.timeout_ns, "mission.timeout");
  FUZZ_CHECK(!c.mission.legs.empty() && c.mission.legs.size() <= navigation::kMaxLegs, "mission.legs count");
  navigation::MissionPath path;
  FUZZ_CHECK(path.build(c.mission.humanoid_start, c.mission.legs.data(), c.mission.legs.size()),
             "an accepted mission that MissionPath::build refuses");
  try {
    const loop::FloorObserverConfig f = loop::floor_observer_config(c);
    FUZZ_CHECK(f.H_floor_image.allFinite(), "the floor observer's homography is not finite");
  } catch (const std::invalid_argument&) {
    // documented: the mount does not image the floor
  }
  const estimation::EkfSlamConfig s = loop::ekf_slam_config(c);
  FUZZ_CHECK(s.max_landmarks >= 0 && s.max_landmarks <= estimation::kMaxLandmarks, "slam.max_landmarks");
  return 0;
}
