#include "coopnav/navigation/humanoid_navigator.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {

using ir::HumanoidCommand;

int HumanoidNavigator::grid_cell(double x_m, double y_m, const PathReference& r, double half_width_m) noexcept {
  // Humanoid position in the path frame at P_F: along = ahead of P_F, cross = left of the path.
  const double dx = x_m - r.x_m, dy = y_m - r.y_m;
  const double c = std::cos(r.path_yaw_rad), s = std::sin(r.path_yaw_rad);
  const double along = c * dx + s * dy;
  const double cross = -s * dx + c * dy;
  const int column = cross > half_width_m ? 0 : (cross < -half_width_m ? 2 : 1);  // left, on, right
  const int row = along > half_width_m ? 0 : (along < -half_width_m ? 2 : 1);     // ahead, at, behind
  return column * 3 + row + 1;
}

NavigatorDecision HumanoidNavigator::emit(int cell, double e_m, double alpha_rad) const noexcept {
  NavigatorDecision d;
  d.mode = mode_;
  d.grid_cell = cell;
  d.e_m = e_m;
  d.alpha_rad = alpha_rad;
  switch (mode_) {
    case HumanoidMode::kStopped: d.command = HumanoidCommand::kStop; break;
    case HumanoidMode::kTurningLeft: d.command = HumanoidCommand::kTurnLeft; break;
    case HumanoidMode::kTurningRight: d.command = HumanoidCommand::kTurnRight; break;
    case HumanoidMode::kWalking: d.command = HumanoidCommand::kWalkForward; break;
  }
  return d;
}

NavigatorDecision HumanoidNavigator::decide(double e_m, double alpha_rad, bool walking_allowed, int cell,
                                            bool final_approach) noexcept {
  const double abs_alpha = std::abs(alpha_rad);
  const bool turning = mode_ == HumanoidMode::kTurningLeft || mode_ == HumanoidMode::kTurningRight;
  if (turning) {
    if (abs_alpha <= p_.turn_done_rad) {
      mode_ = (walking_allowed && e_m > p_.walk_done_m) ? HumanoidMode::kWalking : HumanoidMode::kStopped;
    } else {
      // Keep turning, towards the side α is on now (it may have been overshot).
      mode_ = alpha_rad > 0 ? HumanoidMode::kTurningLeft : HumanoidMode::kTurningRight;
    }
    return emit(cell, e_m, alpha_rad);
  }
  const double start_m = final_approach ? p_.walk_done_m : p_.walk_start_m;
  const bool far = mode_ == HumanoidMode::kWalking ? e_m > p_.walk_done_m : e_m > start_m;
  if (!walking_allowed || !far) {
    mode_ = HumanoidMode::kStopped;
  } else if (abs_alpha > p_.turn_start_rad) {
    mode_ = alpha_rad > 0 ? HumanoidMode::kTurningLeft : HumanoidMode::kTurningRight;  // stop and turn
  } else {
    mode_ = HumanoidMode::kWalking;
  }
  return emit(cell, e_m, alpha_rad);
}

NavigatorDecision HumanoidNavigator::update(const coopnav::Pose2D& T_world_humanoid,
                                            const PathReference& reference) noexcept {
  const double dx = reference.x_m - T_world_humanoid.x_m;
  const double dy = reference.y_m - T_world_humanoid.y_m;
  const double e = std::hypot(dx, dy);
  const double alpha = e > 1e-9 ? wrap_angle(std::atan2(dy, dx) - T_world_humanoid.yaw_rad) : 0.0;
  const int cell = grid_cell(T_world_humanoid.x_m, T_world_humanoid.y_m, reference, p_.grid_half_width_m);
  // Past the reference (top row of Fig. 4.6): wait for it rather than turn round.
  const double along = std::cos(reference.path_yaw_rad) * -dx + std::sin(reference.path_yaw_rad) * -dy;
  const bool ahead_of_reference = along > p_.walk_start_m;
  if (ahead_of_reference && mode_ != HumanoidMode::kTurningLeft && mode_ != HumanoidMode::kTurningRight) {
    mode_ = HumanoidMode::kStopped;
    return emit(cell, e, alpha);
  }
  return decide(e, alpha, true, cell, reference.final_approach);
}

NavigatorDecision HumanoidNavigator::turn_to(const coopnav::Pose2D& T_world_humanoid, double yaw_rad) noexcept {
  const double alpha = wrap_angle(yaw_rad - T_world_humanoid.yaw_rad);
  const bool turning = mode_ == HumanoidMode::kTurningLeft || mode_ == HumanoidMode::kTurningRight;
  // Start only beyond 1.5 v_done, stop within v_done: the hysteresis band of the heading turn.
  if (turning ? std::abs(alpha) <= p_.turn_done_rad : std::abs(alpha) <= 1.5 * p_.turn_done_rad) {
    mode_ = HumanoidMode::kStopped;
  } else {
    mode_ = alpha > 0 ? HumanoidMode::kTurningLeft : HumanoidMode::kTurningRight;
  }
  return emit(5, 0.0, alpha);
}

NavigatorDecision HumanoidNavigator::stop() noexcept {
  mode_ = HumanoidMode::kStopped;
  return emit(5, 0.0, 0.0);
}

}  // namespace coopnav::navigation
