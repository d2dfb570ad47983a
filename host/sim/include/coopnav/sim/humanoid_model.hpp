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

namespace coopnav::sim {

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
