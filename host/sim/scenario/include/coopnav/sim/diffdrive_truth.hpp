// coopnav/sim/diffdrive_truth.hpp — ground truth of a differential-drive robot
// following a scenario path, and the odometry its encoders report.
//
// Per iteration the path gives a commanded displacement (ΔL, Δθ); the wheel
// controller turns the wheels by the angles that produce it with the NOMINAL
// geometry. The robot really moves with the TRUE geometry (wheel radii and
// baseline with the scenario's relative errors) and per-wheel slip (relative,
// Gaussian, seeded std::mt19937), along the exact arc of Eq. 3.8. The encoders
// see the wheel angles quantised to ticks_per_rev (cumulative counts, so the
// quantisation error does not accumulate).
//
// NOT real-time code: plan_iterations() allocates; step() does not.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "coopnav/estimation/odometry_model.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/sim/scenario.hpp"

namespace coopnav::sim {

// The path cut into iterations of at most step_m of travel and step_rad of turn.
std::vector<estimation::RobotDisplacement> plan_iterations(const RobotSpec& robot);

// Nominal geometry (what the odometry and the filter assume).
estimation::DiffDriveGeometry nominal_geometry(const OdometrySpec& odometry) noexcept;

struct TruthStep {
  coopnav::Pose2D T_world_robot;          // true pose after the iteration
  estimation::WheelIncrement odometry;    // encoder increments (quantised)
  estimation::WheelIncrement wheel_true;  // the wheels' true rotation
};

class DiffDriveTruth {
 public:
  DiffDriveTruth(const RobotSpec& robot, const OdometrySpec& odometry, std::uint32_t seed);

  // Advances one iteration; false (out untouched) after the last one.
  bool step(TruthStep& out) noexcept;

  int iteration_count() const noexcept { return static_cast<int>(plan_.size()); }
  int iterations_done() const noexcept { return next_; }
  const coopnav::Pose2D& pose() const noexcept { return pose_; }

 private:
  std::vector<estimation::RobotDisplacement> plan_;
  OdometrySpec odometry_;
  estimation::DiffDriveGeometry nominal_;
  coopnav::Pose2D pose_;
  std::mt19937 rng_;
  std::normal_distribution<double> slip_{0.0, 1.0};
  double wheel_angle_right_rad_ = 0.0, wheel_angle_left_rad_ = 0.0;  // cumulative, true
  long long ticks_right_ = 0, ticks_left_ = 0;                       // cumulative, encoder
  int next_ = 0;
};

}  // namespace coopnav::sim
