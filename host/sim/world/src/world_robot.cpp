// True differential-drive motion; see world_robot.hpp.
#include "coopnav/sim/world_robot.hpp"

#include <cmath>

namespace coopnav::sim {

estimation::DiffDriveGeometry true_geometry(const OdometrySpec& o) noexcept {
  return {o.wheel_radius_m * (1.0 + o.wheel_radius_right_error), o.wheel_radius_m * (1.0 + o.wheel_radius_left_error),
          o.baseline_m * (1.0 + o.baseline_error)};
}

TrueDiffDrive::TrueDiffDrive(const OdometrySpec& odometry, double slip_reference_m, const coopnav::Pose2D& start,
                             std::uint32_t seed) noexcept
    : geometry_(true_geometry(odometry)),
      slip_sigma_(odometry.slip_sigma),
      slip_reference_m_(slip_reference_m),
      pose_(start),
      rng_(seed) {}

void TrueDiffDrive::advance(const estimation::WheelIncrement& wheels) noexcept {
  estimation::WheelIncrement effective = wheels;
  if (slip_sigma_ > 0.0) {
    // Slip as an error of each wheel's travel on the floor, in wheel angle.
    const double d_right_m = std::abs(wheels.right_rad) * geometry_.wheel_radius_right_m;
    const double d_left_m = std::abs(wheels.left_rad) * geometry_.wheel_radius_left_m;
    const double e_right = slip_sigma_ * std::sqrt(slip_reference_m_ * d_right_m) * unit_normal_(rng_);
    const double e_left = slip_sigma_ * std::sqrt(slip_reference_m_ * d_left_m) * unit_normal_(rng_);
    effective.right_rad += e_right / geometry_.wheel_radius_right_m;
    effective.left_rad += e_left / geometry_.wheel_radius_left_m;
  }
  const estimation::RobotDisplacement d = estimation::robot_displacement(geometry_, effective);  // Eq. 3.9
  pose_ = estimation::predict_pose(pose_, geometry_, effective);                                 // Eq. 3.8 / 3.10
  travelled_m_ += std::abs(d.linear_m);
}

}  // namespace coopnav::sim
