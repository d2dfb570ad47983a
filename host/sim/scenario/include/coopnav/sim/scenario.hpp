// coopnav/sim/scenario.hpp — scenario files (YAML): the floor, the robot's start
// and path, the floor camera, the odometry error model and the filter settings
// of one simulated run. Lengths in metres, angles in degrees CCW from the world
// x-axis in the file (radians in these types). docs/scenarios.md describes
// every key; tools/scenarios/ holds the bundled files.
//
// Keys of the SLAM sections (all required unless marked optional):
//   seed                                   integer
//   floor: lines: [{rho_m, alpha_deg}...]  or  grid: {spacing_x_m, spacing_y_m,
//          count_x, count_y, origin_x_m, origin_y_m, rotation_deg}
//          line_width_m, tile_gray, line_gray (optional appearance)
//          lighting: {gradient_per_m, gradient_deg, min_light,
//                     shadow: {rho_m, alpha_deg, light}} (optional, FloorLighting)
//   robot: start: {x_m, y_m, yaw_deg}
//          path: [{forward_m: d} | {rotate_deg: a} | {arc: {radius_m, angle_deg}}]
//                (required by the SLAM experiment; optional in a file with a
//                `mission`, where the host drives the robot)
//          step_m, step_deg (optional: largest motion per iteration)
//   camera_floor: {width_px, height_px, hfov_deg, mount: {x_m, y_m, z_m, pitch_deg},
//          noise_sigma_gray, supersample, threshold (optional),
//          local_threshold: {block_px, percent} (optional: instead of threshold)}
//   odometry: {wheel_radius_m, baseline_m, ticks_per_rev, wheel_radius_right_error,
//          wheel_radius_left_error, baseline_error, slip_sigma, noise_gain (optional)}
//   filter: (optional) {sigma_image_px, sigma_rho_m, sigma_alpha_deg, initial_sigma_xy_m,
//          initial_sigma_yaw_deg, calibration_sigma_radius, calibration_sigma_baseline}
// The world sections (humanoid, obstacles, camera_marker, mission) are parsed
// by world_spec.hpp out of the same document. The top-level dispatch here
// knows every section of a scenario file (kScenarioSections); any other
// top-level key, and unknown, missing or mistyped keys inside a section, throw
// ScenarioError naming the file, line and key ("file.yaml:12: key 'a.b': ...").
//
// NOT real-time code: parsing allocates and throws (start-up configuration).
// Cost O(size of the file).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "coopnav/common/yaml_reader.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/sim/floor_renderer.hpp"
#include "coopnav/vision/local_threshold.hpp"

