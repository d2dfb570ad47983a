// coopnav/runner/mission_sample.hpp — one loop cycle as a point of the
// mission record's plots (telemetry::MissionSample): what the simulator's
// run and `coopnav replay` both record, with the true poses where they are
// known (the estimates otherwise). Not real-time code (called off the loop
// thread); O(1), no allocation.
#pragma once

#include "coopnav/common/pose2d.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/telemetry/mission_record.hpp"

namespace coopnav::runner {

inline telemetry::MissionSample mission_sample(const loop::CycleSnapshot& s, double t_s,
                                               const coopnav::Pose2D& robot_true,
                                               const coopnav::Pose2D& humanoid_true) noexcept {
  telemetry::MissionSample m;
  m.t_s = t_s;
  m.robot_true = robot_true;
  m.robot_estimate = s.robot;
  m.humanoid_true = humanoid_true;
  m.humanoid_estimate = s.humanoid;
  m.humanoid_estimate_valid = s.humanoid_valid;
  m.pan_rad = s.pan_rad;
  m.humanoid_command = static_cast<int>(s.command);
  m.follower_mode = static_cast<int>(s.follower);
  m.mission_phase = static_cast<int>(s.phase);
  m.landmarks = s.landmarks;
  return m;
}

}  // namespace coopnav::runner
