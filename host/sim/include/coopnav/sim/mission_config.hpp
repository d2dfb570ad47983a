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

#include "coopnav/loop/host_config.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace coopnav::sim {

loop::HostConfig mission_host_config(const WorldScenario& scenario, const loop::HostConfig& base,
                                     std::uint16_t irtrans_port);

}  // namespace coopnav::sim
