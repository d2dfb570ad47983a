// Shared by the mission tests: the bundled scenarios and host configuration,
// and a shortened mission for the tests that need only a few hundred cycles.
#pragma once

#include <string>

#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/sim/mission_run.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace coopnav::sim::mission_test {

inline WorldScenario bundled(const std::string& name) {
  return load_world_scenario(std::string(COOPNAV_SCENARIO_DIR) + "/" + name + ".yaml");
}

inline loop::HostConfig sim_config() { return loop::load_host_config(std::string(COOPNAV_CONFIG_DIR) + "/sim.yaml"); }

// straight5m (or another bundled straight mission, e.g. straight5m-lens) cut to one straight leg of `metres`.
inline WorldScenario short_straight(double metres, const std::string& name = "straight5m") {
  WorldScenario w = bundled(name);
  w.world.mission = {{navigation::MissionLeg::Kind::kStraight, metres}};
  return w;
}

// Both cameras (camera_floor and camera_marker) at width x height.
inline WorldScenario at_resolution(WorldScenario w, int width_px, int height_px) {
  w.scenario.camera_floor.width_px = width_px;
  w.scenario.camera_floor.height_px = height_px;
  w.world.camera_marker.width_px = width_px;
  w.world.camera_marker.height_px = height_px;
  return w;
}

// curve90 (or curve90-lens) cut short: 0.3 m, the 90° curve, 0.3 m (the
// first repositioning plan comes after the curve's first step, about 20 s in).
inline WorldScenario short_curve(const std::string& name = "curve90") {
  WorldScenario ws = bundled(name);
  using Kind = navigation::MissionLeg::Kind;
  ws.world.mission = {{Kind::kStraight, 0.3}, {Kind::kTurn, 1.5707963267948966}, {Kind::kStraight, 0.3}};
  return ws;
}

}  // namespace coopnav::sim::mission_test
