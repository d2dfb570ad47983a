#include "coopnav/sim/humanoid_model.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::sim {

HumanoidModel::HumanoidModel(const HumanoidParams& params, const coopnav::Pose2D& T_world_humanoid, std::uint64_t seed)
    : params_(params), pose_(T_world_humanoid), rng_(seed) {
  // The drift's sign is a property of this humanoid's feet on this floor: one draw per run.
  drift_rad_per_m_ = (rng_() & 1u) ? params_.yaw_drift_rad_per_m : -params_.yaw_drift_rad_per_m;
}

void HumanoidModel::command(ir::HumanoidCommand c, double t_s) noexcept {
  pending_ = c;
  pending_at_s_ = t_s + params_.command_latency_s;
}

void HumanoidModel::step(double t_s, double dt_s) noexcept {
  // A microsecond of slack absorbs the rounding of accumulated step times.
  if (pending_at_s_ >= 0.0 && t_s + dt_s >= pending_at_s_ - 1e-6) {
    active_ = pending_;
    pending_at_s_ = -1.0;
  }
  double speed = 0.0;
  double turn = 0.0;
  switch (active_) {
    case ir::HumanoidCommand::kWalkForward: speed = params_.walk_speed_m_s; break;
    case ir::HumanoidCommand::kWalkBackward: speed = -params_.backward_speed_m_s; break;
    case ir::HumanoidCommand::kTurnLeft: turn = params_.turn_rate_rad_s; break;
    case ir::HumanoidCommand::kTurnRight: turn = -params_.turn_rate_rad_s; break;
    case ir::HumanoidCommand::kStop: break;
  }
  if (turn != 0.0) {
    turn *= 1.0 + params_.turn_rate_noise_ratio * unit_normal_(rng_);
    pose_.yaw_rad = wrap_angle(pose_.yaw_rad + turn * dt_s);
  }
  if (speed != 0.0) {
    const double ds = speed * dt_s;
    const double dist = std::abs(ds);
    // Heading changes over the step: constant drift plus a random walk.
    const double dyaw =
        drift_rad_per_m_ * dist + params_.yaw_noise_rad_per_sqrt_m * std::sqrt(dist) * unit_normal_(rng_);
    const double mid_yaw = pose_.yaw_rad + 0.5 * dyaw;
    const double lateral = params_.lateral_slip_ratio * dist * unit_normal_(rng_);
    pose_.x_m += ds * std::cos(mid_yaw) - lateral * std::sin(mid_yaw);
    pose_.y_m += ds * std::sin(mid_yaw) + lateral * std::cos(mid_yaw);
    pose_.yaw_rad = wrap_angle(pose_.yaw_rad + dyaw);
    walked_m_ += dist;
  }
}

}  // namespace coopnav::sim
