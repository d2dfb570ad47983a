// Fuzz target: the simulator's scenario readers (host/sim scenario and
// world_spec: parse_world_scenario, the SLAM sections and the world sections
// of one file) on arbitrary text; seeds are tools/scenarios/*.yaml.
//
// Invariants:
//  - accepted, or refused with a ConfigError (= ScenarioError) "SOURCE:LINE:
//    key '...': ..." (fuzz_yaml.hpp); no other exception;
//  - an accepted scenario keeps what scenario.hpp and world_spec.hpp promise:
//    at most kMaxFloorLines floor lines and kMaxPathSegments path entries,
//    every number finite, camera sizes positive, arcs with a positive radius,
//    a path unless there is a mission, a mission of 1..kMaxLegs legs that
//    MissionPath::build accepts from humanoid.start, box sizes positive and
//    grays in [0, 1].
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>

#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "fuzz_yaml.hpp"

using namespace coopnav;

namespace {

bool finite(std::initializer_list<double> values) {
  for (double v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz-scenario.yaml";
  sim::WorldScenario w;
  if (!fuzz::accepted_or_refused(text, source, [&] { w = sim::parse_world_scenario(text, source); })) return 0;

  const sim::Scenario& s = w.scenario;
  FUZZ_CHECK(s.floor.lines.size() <= sim::kMaxFloorLines, "floor lines " + std::to_string(s.floor.lines.size()));
  FUZZ_CHECK(s.robot.path.size() <= sim::kMaxPathSegments, "path entries");
  FUZZ_CHECK(!s.robot.path.empty() || !w.world.mission.empty(), "no path and no mission");
  for (const sim::FloorLine& l : s.floor.lines) {
    FUZZ_CHECK(finite({l.rho_m, l.alpha_rad}), "a floor line not finite");
  }
  for (const sim::PathSegment& p : s.robot.path) {
    FUZZ_CHECK(finite({p.forward_m, p.angle_rad, p.radius_m}), "a path entry not finite");
    if (p.kind == sim::PathSegment::Kind::kArc) FUZZ_CHECK(p.radius_m > 0, "an arc with radius <= 0");
  }
  FUZZ_CHECK(finite({s.robot.start.x_m, s.robot.start.y_m, s.robot.start.yaw_rad, s.robot.step_m, s.robot.step_rad}),
             "robot start or step not finite");
  FUZZ_CHECK(s.robot.step_m > 0 && s.robot.step_rad > 0, "robot step <= 0");
  FUZZ_CHECK(s.camera_floor.width_px > 0 && s.camera_floor.height_px > 0 && s.camera_floor.supersample > 0,
             "camera_floor size");
  FUZZ_CHECK(finite({s.camera_floor.hfov_rad, s.camera_floor.mount.x_m, s.camera_floor.mount.y_m,
                     s.camera_floor.mount.z_m, s.camera_floor.mount.pitch_rad, s.camera_floor.noise_sigma_gray}),
             "camera_floor not finite");
  FUZZ_CHECK(finite({s.odometry.wheel_radius_m, s.odometry.baseline_m, s.odometry.slip_sigma, s.odometry.noise_gain}) &&
                 s.odometry.wheel_radius_m > 0 && s.odometry.baseline_m > 0 && s.odometry.ticks_per_rev > 0,
             "odometry");
  FUZZ_CHECK(finite({s.filter.sigma_image_px, s.filter.sigma_rho_m, s.filter.sigma_alpha_rad,
                     s.filter.initial_sigma_xy_m, s.filter.initial_sigma_yaw_rad}),
             "filter not finite");

  const sim::WorldSpec& ws = w.world;
  FUZZ_CHECK(ws.mission.size() <= navigation::kMaxLegs, "mission legs");
  if (!ws.mission.empty()) {
    FUZZ_CHECK(ws.has_humanoid, "a mission without a humanoid section");
    navigation::MissionPath path;
    FUZZ_CHECK(path.build(ws.humanoid.start, ws.mission.data(), ws.mission.size()),
               "an accepted mission that MissionPath::build refuses");
  }
  FUZZ_CHECK(finite({ws.humanoid.start.x_m, ws.humanoid.start.y_m, ws.humanoid.start.yaw_rad}), "humanoid start");
  for (const sim::BoxObstacle& b : ws.obstacles) {
    FUZZ_CHECK(finite({b.x_m, b.y_m, b.yaw_rad, b.length_m, b.width_m, b.height_m, b.gray}), "a box not finite");
    FUZZ_CHECK(b.length_m > 0 && b.width_m > 0 && b.height_m > 0 && b.gray >= 0 && b.gray <= 1, "a box's size or gray");
  }
  const sim::CameraMarkerSpec& m = ws.camera_marker;
  FUZZ_CHECK(m.width_px > 0 && m.height_px > 0 && m.supersample > 0, "camera_marker size");
  FUZZ_CHECK(finite({m.hfov_rad, m.k1, m.k2, m.p1, m.p2, m.k3, m.noise_sigma_gray, m.pan_tilt.pivot_robot_m.x(),
                     m.pan_tilt.pivot_robot_m.y(), m.pan_tilt.pivot_robot_m.z(), m.p_pan_tilt_camera_m.x(),
                     m.p_pan_tilt_camera_m.z()}),
             "camera_marker not finite");
  return 0;
}
