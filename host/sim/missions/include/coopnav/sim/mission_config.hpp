// coopnav/sim/mission_config.hpp — the host configuration for a simulated
// mission: the tunable sections (loop, slam, navigation, ir timings, can
// timeout) from a base HostConfig (config/sim.yaml or the defaults), and
// everything the simulated world defines from the scenario, as a perfect
// calibration would give it: nominal wheel radius, baseline and encoder
// resolution, both cameras' intrinsics and mounts, the robot's known start
// pose, the humanoid's start and the mission legs, the obstacles (as their
// axis-aligned bounding boxes), the IRTrans port of the world's server.
//
// NOT real-time: start-up code (allocates, throws std::invalid_argument when
// the scenario has no mission).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "coopnav/loop/host_config.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace coopnav::sim {

loop::HostConfig mission_host_config(const WorldScenario& scenario, const loop::HostConfig& base,
                                     std::uint16_t irtrans_port);

// What a configuration file for the real-interface twin (config/twin.yaml,
// `coopnav twin`) must agree on with the scenario the twin simulates: every
// value mission_host_config() takes from the scenario. One line per value
// that differs, naming the configuration key and both values ("camera_floor.fx:
// the file says 140, the scenario 138.564"); empty when they agree (numbers
// within 1e-6 relative).
std::vector<std::string> scenario_mismatches(const WorldScenario& scenario, const loop::HostConfig& config);

}  // namespace coopnav::sim
