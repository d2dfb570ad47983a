// coopnav/sim/humanoid_model.hpp — the simulated Robosapien: its motion
// primitives and the foot slip that keeps it from walking straight open loop
// (thesis §4.8: it cannot walk 5 m straight without the wheeled robot).
//
// The humanoid obeys the last IR command it received (walk forward/backward at
// a fixed speed, turn left/right on the spot at a fixed rate, stop) until the
// next one. Foot slip, per metre walked: a constant yaw drift (same sign for a
// whole run, from the seed), a random-walk heading noise and a lateral slip;
// turning on the spot scatters the turn rate.
//
// Deterministic: the same parameters, seed and command sequence give the same
// trajectory. step() is O(1) and does not allocate (simulation code, not the
// host's real-time loop).
#pragma once

#include <cstdint>
#include <random>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/sim/world_spec.hpp"  // HumanoidParams

namespace coopnav::sim {

class HumanoidModel {
 public:
  HumanoidModel(const HumanoidParams& params, const coopnav::Pose2D& T_world_humanoid, std::uint64_t seed);

  // A command arrived over IR at time t_s; it takes effect after the latency.
  void command(ir::HumanoidCommand c, double t_s) noexcept;
  // Advances the true pose from t_s to t_s + dt_s (dt_s > 0).
  void step(double t_s, double dt_s) noexcept;

  const coopnav::Pose2D& pose() const noexcept { return pose_; }
  ir::HumanoidCommand active_command() const noexcept { return active_; }
  double walked_m() const noexcept { return walked_m_; }
  // The constant yaw drift drawn for this run (rad per metre walked).
  double yaw_drift_rad_per_m() const noexcept { return drift_rad_per_m_; }

 private:
  HumanoidParams params_;
  coopnav::Pose2D pose_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  double drift_rad_per_m_ = 0.0;
  ir::HumanoidCommand active_ = ir::HumanoidCommand::kStop;
  ir::HumanoidCommand pending_ = ir::HumanoidCommand::kStop;
  double pending_at_s_ = -1.0;  // < 0: nothing pending
  double walked_m_ = 0.0;
};

}  // namespace coopnav::sim
