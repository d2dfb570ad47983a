// The host loop's configuration file: the shipped examples parse, every rule
// family rejects a bad value with "file:line: key 'a.b': ...", the floor
// camera mount matches the simulator's, the homography is taken or computed.
#include <CppUTest/TestHarness.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/sim/floor_camera.hpp"

using namespace coopnav;
using namespace coopnav::loop;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kSimPath = std::string(COOPNAV_CONFIG_DIR) + "/sim.yaml";
const std::string kRobotPath = std::string(COOPNAV_CONFIG_DIR) + "/robot.yaml";

// 1-based line of character offset `pos` in `text`.
int line_of(const std::string& text, std::size_t pos) {
  int line = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

std::string error_of(const std::string& text, const std::string& source = "cfg.yaml") {
  try {
    parse_host_config(text, source);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Replaces the first `from` in config/sim.yaml by `to`, parses it as
// "sim.yaml" and checks the error names `key` on the edited line (the line of
// `at` inside `to`, when given) and says `what`. Fails the test (with the
// message) otherwise.
void expect_rejected(const std::string& from, const std::string& to, const std::string& key, const std::string& what,
                     const std::string& at = "") {
  std::string text = read_text(kSimPath);
  const std::size_t pos = text.find(from);
  CHECK_TEXT(pos != std::string::npos, ("config/sim.yaml has no '" + from + "'").c_str());
  text.replace(pos, from.size(), to);
  const std::string e = error_of(text, "sim.yaml");
  const std::size_t in_to = at.empty() ? 0 : to.find(at);
  CHECK_TEXT(in_to != std::string::npos, ("'" + at + "' not in '" + to + "'").c_str());
  const std::string where = "sim.yaml:" + std::to_string(line_of(text, pos + in_to)) + ": ";
  const std::string context = "edit '" + to + "' gave: '" + e + "'";
  CHECK_TEXT(e.rfind(where, 0) == 0, (context + " (expected it to start with " + where + ")").c_str());
  CHECK_TEXT(e.find("key '" + key + "'") != std::string::npos, (context + " (expected key " + key + ")").c_str());
  CHECK_TEXT(e.find(what) != std::string::npos, (context + " (expected '" + what + "')").c_str());
}

// A file with only the required keys.
const std::string kMinimal = R"(loop:
  period_ms: 10
robot:
  wheel_radius_m: 0.04
  baseline_m: 0.3
  ticks_per_rev: 1000
  max_wheel_rad_s: 12
  start: {x_m: 1, y_m: 2, yaw_deg: 270}
camera_floor:
  width_px: 160
  height_px: 120
  fx: 140
  fy: 141
  cx: 80
  cy: 60
  mount: {x_m: 0.1, y_m: 0.02, z_m: 0.3, pitch_deg: 60}
camera_marker:
  width_px: 320
  height_px: 240
  fx: 300
  fy: 300
  cx: 160
  cy: 120
  pan_tilt: {pivot_x_m: 0.05, pivot_y_m: 0, pivot_z_m: 0.45, camera_x_m: 0.03, camera_y_m: 0, camera_z_m: 0.05}
  marker: {width_m: 0.2, height_m: 0.16, centre_height_m: 0.35, back_offset_m: 0.06}
can:
  interface: vcan0
ir:
  host: localhost
  port: 21001
mission:
  humanoid_start: {x_m: 1.2, y_m: 0, yaw_deg: 0}
  legs: [{straight_m: 1.5}, {turn_deg: -45}]
)";

}  // namespace

TEST_GROUP(HostConfigFile){};

TEST(HostConfigFile, ShippedSimulatorConfigParsesWithItsValues) {
  const HostConfig c = load_host_config(kSimPath);
  LONGS_EQUAL(20'000'000, static_cast<long>(c.loop.period_ns));
  CHECK_FALSE(c.loop.rt.sched_fifo);
  CHECK_FALSE(c.loop.rt.lock_memory);
  DOUBLES_EQUAL(0.030, c.robot.wheel_radius_m, 1e-15);
  DOUBLES_EQUAL(0.250, c.robot.baseline_m, 1e-15);
  LONGS_EQUAL(2048, c.robot.ticks_per_rev);
  DOUBLES_EQUAL(deg_to_rad(0.01), c.robot.start_sigma_yaw_rad, 1e-15);
  LONGS_EQUAL(320, c.camera_marker.intrinsics.width_px);
  DOUBLES_EQUAL(160.0 / std::tan(deg_to_rad(30.0)), c.camera_marker.intrinsics.fy, 1e-9);
  // The simulator's pinhole: 60° horizontal field of view, centred at ((w-1)/2, (h-1)/2).
  LONGS_EQUAL(160, c.camera_floor.intrinsics.width_px);
  DOUBLES_EQUAL(80.0 / std::tan(deg_to_rad(30.0)), c.camera_floor.intrinsics.fx, 1e-9);
  DOUBLES_EQUAL(79.5, c.camera_floor.intrinsics.cx, 1e-15);
  DOUBLES_EQUAL(0.0, c.camera_floor.intrinsics.k1, 0.0);
  LONGS_EQUAL(110, c.camera_floor.threshold);
  DOUBLES_EQUAL(deg_to_rad(0.2), c.camera_floor.sigma_alpha_rad, 1e-15);
  CHECK_FALSE(c.camera_floor.has_homography);
  CHECK_TRUE(c.camera_floor.device.empty());
  DOUBLES_EQUAL(0.45, c.camera_marker.pan_tilt.pivot_robot_m.z(), 1e-15);
  DOUBLES_EQUAL(0.05, c.camera_marker.p_pan_tilt_camera_m.z(), 1e-15);
  DOUBLES_EQUAL(0.16, c.camera_marker.marker.height_m, 1e-15);
  DOUBLES_EQUAL(0.06, c.camera_marker.marker_mount.back_offset_m, 1e-15);
  DOUBLES_EQUAL(0.005, c.slam.odometry_noise_gain, 1e-15);
  DOUBLES_EQUAL(deg_to_rad(15.0), c.slam.association_alpha_rad, 1e-15);
  DOUBLES_EQUAL(deg_to_rad(20.0), c.navigation.humanoid.turn_start_rad, 1e-15);
  DOUBLES_EQUAL(deg_to_rad(50.0), c.navigation.follower.critical_angle_rad, 1e-15);
  DOUBLES_EQUAL(deg_to_rad(4.0), c.navigation.sequencer.heading_done_rad, 1e-15);
  DOUBLES_EQUAL(deg_to_rad(70.0), c.navigation.position.drive_heading_limit_rad, 1e-15);
  // The position controller drives the wheels robot: describes.
  DOUBLES_EQUAL(0.030, c.navigation.position.wheel_radius_m, 1e-15);
  DOUBLES_EQUAL(0.250, c.navigation.position.wheel_base_m, 1e-15);
  DOUBLES_EQUAL(20.0, c.navigation.position.max_wheel_rad_s, 1e-15);
  CHECK_TRUE(c.navigation.obstacles.empty());
  STRCMP_EQUAL("inprocess", c.can.interface.c_str());
  LONGS_EQUAL(300'000'000, static_cast<long>(c.can.heartbeat_timeout_ns));
  STRCMP_EQUAL("127.0.0.1", c.ir.host.c_str());
  LONGS_EQUAL(21000, c.ir.port);
  LONGS_EQUAL(3, static_cast<long>(c.mission.legs.size()));
  CHECK_TRUE(c.mission.legs[0].kind == navigation::MissionLeg::Kind::kStraight);
  DOUBLES_EQUAL(2.0, c.mission.legs[0].value, 1e-15);
  CHECK_TRUE(c.mission.legs[1].kind == navigation::MissionLeg::Kind::kTurn);
  DOUBLES_EQUAL(kPi / 2, c.mission.legs[1].value, 1e-15);
  LONGS_EQUAL(600, static_cast<long>(c.mission.timeout_ns / 1'000'000'000));
  // Not for real hardware: no devices, the in-process bus.
  try {
    require_hardware_keys(c, "sim.yaml");
    FAIL("sim.yaml passed the hardware check");
  } catch (const ConfigError& e) {
    STRCMP_CONTAINS("key 'camera_floor.device'", e.what());
  }
}

TEST(HostConfigFile, ShippedRobotConfigParsesAndPassesTheHardwareCheck) {
  const HostConfig c = load_host_config(kRobotPath);
  CHECK_TRUE(c.loop.rt.sched_fifo);
  LONGS_EQUAL(80, c.loop.rt.fifo_priority);
  LONGS_EQUAL(1, c.loop.rt.cpu);
  CHECK_TRUE(c.loop.rt.lock_memory);
  CHECK_TRUE(c.loop.rt.tune_malloc);
  LONGS_EQUAL(512 * 1024, static_cast<long>(c.loop.rt.prefault_stack_bytes));
  LONGS_EQUAL(65536L * 1024, static_cast<long>(c.loop.rt.prefault_heap_bytes));
  STRCMP_EQUAL("/dev/video0", c.camera_floor.device.c_str());
  STRCMP_EQUAL("/dev/video1", c.camera_marker.device.c_str());
  DOUBLES_EQUAL(-0.291, c.camera_floor.intrinsics.k1, 1e-15);
  LONGS_EQUAL(33'333'000, static_cast<long>(c.camera_floor.frame_period_ns));
  STRCMP_EQUAL("can0", c.can.interface.c_str());
  STRCMP_EQUAL("192.168.1.50", c.ir.host.c_str());
  LONGS_EQUAL(21000, c.ir.port);
  LONGS_EQUAL(1, static_cast<long>(c.navigation.obstacles.size()));
  DOUBLES_EQUAL(1.9, c.navigation.obstacles[0].x_max_m, 1e-15);
  // Keys the file leaves out keep the parameter structs' defaults.
  DOUBLES_EQUAL(navigation::FollowerParams{}.reposition_tolerance_m, c.navigation.follower.reposition_tolerance_m, 0.0);
  require_hardware_keys(c, kRobotPath);  // throws on failure
}

TEST(HostConfigFile, OnlyTheRequiredKeysGiveTheDocumentedDefaults) {
  const HostConfig c = parse_host_config(kMinimal, "min.yaml");
  const HostConfig d{};
  LONGS_EQUAL(10'000'000, static_cast<long>(c.loop.period_ns));
  CHECK_FALSE(c.loop.rt.sched_fifo);
  LONGS_EQUAL(d.loop.rt.fifo_priority, c.loop.rt.fifo_priority);
  LONGS_EQUAL(-1, c.loop.rt.cpu);
  DOUBLES_EQUAL(-kPi / 2, c.robot.start.yaw_rad, 1e-12);  // 270° wrapped
  DOUBLES_EQUAL(d.robot.start_sigma_xy_m, c.robot.start_sigma_xy_m, 0.0);
  LONGS_EQUAL(d.camera_floor.threshold, c.camera_floor.threshold);
  LONGS_EQUAL(d.camera_floor.frame_period_ns, c.camera_floor.frame_period_ns);
  DOUBLES_EQUAL(d.slam.association_rho_m, c.slam.association_rho_m, 0.0);
  LONGS_EQUAL(d.slam.max_landmarks, c.slam.max_landmarks);
  DOUBLES_EQUAL(d.navigation.humanoid.walk_start_m, c.navigation.humanoid.walk_start_m, 0.0);
  DOUBLES_EQUAL(d.navigation.position.kp_heading_1_s, c.navigation.position.kp_heading_1_s, 0.0);
  DOUBLES_EQUAL(0.04, c.navigation.position.wheel_radius_m, 0.0);
  DOUBLES_EQUAL(12.0, c.navigation.position.max_wheel_rad_s, 0.0);
  LONGS_EQUAL(d.can.heartbeat_timeout_ns, c.can.heartbeat_timeout_ns);
  LONGS_EQUAL(d.ir.server_lost_abort_ns, c.ir.server_lost_abort_ns);
  LONGS_EQUAL(d.mission.timeout_ns, c.mission.timeout_ns);
  DOUBLES_EQUAL(deg_to_rad(-45.0), c.mission.legs[1].value, 1e-15);
  LONGS_EQUAL(21001, c.ir.port);
}

TEST(HostConfigFile, FloorCameraMountIsTheSimulatorsMount) {
  // Several mounts, compared with sim::floor_camera_mount() element by element.
  const double mounts[][4] = {{0.1, 0.0, 0.3, 75.0}, {-0.05, 0.02, 0.42, 30.0}, {0.2, -0.1, 0.15, 90.0}};
  for (const auto& m : mounts) {
    std::string text = kMinimal;
    const std::string from = "mount: {x_m: 0.1, y_m: 0.02, z_m: 0.3, pitch_deg: 60}";
    text.replace(text.find(from), from.size(),
                 "mount: {x_m: " + std::to_string(m[0]) + ", y_m: " + std::to_string(m[1]) +
                     ", z_m: " + std::to_string(m[2]) + ", pitch_deg: " + std::to_string(m[3]) + "}");
    const HostConfig c = parse_host_config(text, "min.yaml");
    sim::CameraMount mount;
    mount.x_m = m[0];
    mount.y_m = m[1];
    mount.z_m = m[2];
    mount.pitch_rad = deg_to_rad(m[3]);
    const Eigen::Isometry3d expected = sim::floor_camera_mount(mount);
    DOUBLES_EQUAL(0.0, (expected.matrix() - c.camera_floor.T_robot_camera.matrix()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(HostConfigFile, HomographyFromTheMountMapsPixelsToTheFloorTheyImage) {
  const HostConfig c = parse_host_config(kMinimal, "min.yaml");
  CHECK_FALSE(c.camera_floor.has_homography);
  const Eigen::Matrix3d& H = c.camera_floor.H_floor_image;
  DOUBLES_EQUAL(1.0, H(2, 2), 1e-12);
  // Floor points in front of the camera: H maps their pixel back onto them.
  const Eigen::Isometry3d T_camera_robot = c.camera_floor.T_robot_camera.inverse();
  int checked = 0;
  for (double x : {0.3, 0.5, 0.8})
    for (double y : {-0.1, 0.0, 0.15}) {
      Eigen::Vector2d uv;
      if (!project(c.camera_floor.intrinsics, T_camera_robot * Eigen::Vector3d(x, y, 0.0), uv)) continue;
      const Eigen::Vector3d f = H * Eigen::Vector3d(uv.x(), uv.y(), 1.0);
      DOUBLES_EQUAL(x, f.x() / f.z(), 1e-9);
      DOUBLES_EQUAL(y, f.y() / f.z(), 1e-9);
      ++checked;
    }
  LONGS_EQUAL(9, checked);
}

TEST(HostConfigFile, GivenHomographyIsScaledToH33One) {
  std::string text = kMinimal;
  text.replace(text.find("camera_marker:"), 0, "  homography: [0, -0.004, 0.3, -0.004, 0, 0.3, 0, 0.01, 2]\n");
  const HostConfig c = parse_host_config(text, "h.yaml");
  CHECK_TRUE(c.camera_floor.has_homography);
  DOUBLES_EQUAL(1.0, c.camera_floor.H_floor_image(2, 2), 0.0);
  DOUBLES_EQUAL(-0.002, c.camera_floor.H_floor_image(0, 1), 1e-15);
  DOUBLES_EQUAL(0.15, c.camera_floor.H_floor_image(1, 2), 1e-15);
  DOUBLES_EQUAL(0.005, c.camera_floor.H_floor_image(2, 1), 1e-15);

  const int line = line_of(text, text.find("  homography"));
  std::string singular = text;
  singular.replace(singular.find("[0, -0.004"), 0, "[1, 1, 1, 1, 1, 1, 1, 1, 1]#");
  const std::string e1 = error_of(singular, "h.yaml");
  STRCMP_CONTAINS(("h.yaml:" + std::to_string(line) + ": key 'camera_floor.homography': singular").c_str(), e1.c_str());
  std::string eight = text;
  eight.replace(eight.find(", 2]"), 4, "]");
  STRCMP_CONTAINS("key 'camera_floor.homography': expected a list of 9 numbers", error_of(eight).c_str());
  std::string zero = text;
  zero.replace(zero.find(", 2]"), 4, ", 0]");
  STRCMP_CONTAINS("key 'camera_floor.homography[8]': h33 must be non-zero", error_of(zero).c_str());
  std::string word = text;
  word.replace(word.find("0.3, -0.004"), 3, "abc");
  STRCMP_CONTAINS("key 'camera_floor.homography[2]': expected a number", error_of(word).c_str());
}

TEST(HostConfigFile, TypesAreChecked) {
  expect_rejected("wheel_radius_m: 0.030", "wheel_radius_m: thirty", "robot.wheel_radius_m", "expected a number");
  expect_rejected("ticks_per_rev: 2048", "ticks_per_rev: 2048.5", "robot.ticks_per_rev", "expected an integer");
  expect_rejected("sched_fifo: false", "sched_fifo: maybe", "loop.rt.sched_fifo", "expected true or false");
  expect_rejected("host: 127.0.0.1", "host: [127, 0, 0, 1]", "ir.host", "expected a string");
  expect_rejected("mount: {x_m: 0.10, y_m: 0.0, z_m: 0.30, pitch_deg: 75}", "mount: 7", "camera_floor.mount",
                  "expected a mapping");
  // The whole list replaced by a number.
  std::string text = read_text(kSimPath);
  const std::size_t legs = text.find("  legs:");
  text.replace(legs, text.find("  marker_search_timeout_ms") - legs, "  legs: 3\n");
  STRCMP_CONTAINS(
      ("sim.yaml:" + std::to_string(line_of(text, legs)) + ": key 'mission.legs': expected a non-empty list").c_str(),
      error_of(text, "sim.yaml").c_str());
}

TEST(HostConfigFile, NumbersMustBeFinite) {
  expect_rejected("baseline_m: 0.250", "baseline_m: .inf", "robot.baseline_m", "finite");
  expect_rejected("fx: 138.56406460551018", "fx: .nan", "camera_floor.fx", "finite");
  expect_rejected("kp_heading_1_s: 2.0", "kp_heading_1_s: -.inf", "navigation.position.kp_heading_1_s", "finite");
}

TEST(HostConfigFile, PeriodsAndTimeoutsMustBePositiveAndBounded) {
  expect_rejected("period_ms: 20", "period_ms: 0", "loop.period_ms", "must be in (0, ");
  expect_rejected("frame_period_ms: 100", "frame_period_ms: -5", "camera_floor.frame_period_ms", "must be in (0, ");
  expect_rejected("timeout_s: 600", "timeout_s: 1e9", "mission.timeout_s", "must be in (0, 86400]");
  expect_rejected("lost_stop_ms: 500", "lost_stop_ms: 1e-9", "ir.lost_stop_ms", "at least 1 ns");
  // A heartbeat timeout no longer than the loop period would trip every cycle.
  expect_rejected("heartbeat_timeout_ms: 300", "heartbeat_timeout_ms: 20", "can.heartbeat_timeout_ms",
                  "longer than loop.period_ms");
}

TEST(HostConfigFile, RealTimeSettingsAreRanged) {
  expect_rejected("sched_fifo: false", "sched_fifo: true\n    priority: 0", "loop.rt.priority", "[1, 99]", "priority");
  expect_rejected("sched_fifo: false", "priority: 100", "loop.rt.priority", "[1, 99], got 100");
  expect_rejected("sched_fifo: false", "cpu: -2", "loop.rt.cpu", "[-1, ");
  expect_rejected("sched_fifo: false", "prefault_stack_kib: 8192", "loop.rt.prefault_stack_kib", "[0, 4096]");
}

TEST(HostConfigFile, GeometryMustBePositive) {
  expect_rejected("wheel_radius_m: 0.030", "wheel_radius_m: 0", "robot.wheel_radius_m", "must be > 0, got 0");
  expect_rejected("baseline_m: 0.250", "baseline_m: -0.25", "robot.baseline_m", "must be > 0");
  expect_rejected("z_m: 0.30", "z_m: 0", "camera_floor.mount.z_m", "must be > 0");
  expect_rejected("pitch_deg: 75", "pitch_deg: 0", "camera_floor.mount.pitch_deg", "(0, 90]");
  expect_rejected("pivot_z_m: 0.45", "pivot_z_m: -0.45", "camera_marker.pan_tilt.pivot_z_m", "must be > 0");
  expect_rejected("width_m: 0.20", "width_m: 0", "camera_marker.marker.width_m", "must be > 0");
  expect_rejected("back_offset_m: 0.06", "back_offset_m: -0.01", "camera_marker.marker.back_offset_m", ">= 0");
}

TEST(HostConfigFile, PixelSizesPositiveAndPrincipalPointInsideTheImage) {
  expect_rejected("width_px: 160", "width_px: 0", "camera_floor.width_px", "[1, 8192]");
  expect_rejected("fy: 138.56406460551018", "fy: 0", "camera_floor.fy", "must be > 0");
  expect_rejected("cx: 79.5", "cx: 161", "camera_floor.cx", "must be in [0, 160], got 161");
  expect_rejected("cy: 59.5", "cy: -1", "camera_floor.cy", "must be in [0, 120]");
  expect_rejected("vertex_sigma_px: 0.5", "vertex_sigma_px: 0", "camera_marker.vertex_sigma_px", "must be > 0");
}

TEST(HostConfigFile, TheLocalThresholdIsReadAndReachesTheFloorPipeline) {
  std::string text = read_text(kSimPath);
  const std::size_t pos = text.find("threshold: 110");
  CHECK(pos != std::string::npos);
  text.replace(pos, 14, "threshold: 110\n  local_threshold: {block_px: 41, percent: 55}");
  const HostConfig c = parse_host_config(text, "sim.yaml");
  LONGS_EQUAL(41, c.camera_floor.local_threshold.block_px);
  LONGS_EQUAL(55, c.camera_floor.local_threshold.percent);
  const FloorObserverConfig f = floor_observer_config(c);
  LONGS_EQUAL(41, f.local_threshold.block_px);
  LONGS_EQUAL(55, f.local_threshold.percent);
  CHECK_FALSE(parse_host_config(read_text(kSimPath), "sim.yaml").camera_floor.local_threshold.enabled());
}

TEST(HostConfigFile, ThresholdsAndCountsAreRanged) {
  expect_rejected("threshold: 110", "threshold: 256", "camera_floor.threshold", "[0, 255], got 256");
  expect_rejected("threshold: 110", "threshold: -1", "camera_floor.threshold", "[0, 255]");
  expect_rejected("hough_votes: 40", "hough_votes: 0", "camera_floor.hough_votes", "[1, ");
  expect_rejected("threshold: 110", "threshold: 110\n  local_threshold: {block_px: 30}",
                  "camera_floor.local_threshold.block_px", "must be odd", "block_px");
  expect_rejected("threshold: 110", "threshold: 110\n  local_threshold: {block_px: 31, percent: 0}",
                  "camera_floor.local_threshold.percent", "[1, 100]", "percent");
  expect_rejected("threshold: 110", "threshold: 110\n  local_threshold: {percent: 60}",
                  "camera_floor.local_threshold.block_px", "missing", "local_threshold");
  expect_rejected("max_landmarks: 48", "max_landmarks: 49", "slam.max_landmarks", "[1, 48]");
  expect_rejected("candidate_steps: 36", "candidate_steps: 0", "navigation.follower.candidate_steps", "[1, 360]");
}

TEST(HostConfigFile, NetworkNamesAndPortsAreChecked) {
  expect_rejected("port: 21000", "port: 0", "ir.port", "[1, 65535]");
  expect_rejected("port: 21000", "port: 65536", "ir.port", "[1, 65535]");
  expect_rejected("interface: inprocess", "interface: \"\"", "can.interface", "IFNAMSIZ");
  expect_rejected("interface: inprocess", "interface: can_interface_0123", "can.interface", "1..15 characters");
  expect_rejected("interface: inprocess", "interface: can/0", "can.interface", "without '/'");
  expect_rejected("host: 127.0.0.1", "host: \"irtrans server\"", "ir.host", "host name or IP address");
  expect_rejected("camera_floor:\n", "camera_floor:\n  device: video0\n", "camera_floor.device", "absolute device path",
                  "  device");
}

TEST(HostConfigFile, GainsAndNoiseMustBeNonNegative) {
  expect_rejected("kp_distance_1_s: 0.8", "kp_distance_1_s: -0.8", "navigation.position.kp_distance_1_s", ">= 0");
  expect_rejected("ki_heading_1_s2: 0.1", "ki_heading_1_s2: -1e-3", "navigation.position.ki_heading_1_s2", ">= 0");
  expect_rejected("odometry_noise_gain: 0.005", "odometry_noise_gain: -0.005", "slam.odometry_noise_gain", ">= 0");
  expect_rejected("sigma_rho_m: 0.002", "sigma_rho_m: 0", "camera_floor.sigma_rho_m", "must be > 0");
}

TEST(HostConfigFile, HysteresisPairsMustBeOrdered) {
  expect_rejected("turn_start_deg: 20", "turn_start_deg: 3", "navigation.humanoid.turn_start_deg",
                  "navigation.humanoid.turn_start_deg (3) must be greater than navigation.humanoid.turn_done_deg (3)");
  expect_rejected("walk_done_m: 0.04", "walk_done_m: 0.2", "navigation.humanoid.walk_start_m",
                  "must be greater than navigation.humanoid.walk_done_m (0.2)");
  expect_rejected("curve_step_deg: 30", "curve_step_deg: 3", "navigation.sequencer.curve_step_deg",
                  "must be greater than navigation.sequencer.heading_done_deg (4)");
}

// A pair across two sections is checked by the parser too, with the file,
// line and key (the loop's constructor used to be the only check).
TEST(HostConfigFile, LegDoneMustExceedWalkDoneAcrossSections) {
  expect_rejected("leg_done_m: 0.06", "leg_done_m: 0.03", "navigation.sequencer.leg_done_m",
                  "navigation.sequencer.leg_done_m (0.03) must be greater than navigation.humanoid.walk_done_m (0.04)");
}

TEST(HostConfigFile, HysteresisAgainstADefaultBlamesTheGivenKey) {
  // Only turn_done_deg given, above the default turn_start (20°): the error names turn_done_deg.
  std::string text = kMinimal;
  text.replace(text.find("can:"), 0, "navigation:\n  humanoid: {turn_done_deg: 25}\n");
  const std::string e = error_of(text, "h.yaml");
  const int line = line_of(text, text.find("  humanoid:"));
  STRCMP_CONTAINS(("h.yaml:" + std::to_string(line) + ": key 'navigation.humanoid.turn_done_deg'").c_str(), e.c_str());
}

TEST(HostConfigFile, BoxesAndMissionLegsAreChecked) {
  expect_rejected("  legs:", "  navigation_typo: 1\n  legs:", "mission.navigation_typo", "unknown key");
  expect_rejected("- turn_deg: 90", "- turn_deg: 0", "mission.legs[1].turn_deg", "non-zero");
  expect_rejected("- straight_m: 2.0", "- straight_m: -2.0", "mission.legs[0].straight_m", "must be > 0");
  expect_rejected("- turn_deg: 90", "- {turn_deg: 90, straight_m: 1}", "mission.legs[1]", "exactly one of");
  expect_rejected("- turn_deg: 90", "- turn_deg: 400", "mission.legs[1].turn_deg", "[-360, 360]");
  expect_rejected("  position:\n", "  obstacles: [{x_min_m: 1, y_min_m: 0, x_max_m: 0.5, y_max_m: 1}]\n  position:\n",
                  "navigation.obstacles[0].x_max_m", "must be greater than navigation.obstacles[0].x_min_m (1)");
  std::string many = "  obstacles:\n";
  for (int i = 0; i < 17; ++i) many += "    - {x_min_m: 0, y_min_m: 0, x_max_m: 1, y_max_m: 1}\n";
  expect_rejected("  position:\n", many + "  position:\n", "navigation.obstacles", "at most 16 boxes", "    - {");
}

TEST(HostConfigFile, UnknownDuplicateAndMissingKeysAreNamed) {
  expect_rejected("wheel_radius_m: 0.030", "wheel_radus_m: 0.030", "robot.wheel_radus_m", "unknown key");
  expect_rejected("navigation:", "navigaton:", "navigaton", "unknown key");
  expect_rejected("  follower:\n", "  follower:\n    distance: 1.2\n", "navigation.follower.distance", "unknown key",
                  "    distance");
  const std::string sim = read_text(kSimPath);
  const std::string first_line = std::to_string(line_of(sim, sim.find("  baseline_m")));
  expect_rejected("baseline_m: 0.250", "baseline_m: 0.250\n  baseline_m: 0.26", "robot.baseline_m",
                  "given twice (first on line " + first_line + ")", "  baseline_m: 0.26");
  // A missing required key is reported at its section.
  std::string text = read_text(kSimPath);
  const std::size_t at = text.find("  baseline_m: 0.250\n");
  text.erase(at, std::string("  baseline_m: 0.250\n").size());
  const int robot_line = line_of(text, text.find("  wheel_radius_m:"));
  STRCMP_CONTAINS(("sim.yaml:" + std::to_string(robot_line) + ": key 'robot.baseline_m': missing").c_str(),
                  error_of(text, "sim.yaml").c_str());
  std::string no_mission = read_text(kSimPath);
  no_mission.erase(no_mission.find("mission:"));
  STRCMP_CONTAINS("key 'mission': missing", error_of(no_mission).c_str());
}

TEST(HostConfigFile, MountThatCannotSeeTheFloorIsRejected) {
  expect_rejected("pitch_deg: 75", "pitch_deg: 95", "camera_floor.mount.pitch_deg", "(0, 90]");
  // The robot's floor origin on the camera's principal plane (depth 0: tan(pitch) = x / z): no homography from
  // this mount (vision::floor_homography_from_pose refuses it), so the mount is named.
  expect_rejected("mount: {x_m: 0.10, y_m: 0.0, z_m: 0.30, pitch_deg: 75}",
                  "mount: {x_m: 0.30, y_m: 0.0, z_m: 0.30, pitch_deg: 45}", "camera_floor.mount",
                  "does not image the floor");
}

TEST(HostConfigFile, SyntaxErrorsAndUnreadableFilesAreConfigErrors) {
  // yaml-cpp notices the unclosed list at the end of the text (line 3).
  STRCMP_CONTAINS("bad.yaml:3: not valid YAML: end of sequence flow not found",
                  error_of("loop:\n  period_ms: [20\n", "bad.yaml").c_str());
  STRCMP_CONTAINS("e.yaml: empty configuration", error_of("", "e.yaml").c_str());
  STRCMP_CONTAINS("two.yaml:3: a second YAML document",
                  error_of("loop:\n  period_ms: 20\n---\nloop: {}\n", "two.yaml").c_str());
  STRCMP_CONTAINS("l.yaml:1: expected a mapping of the sections", error_of("- 1\n- 2\n", "l.yaml").c_str());
  try {
    load_host_config("/nonexistent/coopnav.yaml");
    FAIL("no error for a missing file");
  } catch (const ConfigError& e) {
    STRCMP_CONTAINS("/nonexistent/coopnav.yaml: cannot read: No such file or directory", e.what());
  }
  try {
    load_host_config(COOPNAV_CONFIG_DIR);
    FAIL("no error for a directory");
  } catch (const ConfigError& e) {
    STRCMP_CONTAINS("cannot read: is a directory", e.what());
  }
  // A file on disk: errors carry its path.
  const std::string path = "/tmp/coopnav_test_host_config_" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream out(path);
    out << kMinimal << "extra: 1\n";
  }
  try {
    load_host_config(path);
    std::remove(path.c_str());
    FAIL("no error for an unknown top-level key");
  } catch (const ConfigError& e) {
    std::remove(path.c_str());
    const long extra_line = 1 + std::count(kMinimal.begin(), kMinimal.end(), '\n');
    STRCMP_CONTAINS((path + ":" + std::to_string(extra_line) + ": key 'extra': unknown key").c_str(), e.what());
  }
}

TEST(HostConfigFile, HardwareCheckNamesEachMissingDevice) {
  HostConfig c = load_host_config(kRobotPath);
  c.camera_marker.device.clear();
  try {
    require_hardware_keys(c, "r.yaml");
    FAIL("no error without the marker camera");
  } catch (const ConfigError& e) {
    STRCMP_CONTAINS("r.yaml: key 'camera_marker.device': required on real hardware", e.what());
  }
  c.camera_marker.device = c.camera_floor.device;
  try {
    require_hardware_keys(c, "r.yaml");
    FAIL("no error for one device twice");
  } catch (const ConfigError& e) {
    STRCMP_CONTAINS("the same device as camera_floor.device", e.what());
  }
  c.camera_marker.device = "/dev/video1";
  c.can.interface = "inprocess";
  try {
    require_hardware_keys(c, "r.yaml");
    FAIL("no error for the in-process bus");
  } catch (const ConfigError& e) {
    STRCMP_CONTAINS("key 'can.interface'", e.what());
  }
}

// Physical bounds: a length (any key ending in _m) within +-1000 m, and a
// value echoed in a message cut to 40 characters.
TEST(HostConfigFile, LengthsAndEchoedValuesAreBounded) {
  expect_rejected("- straight_m: 2.0", "- straight_m: 1e308", "mission.legs[0].straight_m",
                  "a length beyond +-1000 m, got 1e308");
  expect_rejected("start: {x_m: 0.0,", "start: {x_m: -2000,", "robot.start.x_m", "a length beyond +-1000 m");
  const std::string long_value(100000, 'x');
  expect_rejected("wheel_radius_m: 0.030", "wheel_radius_m: " + long_value, "robot.wheel_radius_m",
                  "got 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx... (100000 characters)'");
  // A file that never ends is read up to 1 MiB, then refused (it was read until std::bad_alloc).
  try {
    load_host_config("/dev/zero");
    FAIL("no error for /dev/zero");
  } catch (const ConfigError& e) {
    STRCMP_CONTAINS("/dev/zero: cannot read: larger than 1024 KiB", e.what());
  }
}

// navigation.gait: the humanoid pose filter's motion model, read with its
// units; unknown and out-of-range keys are named.
TEST(HostConfigFile, GaitSectionSetsThePoseFiltersMotionModel) {
  std::string text = read_text(kSimPath);
  const std::string from =
      "gait: {walk_speed_m_s: 0.08, backward_speed_m_s: 0.06, turn_rate_deg_s: 20, "
      "speed_time_constant_ms: 150,\n         command_latency_ms: 150}";
  const std::size_t pos = text.find(from);
  CHECK_TEXT(pos != std::string::npos, "config/sim.yaml has no navigation.gait line");
  text.replace(pos, from.size(),
               "gait: {walk_speed_m_s: 0.11, backward_speed_m_s: 0.05, turn_rate_deg_s: 30, speed_time_constant_ms: "
               "250, command_latency_ms: 120}");
  const HostConfig c = parse_host_config(text, "sim.yaml");
  const navigation::HumanoidGait& g = c.navigation.humanoid_filter.gait;
  DOUBLES_EQUAL(0.11, g.walk_speed_m_s, 1e-15);
  DOUBLES_EQUAL(0.05, g.backward_speed_m_s, 1e-15);
  DOUBLES_EQUAL(deg_to_rad(30.0), g.turn_rate_rad_s, 1e-15);
  DOUBLES_EQUAL(0.25, g.speed_time_constant_s, 1e-15);
  DOUBLES_EQUAL(0.12, g.command_latency_s, 1e-15);
  expect_rejected("walk_speed_m_s: 0.08", "walk_speed_m_s: 0", "navigation.gait.walk_speed_m_s", "must be > 0");
  expect_rejected("turn_rate_deg_s: 20", "turn_rate_deg_s: -20", "navigation.gait.turn_rate_deg_s", "got -20");
  expect_rejected("command_latency_ms: 150", "command_latency_ms: 5000", "navigation.gait.command_latency_ms",
                  "got 5000");
  expect_rejected("speed_time_constant_ms: 150", "speed_time_constant_ms: 150, walk_speed: 1",
                  "navigation.gait.walk_speed", "unknown key");
}
