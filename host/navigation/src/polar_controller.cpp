#include "coopnav/navigation/polar_controller.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {

WheelCommand to_wheels(double v_m_s, double omega_rad_s, const PolarControllerParams& p) noexcept {
  WheelCommand w;
  const double half_base = 0.5 * p.wheel_base_m;
  w.right_rad_s = (v_m_s + omega_rad_s * half_base) / p.wheel_radius_m;
  w.left_rad_s = (v_m_s - omega_rad_s * half_base) / p.wheel_radius_m;
  const double peak = std::max(std::abs(w.right_rad_s), std::abs(w.left_rad_s));
  if (peak > p.max_wheel_rad_s) {
    const double k = p.max_wheel_rad_s / peak;
    w.right_rad_s *= k;
    w.left_rad_s *= k;
    w.saturated = true;
  }
  return w;
}

bool PolarController::arrived(const coopnav::Pose2D& T_world_robot, const PolarTarget& target,
                              double yaw_tolerance_rad) const noexcept {
  const double s = std::hypot(target.x_m - T_world_robot.x_m, target.y_m - T_world_robot.y_m);
  if (s >= p_.arrive_radius_m) return false;
  return !target.yaw_rad || std::abs(wrap_angle(*target.yaw_rad - T_world_robot.yaw_rad)) <= yaw_tolerance_rad;
}

WheelCommand PolarController::update(const coopnav::Pose2D& T_world_robot, const PolarTarget& target,
                                     double dt_s) noexcept {
  const double dx = target.x_m - T_world_robot.x_m;
  const double dy = target.y_m - T_world_robot.y_m;
  const double s = std::hypot(dx, dy);
  double v = 0.0;
  double heading_error = 0.0;
  if (s >= p_.arrive_radius_m) {
    heading_error = wrap_angle(std::atan2(dy, dx) - T_world_robot.yaw_rad);
    const bool reverse = target.drive == Drive::kBackward ||
                         (target.drive == Drive::kAuto && std::abs(heading_error) > kPi / 2 && s < p_.reverse_max_m);
    if (reverse) heading_error = wrap_angle(heading_error + kPi);  // θ from the robot's rear
    if (std::abs(heading_error) < p_.drive_heading_limit_rad) {
      // Drive: the speed falls with the heading error so the robot does not swing wide.
      // A planned straight brakes on a constant deceleration to its end (no
      // slow exponential tail); a free reference uses the distance PI.
      const double speed = target.drive == Drive::kAuto ? p_.kp_distance_1_s * s + p_.ki_distance_1_s2 * int_distance_
                                                        : std::sqrt(2.0 * p_.plan_decel_m_s2 * s);
      v = speed * std::cos(heading_error);
      v = std::clamp(v, 0.0, p_.max_speed_m_s);
      if (reverse) v = -v;
    }
  } else if (target.yaw_rad) {
    heading_error = wrap_angle(*target.yaw_rad - T_world_robot.yaw_rad);
  }
  const double omega_raw = p_.kp_heading_1_s * heading_error + p_.ki_heading_1_s2 * int_heading_;
  const double omega = std::clamp(omega_raw, -p_.max_turn_rate_rad_s, p_.max_turn_rate_rad_s);
  WheelCommand w = to_wheels(v, omega, p_);
  if (omega != omega_raw) w.saturated = true;  // anti-windup as for the wheel limit
  const bool speed_limited = std::abs(v) >= p_.max_speed_m_s;
  if (!w.saturated) {
    if (!speed_limited && s >= p_.arrive_radius_m) int_distance_ += s * dt_s;
    int_heading_ += heading_error * dt_s;
  }
  if (s < p_.arrive_radius_m) int_distance_ = 0.0;
  if (p_.max_wheel_accel_rad_s2 > 0.0 && dt_s > 0.0) {
    // Both wheels' changes scaled by one factor: the largest is within the limit.
    const double max_step = p_.max_wheel_accel_rad_s2 * dt_s;
    const double dl = w.left_rad_s - last_left_, dr = w.right_rad_s - last_right_;
    const double peak = std::max(std::abs(dl), std::abs(dr));
    if (peak > max_step) {
      const double k = max_step / peak;
      w.left_rad_s = last_left_ + k * dl;
      w.right_rad_s = last_right_ + k * dr;
      w.saturated = true;  // the integrators wait while the wheels catch up
    }
  }
  last_left_ = w.left_rad_s;
  last_right_ = w.right_rad_s;
  return w;
}

}  // namespace coopnav::navigation