namespace coopnav::sim {

// Scenario files share the configuration reader (coopnav/common/yaml_reader.hpp).
using ScenarioError = ConfigError;

// Bounds of the lists a scenario file may hold (a floor has tens of lines, a
// path tens of entries); every length key is within +-1000 m (YamlReader).
inline constexpr std::size_t kMaxFloorLines = 500;
inline constexpr std::size_t kMaxPathSegments = 1000;

struct PathSegment {
  enum class Kind { kForward, kRotate, kArc };
  Kind kind = Kind::kForward;
  double forward_m = 0.0;  // kForward (negative: backwards)
  double angle_rad = 0.0;  // kRotate (in place) and kArc (CCW positive)
  double radius_m = 0.0;   // kArc (> 0)
};

struct FloorSpec {
  std::vector<FloorLine> lines;  // world frame, canonical; a grid is expanded here
  FloorAppearance appearance;
};

struct RobotSpec {
  coopnav::Pose2D start;          // T_world_robot at the start (unknown to the filter)
  std::vector<PathSegment> path;  // empty only in a file with a `mission` (RobotPathRule::kOptional)
  double step_m = 0.03;           // an iteration moves at most this far ...
  double step_rad = 0.1047;       // ... or turns at most this much (6°)
};

struct CameraMount {  // floor camera on the robot (robot frame: x forward, y left, z up)
  double x_m = 0.0, y_m = 0.0, z_m = 0.3;
  double pitch_rad = 1.5708;  // downward tilt of the optical axis from the horizontal
};

struct CameraFloorSpec {
  int width_px = 160;
  int height_px = 120;
  double hfov_rad = 1.0;                                    // horizontal field of view of the pinhole part
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;  // lens distortion (OpenCV model), optional
  CameraMount mount;
  double noise_sigma_gray = 0.0;  // pixel noise, 0..255 scale
  int supersample = 2;
  int threshold = 128;                             // off-line binarisation threshold (thesis §3.4.1)
  vision::LocalThresholdConfig local_threshold{};  // enabled: instead of threshold (uneven light)
};

struct OdometrySpec {
  double wheel_radius_m = 0.03;  // nominal (what the filter and odometry assume)
  double baseline_m = 0.25;
  int ticks_per_rev = 2048;               // encoder quantisation
  double wheel_radius_right_error = 0.0;  // true = nominal * (1 + error)
  double wheel_radius_left_error = 0.0;
  double baseline_error = 0.0;
  double slip_sigma = 0.0;  // relative per-iteration wheel slip, standard deviation
  double noise_gain = 0.0;  // M_R = M_L of Eq. 3.17 for the filter (0: derived, see slam_experiment)
};

struct FilterSpec {
  double sigma_image_px = 0.5;  // line end points' uncertainty across the image line
  double sigma_rho_m = 0.002;   // added floor terms of Q
  double sigma_alpha_rad = 0.0035;
  double initial_sigma_xy_m = 1e-4;
  double initial_sigma_yaw_rad = 1e-4;
  // Prior σ of the odometry calibration the filter estimates (relative errors
  // of each wheel radius and of the baseline; EkfSlamConfig::odometry_param_sigma).
  double calibration_sigma_radius = 0.005;
  double calibration_sigma_baseline = 0.03;
  // Not read from the file: `coopnav slam --turn-noise / --init-sigma / --unique-gate` set
  // them (EkfSlamConfig's rotation_noise_fraction, init_max_sigma_*; off by default).
  double rotation_noise_fraction = 0.0;
  double unique_candidate_gate = 30.0;  // estimation::kUniqueCandidateGate; 9.2103 (the gate): off
  double init_max_sigma_rho_m = std::numeric_limits<double>::infinity();
  double init_max_sigma_alpha_rad = std::numeric_limits<double>::infinity();
};

struct Scenario {
  std::string source;  // file name (for messages)
  std::uint32_t seed = 1;
  FloorSpec floor;
  RobotSpec robot;
  CameraFloorSpec camera_floor;
  OdometrySpec odometry;
  FilterSpec filter;
};

// Every top-level section a scenario file may hold: the SLAM sections parsed
// here and the world sections parsed by world_spec.cpp.
inline constexpr std::string_view kScenarioSections[] = {
    "seed",     "floor",     "robot",         "camera_floor", "odometry", "filter",  // this file
    "humanoid", "obstacles", "camera_marker", "mission"};                            // world_spec.hpp

// Whether `robot.path` must be given: the SLAM experiment drives the robot
// along it (kRequired); in a mission the host drives the robot (kOptional).
enum class RobotPathRule { kRequired, kOptional };

// The YAML document of `yaml_text`; a syntax error throws ScenarioError
// "source:line: not valid YAML: ...".
YAML::Node load_scenario_yaml(const std::string& yaml_text, const std::string& source);
// The whole text of a file; throws ScenarioError naming it when it cannot be read.
std::string read_scenario_file(const std::string& path);

// The SLAM sections of a loaded document; `source` names the file in errors
// and in Scenario::source. Every top-level key must be in kScenarioSections
// (the world sections are left to world_spec.hpp). Throws ScenarioError.
Scenario parse_scenario_sections(const YAML::Node& root, const std::string& source, RobotPathRule path_rule);

// Parses YAML text for the SLAM experiment (robot.path required); `source`
// names it in error messages ("file.yaml:12: ...").
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);
// Reads and parses a file. Throws ScenarioError (also when the file cannot be read).
Scenario load_scenario(const std::string& path);

}  // namespace coopnav::sim
