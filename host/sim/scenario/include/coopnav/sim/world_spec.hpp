// coopnav/sim/world_spec.hpp — the world simulator's own scenario sections:
// the humanoid (start pose, gait, foot slip), box obstacles, the marker camera
// on the pan-tilt head and the mission of the main job. They sit in
// the same YAML file as the SLAM sections (scenario.hpp); parse_world_scenario()
// loads the document once and parses both from it. docs/scenarios.md
// describes every key; tools/scenarios/straight5m.yaml and curve90.yaml are
// the bundled mission files.
//
// Keys (lengths in metres, angles in degrees CCW in the file):
//   humanoid: (optional; required with a mission) {start: {x_m, y_m, yaw_deg},
//          walk_speed_m_s, backward_speed_m_s, turn_rate_deg_s, yaw_drift_deg_per_m,
//          yaw_noise_deg_per_sqrt_m, lateral_slip_ratio, turn_rate_noise_ratio,
//          command_latency_s (all but start optional: HumanoidParams defaults)}
//   obstacles: (optional) [{x_m, y_m, yaw_deg, length_m, width_m, height_m, gray (optional)}...]
//   camera_marker: (optional) {width_px, height_px, hfov_deg,
//          k1, k2, p1, p2, k3 (optional lens distortion, OpenCV model),
//          mount: {x_m, y_m, z_m (pan-tilt pivot on the robot), forward_m, up_m
//                  (camera centre from the pivot, in the head frame)},
//          noise_sigma_gray, supersample (optional)}
//   mission: (optional) [{straight_m: d} | {turn_deg: a}...]: 1..kMaxLegs legs,
//          each exactly one key; straight_m > 0; turn_deg != 0, |turn_deg| <= 180,
//          positive = counter-clockwise (on the spot). The ideal path starts at
//          humanoid.start along its heading (navigation::MissionPath). With a
//          mission, robot.path may be left out (the host drives the robot).
// Unknown, missing or mistyped keys throw ScenarioError naming the file, the
// key and its line, like the SLAM parser.
//
// NOT real-time code: parsing allocates and throws (start-up configuration).
// Cost O(size of the file).
#pragma once

#include <string>
#include <vector>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/pose/pan_tilt_mount.hpp"
#include "coopnav/sim/scenario.hpp"

namespace coopnav::sim {

// A box standing on the floor: centre (x_m, y_m), rotated by yaw_rad; length
// along its own x, width along its own y, height up. Uniform gray.
struct BoxObstacle {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;
  double length_m = 0.3, width_m = 0.3, height_m = 0.3;
  double gray = 0.45;  // 0..1
};

// The humanoid's gait and its errors (HumanoidModel, humanoid_model.hpp).
struct HumanoidParams {
  double walk_speed_m_s = 0.08;  // forward
  double backward_speed_m_s = 0.06;
  double turn_rate_rad_s = 0.35;            // on the spot, either way
  double yaw_drift_rad_per_m = 0.07;        // 4°/m: about 0.87 m lateral drift over 5 m open loop
  double yaw_noise_rad_per_sqrt_m = 0.015;  // random walk of the heading while walking
  double lateral_slip_ratio = 0.02;         // sideways slip per metre walked (random sign per step)
  double turn_rate_noise_ratio = 0.05;      // relative scatter of the turn rate
  double command_latency_s = 0.15;          // IR transmission and gait start
};

struct HumanoidSpec {
  coopnav::Pose2D start{1.0, 0.0, 0.0};  // T_world_humanoid at t = 0
  HumanoidParams params{};
};

struct CameraMarkerSpec {
  int width_px = 160;
  int height_px = 120;
  double hfov_rad = 1.0;
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
  // The file's mount: {x_m, y_m, z_m} is the pan-tilt pivot in the robot frame
  // (pose::PanTiltMount: pan about z, positive left, then tilt about the head's
  // y, positive downwards); the camera centre sits at (forward_m, 0, up_m) in
  // the head frame, its optical axis along head x (pose::T_pan_tilt_camera_forward).
  pose::PanTiltMount pan_tilt{Eigen::Vector3d(0.05, 0.0, 0.45)};
  Eigen::Vector3d p_pan_tilt_camera_m{0.03, 0.0, 0.05};
  double noise_sigma_gray = 0.0;
  int supersample = 2;
};

struct WorldSpec {
  HumanoidSpec humanoid{};    // defaults when the file has no `humanoid`
  bool has_humanoid = false;  // the file has a `humanoid` section (always true with a mission)
  std::vector<BoxObstacle> obstacles;
  CameraMarkerSpec camera_marker{};
  // The mission legs in file order (kStraight: metres, kTurn: radians CCW);
  // empty: the file has no `mission`. At most navigation::kMaxLegs, each
  // valid for navigation::MissionPath::build() from humanoid.start.
  std::vector<navigation::MissionLeg> mission;
};

struct WorldScenario {
  Scenario scenario;  // the SLAM sections (scenario.hpp)
  WorldSpec world;    // this file's sections
};

// The world sections of a loaded document (the SLAM sections are left to
// parse_scenario_sections(), which also rejects unknown top-level keys).
// Throws ScenarioError.
WorldSpec parse_world_sections(const YAML::Node& root, const std::string& source);

// One file with both: loads the document once, parses the SLAM sections
// (robot.path optional when there is a `mission`) and the world sections.
WorldScenario parse_world_scenario(const std::string& yaml_text, const std::string& source);
WorldScenario load_world_scenario(const std::string& path);

}  // namespace coopnav::sim
