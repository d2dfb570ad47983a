#include "coopnav/sim/diffdrive_truth.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::sim {

using estimation::RobotDisplacement;

std::vector<RobotDisplacement> plan_iterations(const RobotSpec& robot) {
  std::vector<RobotDisplacement> plan;
  for (const PathSegment& s : robot.path) {
    double travel_m = 0.0, turn_rad = 0.0;
    switch (s.kind) {
      case PathSegment::Kind::kForward: travel_m = s.forward_m; break;
      case PathSegment::Kind::kRotate: turn_rad = s.angle_rad; break;
      case PathSegment::Kind::kArc:
        travel_m = std::abs(s.angle_rad) * s.radius_m;
        turn_rad = s.angle_rad;
        break;
    }
    const int n = std::max({1, static_cast<int>(std::ceil(std::abs(travel_m) / robot.step_m - 1e-9)),
                            static_cast<int>(std::ceil(std::abs(turn_rad) / robot.step_rad - 1e-9))});
    for (int i = 0; i < n; ++i) plan.push_back({travel_m / n, turn_rad / n});
  }
  return plan;
}

estimation::DiffDriveGeometry nominal_geometry(const OdometrySpec& o) noexcept {
  return {o.wheel_radius_m, o.wheel_radius_m, o.baseline_m};
}

DiffDriveTruth::DiffDriveTruth(const RobotSpec& robot, const OdometrySpec& odometry, std::uint32_t seed)
    : plan_(plan_iterations(robot)),
      odometry_(odometry),
      nominal_(nominal_geometry(odometry)),
      pose_(robot.start),
      rng_(seed) {}

bool DiffDriveTruth::step(TruthStep& out) noexcept {
  if (next_ >= static_cast<int>(plan_.size())) return false;
  const RobotDisplacement cmd = plan_[static_cast<std::size_t>(next_++)];
  // Wheel angles that give the commanded motion with the nominal geometry (inverse of Eq. 3.9).
  const double half_turn_m = cmd.angular_rad * nominal_.baseline_m / 2.0;
  const estimation::WheelIncrement wheels{(cmd.linear_m + half_turn_m) / nominal_.wheel_radius_right_m,
                                          (cmd.linear_m - half_turn_m) / nominal_.wheel_radius_left_m};
  // True motion: true radii and baseline, and slip of each wheel on the floor.
  const double slip_right = 1.0 + odometry_.slip_sigma * slip_(rng_);
  const double slip_left = 1.0 + odometry_.slip_sigma * slip_(rng_);
  const estimation::DiffDriveGeometry truth{
      odometry_.wheel_radius_m * (1.0 + odometry_.wheel_radius_right_error) * slip_right,
      odometry_.wheel_radius_m * (1.0 + odometry_.wheel_radius_left_error) * slip_left,
      odometry_.baseline_m * (1.0 + odometry_.baseline_error)};
  pose_ = estimation::predict_pose(pose_, truth, wheels);
  // Encoders: cumulative angle quantised to ticks.
  const double tick_rad = 2.0 * kPi / odometry_.ticks_per_rev;
  wheel_angle_right_rad_ += wheels.right_rad;
  wheel_angle_left_rad_ += wheels.left_rad;
  const auto ticks_right = static_cast<long long>(std::floor(wheel_angle_right_rad_ / tick_rad));
  const auto ticks_left = static_cast<long long>(std::floor(wheel_angle_left_rad_ / tick_rad));
  out.odometry = {static_cast<double>(ticks_right - ticks_right_) * tick_rad,
                  static_cast<double>(ticks_left - ticks_left_) * tick_rad};
  ticks_right_ = ticks_right;
  ticks_left_ = ticks_left;
  out.wheel_true = wheels;
  out.T_world_robot = pose_;
  return true;
}

}  // namespace coopnav::sim
