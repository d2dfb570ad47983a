// coopnav/navigation/polar_controller.hpp — position control of the wheeled
// robot in polar coordinates (thesis §1.4.1, after [Vieira 2005]): the
// controlled variables are the distance s to the reference point and the
// heading error θ towards it, each with a PI controller; the result (v, ω) is
// turned into wheel angular velocities within the boards' limits.
//
// Near the reference (s < arrive_radius) the robot turns to the reference
// heading, if one is given, instead of driving. A reference behind the robot
// and nearer than reverse_max_m is reached backwards (v < 0), unless the
// reference says which way to drive (a planned straight: Drive::kForward or
// kBackward; its speed then brakes on plan_decel_m_s2 instead of following
// the distance PI). When a wheel command would exceed the limit both wheels are
// scaled by the same factor (the path's curvature is kept) and the
// integrators stop (clamping anti-windup). Each wheel's command changes by at
// most max_wheel_accel_rad_s2 × dt per period (both wheels' changes scaled by
// one factor), so the boards are never asked for a step; stop() is the
// exception: it zeroes at once (a stop is a stop).
//
// Memory: a few doubles. update() is O(1), noexcept, no allocation: real-time safe.
#pragma once

#include <cstdint>
#include <optional>

#include "coopnav/estimation/pose2d.hpp"

namespace coopnav::navigation {

struct PolarControllerParams {
  double kp_distance_1_s = 0.8;  // v = kp s + ki ∫s   (m/s per m)
  double ki_distance_1_s2 = 0.05;
  double kp_heading_1_s = 2.0;  // ω = kp θ + ki ∫θ   (rad/s per rad)
  double ki_heading_1_s2 = 0.1;
  double max_speed_m_s = 0.3;
  // |ω| limit: the floor camera's view turns by at most this times the frame
  // period between two frames (0.6 rad/s: 3.4° per 100 ms frame), so SLAM's
  // association is not asked to follow a 14° jump (what 10 rad/s wheels give).
  double max_turn_rate_rad_s = 0.6;
  double max_wheel_rad_s = 10.0;  // the wheel boards' velocity limit
  double wheel_radius_m = 0.05;
  double wheel_base_m = 0.30;
  double arrive_radius_m = 0.03;         // closer than this: align the heading, do not drive
  double drive_heading_limit_rad = 1.2;  // |θ| above this: turn on the spot first
  // A target behind the robot and nearer than this is reached backwards
  // (θ measured from the robot's rear): a follower that is a few centimetres
  // too close backs off instead of turning round. 0: never reverse.
  double reverse_max_m = 0.3;
  // Wheel acceleration the controller commands at most (the boards' own
  // setpoint limit is 200 rad/s²); 0: unlimited.
  double max_wheel_accel_rad_s2 = 25.0;
  // A planned straight (Drive::kForward/kBackward) is driven at
  // min(max_speed, √(2 a s)): braking at this deceleration to its end.
  double plan_decel_m_s2 = 0.3;
};

struct WheelCommand {
  double left_rad_s = 0.0;
  double right_rad_s = 0.0;
  bool saturated = false;
};

// Which way to drive to the reference: kAuto reverses only for a near
// reference behind (reverse_max_m).
enum class Drive : std::uint8_t { kAuto, kForward, kBackward };

struct PolarTarget {
  double x_m = 0.0, y_m = 0.0;
  std::optional<double> yaw_rad;  // final heading, if it matters
  Drive drive = Drive::kAuto;
};

class PolarController {
 public:
  explicit PolarController(const PolarControllerParams& params) noexcept : p_(params) {}

  // One control period of dt_s: from the robot's pose to wheel commands.
  WheelCommand update(const coopnav::Pose2D& T_world_robot, const PolarTarget& target, double dt_s) noexcept;
  // Zeroes the integrators (a new reference); the acceleration limit goes on
  // from the last command.
  void reset() noexcept { int_distance_ = int_heading_ = 0.0; }
  // The wheels were commanded zero outside update(): integrators and the
  // acceleration limit's last command to zero.
  void stop() noexcept {
    reset();
    last_left_ = last_right_ = 0.0;
  }
  bool arrived(const coopnav::Pose2D& T_world_robot, const PolarTarget& target,
               double yaw_tolerance_rad) const noexcept;

  const PolarControllerParams& params() const noexcept { return p_; }

 private:
  PolarControllerParams p_;
  double int_distance_ = 0.0;
  double int_heading_ = 0.0;
  double last_left_ = 0.0, last_right_ = 0.0;
};

// Unicycle (v, ω) -> wheel angular velocities (differential drive), scaled
// together so that neither exceeds max_wheel_rad_s.
WheelCommand to_wheels(double v_m_s, double omega_rad_s, const PolarControllerParams& p) noexcept;

}  // namespace coopnav::navigation
