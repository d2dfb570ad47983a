// coopnav/loop/host_config_file.hpp — reads and validates the host loop's one
// YAML configuration file into a HostConfig (host_config.hpp). Shipped
// examples: config/sim.yaml (the simulated robot), config/robot.yaml (real
// hardware). docs/config.md lists every key with its unit, range and default.
//
// Every key is checked at start-up: type (number / integer / bool / string),
// finite, range; unknown and duplicated keys are errors (a typo is caught).
// Every error throws coopnav::ConfigError "file:line: key 'a.b': what is
// wrong", also for a file that cannot be read ("file: cannot read: ...").
//
// Sections and keys (file units: degrees in *_deg, milliseconds in *_ms,
// seconds in *_s, metres in *_m; HostConfig holds radians and nanoseconds):
//   loop:          required {period_ms; rt: optional}
//   robot:         required {wheel_radius_m, baseline_m, ticks_per_rev,
//                  max_wheel_rad_s, start: {x_m, y_m, yaw_deg}; optional:
//                  start_sigma_xy_m, start_sigma_yaw_deg}
//   camera_floor:  required {width_px, height_px, fx, fy, cx, cy, mount:
//                  {x_m, y_m, z_m, pitch_deg}; optional: device, k1, k2, p1,
//                  p2, k3 (0), homography, threshold, hough_votes,
//                  (`calibration: FILE` instead of width_px ... k3: a camera
//                  file of `coopnav calibrate`, relative to this file's folder;
//                  the same in camera_marker)
//                  frame_period_ms, sigma_image_px, sigma_rho_m, sigma_alpha_deg}
//                  Without `homography` the image -> floor map is computed
//                  from the intrinsics and the mount (vision::
//                  floor_homography_from_pose) and has_homography stays false.
//   camera_marker: required {width_px, height_px, fx, fy, cx, cy, pan_tilt:
//                  {pivot_x_m, pivot_y_m, pivot_z_m, camera_x_m, camera_y_m,
//                  camera_z_m}, marker: {width_m, height_m, centre_height_m,
//                  back_offset_m}; optional: device, k1..k3, frame_period_ms,
//                  vertex_sigma_px}
//   slam:          optional section, every key optional
//   navigation:    optional section: humanoid, follower, sequencer, position
//                  (each optional, every key optional), obstacles (optional list)
//   can:           required {interface; optional: heartbeat_timeout_ms}
//   ir:            required {host, port; optional: repeat_period_ms,
//                  lost_stop_ms, server_lost_abort_ms}
//   mission:       required {humanoid_start: {x_m, y_m, yaw_deg}, legs;
//                  optional: marker_search_timeout_ms, reposition_timeout_ms, timeout_s}
// An optional key that is absent keeps the default of host_config.hpp (or of
// the navigation/slam parameter structs it embeds). navigation.position's
// wheel_radius_m, wheel_base_m and max_wheel_rad_s are not keys: they are
// copied from robot:.
//
// The devices (camera_floor.device, camera_marker.device) and a SocketCAN
// interface are needed only on real hardware: require_hardware_keys() checks
// them for `coopnav run`.
//
// NOT real-time: allocates and throws; call once at start-up. Time O(size of
// the file) plus O(k²) per mapping of k keys (the duplicate check; k <= 20).
#pragma once

#include <cstddef>
#include <string>

#include "coopnav/common/yaml_reader.hpp"
#include "coopnav/loop/host_config.hpp"

namespace coopnav::loop {

// Longest SocketCAN interface name (IFNAMSIZ 16 with the terminating NUL).
inline constexpr std::size_t kMaxInterfaceNameChars = 15;
// Upper bound of every duration key (one day): keeps the nanosecond values far
// from int64 overflow and catches a unit mistake (seconds given as ms * 1000).
inline constexpr double kMaxDurationS = 86'400.0;
// The real-time thread's stack prefault may not exceed half of glibc's
// default 8 MiB thread stack; the heap prefault is capped at 1 GiB.
inline constexpr std::size_t kMaxPrefaultStackKib = 4096;
inline constexpr std::size_t kMaxPrefaultHeapKib = 1024 * 1024;
// Largest camera image side accepted (a typo guard, well above any V4L2 camera).
inline constexpr int kMaxImageSidePx = 8192;

// Parses and validates `yaml_text`; `source` names it in error messages.
// Throws ConfigError on the first problem.
HostConfig parse_host_config(const std::string& yaml_text, const std::string& source);

// Reads `path` and parses it; a file that cannot be read is a ConfigError too.
HostConfig load_host_config(const std::string& path);

// For `coopnav run` (real hardware): both camera devices set and the CAN
// interface a SocketCAN name, not "inprocess". Throws ConfigError
// "source: key 'camera_floor.device': required on real hardware ...".
// Checks the configuration only; whether the devices exist is checked when
// they are opened.
void require_hardware_keys(const HostConfig& config, const std::string& source);

}  // namespace coopnav::loop
