// coopnav/sim/world_robot.hpp — the wheeled robot's true planar motion in the
// world simulator, driven by the wheel rotations the plants produce.
//
// Each 1 ms tick the two wheel plants report how far their wheels turned;
// the robot moves along the exact arc of Eq. 3.8 (Eq. 3.9 for ΔL, Δθ; the
// straight limit Eq. 3.10) with the TRUE geometry: the scenario's nominal
// radius and baseline times (1 + error), as DiffDriveTruth uses them. Slip:
// the scenario's slip_sigma is the relative wheel slip per iteration of
// robot.step_m of travel (DiffDriveTruth's unit); per tick the travel of each
// wheel, d, gets an error slip_sigma * sqrt(step_m * |d|) * N(0, 1), so the
// variance per metre travelled is the same whatever the tick (a random walk).
// Seeded std::mt19937: deterministic.
//
// Memory: ~5 KiB inline (PRNG), no heap. advance() O(1), noexcept, allocation free.
#pragma once

#include <cstdint>
#include <random>

#include "coopnav/estimation/odometry_model.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/sim/scenario.hpp"

namespace coopnav::sim {

// The true wheel radii and baseline of the scenario's robot.
estimation::DiffDriveGeometry true_geometry(const OdometrySpec& odometry) noexcept;

class TrueDiffDrive {
 public:
  TrueDiffDrive(const OdometrySpec& odometry, double slip_reference_m, const coopnav::Pose2D& start,
                std::uint32_t seed) noexcept;

  // The wheels turned by these angles (rad, positive = driving forward) during one tick.
  void advance(const estimation::WheelIncrement& wheels) noexcept;

  const coopnav::Pose2D& pose() const noexcept { return pose_; }
  const estimation::DiffDriveGeometry& geometry() const noexcept { return geometry_; }
  double travelled_m() const noexcept { return travelled_m_; }

 private:
  estimation::DiffDriveGeometry geometry_;
  double slip_sigma_;
  double slip_reference_m_;
  coopnav::Pose2D pose_;
  std::mt19937 rng_;
  std::normal_distribution<double> unit_normal_{0.0, 1.0};
  double travelled_m_ = 0.0;
};

}  // namespace coopnav::sim
