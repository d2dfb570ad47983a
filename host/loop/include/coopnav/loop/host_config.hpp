// coopnav/loop/host_config.hpp — everything the host loop is configured with,
// read from one YAML file at start-up (host_config_file.hpp parses and
// validates it; config/sim.yaml and config/robot.yaml are the shipped examples).
//
// Units: SI in these types (metres, radians, seconds, nanoseconds for periods);
// the file gives angles in degrees (keys ending in _deg) and periods in
// milliseconds (keys ending in _ms), as its key names say.
//
// Memory: strings and a std::vector of mission legs; built once at start-up.
// NOT real-time: the loop copies what it needs out of this at construction.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/navigation/follower.hpp"
#include "coopnav/navigation/humanoid_filter.hpp"
#include "coopnav/navigation/humanoid_navigator.hpp"
#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/navigation/mission_sequencer.hpp"
#include "coopnav/navigation/polar_controller.hpp"
#include "coopnav/pose/humanoid_pose.hpp"
#include "coopnav/pose/rhombus_marker_model.hpp"
#include "coopnav/rt/rt_setup.hpp"
#include "coopnav/vision/local_threshold.hpp"

namespace coopnav::loop {

// loop: {period_ms, rt: {sched_fifo, priority, cpu, lock_memory, tune_malloc,
//        prefault_stack_kib, prefault_heap_kib}}
struct LoopSection {
  std::int64_t period_ns = 20'000'000;
  rt::RtSetupRequest rt{};
};

// robot: {wheel_radius_m, baseline_m, ticks_per_rev, max_wheel_rad_s, start: {x_m, y_m, yaw_deg},
//         start_sigma_xy_m, start_sigma_yaw_deg}
struct RobotSection {
  double wheel_radius_m = 0.05;
  double baseline_m = 0.30;
  int ticks_per_rev = 2000;       // encoder counts per wheel revolution (after the gearbox)
  double max_wheel_rad_s = 10.0;  // the wheel boards' velocity limit
  coopnav::Pose2D start{};        // the known start pose (the thesis assumes it known)
  double start_sigma_xy_m = 0.005;
  double start_sigma_yaw_rad = 0.0087;
};

// camera_floor: {device, width_px, height_px, fx, fy, cx, cy, k1, k2, p1, p2, k3,
//   mount: {x_m, y_m, z_m, pitch_deg}, homography: [9 numbers, image -> robot floor] (optional:
//   from the mount when absent), threshold, local_threshold: {block_px, percent}
//   (optional: instead of threshold, darker than percent % of the local mean), hough_votes, frame_period_ms,
//   sigma_image_px, sigma_rho_m, sigma_alpha_deg}
struct FloorCameraSection {
  std::string device;  // V4L2 device ("/dev/video0") for `coopnav run`; unused in sim
  CameraIntrinsics intrinsics{};
  Eigen::Isometry3d T_robot_camera = Eigen::Isometry3d::Identity();
  bool has_homography = false;  // true: H_floor_image given in the file; false: the parser computed it
                                // from the intrinsics and the mount (vision::floor_homography_from_pose)
  Eigen::Matrix3d H_floor_image = Eigen::Matrix3d::Identity();  // image px -> robot floor (m), h33 = 1
  int threshold = 100;                                          // gray level: darker is a joint
  vision::LocalThresholdConfig local_threshold{};               // enabled: instead of threshold
  int hough_votes = 40;                                         // Hough peak threshold
  std::int64_t frame_period_ns = 100'000'000;
  double sigma_image_px = 0.7;
  double sigma_rho_m = 0.003;
  double sigma_alpha_rad = 0.0035;
};

// camera_marker: {device, width_px, height_px, fx, fy, cx, cy, k1, k2, p1, p2, k3,
//   pan_tilt: {pivot_x_m, pivot_y_m, pivot_z_m, camera_x_m, camera_y_m, camera_z_m},
//   marker: {width_m, height_m, centre_height_m, back_offset_m}, frame_period_ms, vertex_sigma_px}
struct MarkerCameraSection {
  std::string device;
  CameraIntrinsics intrinsics{};
  pose::PanTiltMount pan_tilt{};
  Eigen::Vector3d p_pan_tilt_camera_m{0.03, 0.0, 0.05};
  pose::RhombusGeometry marker{};
  pose::MarkerMount marker_mount{};
  std::int64_t frame_period_ns = 100'000'000;
  double vertex_sigma_px = 0.5;
};

// slam: {odometry_noise_gain, calibration_sigma_radius, calibration_sigma_baseline,
//        association_rho_m, association_alpha_deg, max_landmarks}
struct SlamSection {
  double odometry_noise_gain = 0.01;
  double calibration_sigma_radius = 0.001;
  double calibration_sigma_baseline = 0.01;
  double association_rho_m = 0.25;
  double association_alpha_rad = 0.26;
  int max_landmarks = 48;
};

// navigation: {humanoid: {...HumanoidNavigatorParams}, follower: {...FollowerParams},
//   sequencer: {...SequencerParams}, position: {...PolarControllerParams gains and limits},
//   gait: {walk_speed_m_s, backward_speed_m_s, turn_rate_deg_s, speed_time_constant_ms, command_latency_ms}
//   (the humanoid's gait, the motion model of its pose filter: HumanoidGait),
//   obstacles: [{x_min_m, y_min_m, x_max_m, y_max_m}...]}
struct NavigationSection {
  navigation::HumanoidNavigatorParams humanoid{};
  navigation::HumanoidFilterConfig humanoid_filter{};  // gait: from navigation.gait; the noises: defaults
  navigation::FollowerParams follower{};
  navigation::SequencerParams sequencer{};
  navigation::PolarControllerParams position{};  // wheel_radius_m / wheel_base_m come from robot:
  std::vector<navigation::Box> obstacles;
};

// can: {interface ("inprocess" in simulation, or a SocketCAN name: can0, vcan0),
//       heartbeat_timeout_ms}
struct CanSection {
  std::string interface = "inprocess";
  std::int64_t heartbeat_timeout_ns = 300'000'000;  // a wheel board this silent: e-stop and abort
};

// ir: {host, port, repeat_period_ms, lost_stop_ms, server_lost_abort_ms}
struct IrSection {
  std::string host = "127.0.0.1";
  std::uint16_t port = 21000;
  std::int64_t repeat_period_ns = 1'000'000'000;
  std::int64_t tracking_lost_stop_ns = 500'000'000;    // marker unseen this long: humanoid stop
  std::int64_t server_lost_abort_ns = 10'000'000'000;  // IR server gone this long: abort
};

// mission: {humanoid_start: {x_m, y_m, yaw_deg}, legs: [{straight_m} | {turn_deg}...],
//           marker_search_timeout_ms, reposition_timeout_ms, timeout_s}
struct MissionSection {
  coopnav::Pose2D humanoid_start{1.2, 0.0, 0.0};
  std::vector<navigation::MissionLeg> legs;
  std::int64_t marker_search_timeout_ns = 5'000'000'000;  // never found: abort
  std::int64_t reposition_timeout_ns = 15'000'000'000;    // no reachable pose that sees the marker: abort
  std::int64_t timeout_ns = 600'000'000'000;              // whole mission
};

struct HostConfig {
  LoopSection loop;
  RobotSection robot;
  FloorCameraSection camera_floor;
  MarkerCameraSection camera_marker;
  SlamSection slam;
  NavigationSection navigation;
  CanSection can;
  IrSection ir;
  MissionSection mission;
};

}  // namespace coopnav::loop
