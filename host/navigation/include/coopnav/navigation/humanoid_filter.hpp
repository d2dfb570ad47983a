// coopnav/navigation/humanoid_filter.hpp — a constant-size extended Kalman
// filter on the humanoid's floor pose and walking speed, s = (x, y, θ, v).
//
// Motion model: the IR command in force (ir_codes.hpp) with the gait's speeds.
//   kWalkForward: v → +walk_speed, kWalkBackward: v → −backward_speed,
//   kStop / kTurnLeft / kTurnRight: v → 0, with a first-order lag
//   (v += (v_cmd − v)·(1 − exp(−dt/τ)), τ = speed_time_constant_s: the gait's start
//   and stop); θ turns at ±turn_rate while a turn is in force;
//   x += v·cos θ·dt, y += v·sin θ·dt. A command takes effect
//   command_latency_s after predict() first sees it (IR transmission and the
//   gait's start); a newer command arriving before that replaces it at once.
// Process noise (per second, added as Q·dt): the speed's and heading's random
// walk, a relative scatter of the turn rate while turning, and sideways slip
// proportional to the speed.
//
// Measurement: a floor pose (x, y, θ) from the marker (humanoid_pose.hpp) with
// its 3x3 covariance. The innovation's squared Mahalanobis distance
// d² = yᵀ S⁻¹ y is gated: above gate_chi2 the pose is rejected (a wrong-branch
// marker pose, a detector outlier); if an alternative pose is given (the
// marker's other planar minimum, HumanoidPoseEstimate::world_humanoid_alternative)
// and passes the gate, it is used instead. After reinit_after_rejections
// consecutive rejections the filter restarts from the next measurement (it
// has lost the humanoid, e.g. after a missed command).
//
// Memory: sizeof(HumanoidPoseFilter) = 320 bytes on x86-64, fixed. Every call O(1) (4x4 and
// 3x3 matrices), no allocation, no exceptions, real-time safe.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "coopnav/common/pose2d.hpp"
#include "coopnav/ir/ir_codes.hpp"

namespace coopnav::navigation {

// The humanoid's gait as the motion model sees it (the simulator's defaults:
// sim/humanoid_model.hpp HumanoidParams).
struct HumanoidGait {
  double walk_speed_m_s = 0.08;
  double backward_speed_m_s = 0.06;
  double turn_rate_rad_s = 0.35;
  double speed_time_constant_s = 0.15;  // lag of the speed behind the command
  double command_latency_s = 0.0;       // from the command's hand-over to its effect
};

struct HumanoidFilterConfig {
  HumanoidGait gait{};
  double speed_noise_m_s_per_sqrt_s = 0.02;    // random walk of v
  double heading_noise_rad_per_sqrt_s = 0.02;  // random walk of θ
  double turn_rate_noise_ratio = 0.1;          // 1σ of the turn rate / turn rate, while turning
  double lateral_slip_ratio = 0.05;            // 1σ sideways speed / |v|
  double position_noise_m_per_sqrt_s = 0.005;  // anything else
  double initial_speed_sigma_m_s = 0.08;       // v's 1σ at (re)initialisation (v = 0)
  double gate_chi2 = 11.34;                    // χ²(3) at 99 %
  int reinit_after_rejections = 8;             // consecutive rejections before a restart
  double min_measurement_variance = 1e-8;      // floor on the measurement covariance's diagonal
};

enum class FilterUpdate : std::uint8_t {
  kInitialised = 0,      // first measurement (or after a restart): the state is set to it
  kAccepted,             // within the gate
  kAcceptedAlternative,  // the measurement failed the gate, the alternative passed and was used
  kRejected,             // outside the gate: state unchanged (prediction only)
  kBadMeasurement,       // non-finite pose or covariance not positive definite: ignored
};

struct HumanoidFilterCounters {
  std::uint32_t accepted = 0;
  std::uint32_t accepted_alternative = 0;
  std::uint32_t rejected = 0;
  std::uint32_t bad = 0;
  std::uint32_t initialisations = 0;  // including restarts after reinit_after_rejections
};

class HumanoidPoseFilter {
 public:
  using State = Eigen::Vector4d;  // x_m, y_m, yaw_rad, v_m_s
  using Covariance = Eigen::Matrix4d;

  explicit HumanoidPoseFilter(const HumanoidFilterConfig& config = HumanoidFilterConfig{}) noexcept;

  // Forget the state (the next measurement initialises).
  void reset() noexcept;  // the command state too (kStop in force)

  // Advance by dt_s (> 0, else nothing happens) under `command`. No-op before initialisation.
  void predict(ir::HumanoidCommand command, double dt_s) noexcept;

  // Fuse a measured floor pose with covariance (x_m, y_m, yaw_rad).
  // `alternative` (optional): the other candidate pose, same covariance.
  // `mahalanobis_sq` (optional): d² of the measurement (or 0 on initialisation).
  FilterUpdate update(const Pose2D& measured, const Eigen::Matrix3d& covariance, const Pose2D* alternative = nullptr,
                      double* mahalanobis_sq = nullptr) noexcept;

  bool initialised() const noexcept { return initialised_; }
  Pose2D pose() const noexcept { return {s_(0), s_(1), s_(2)}; }
  double speed_m_s() const noexcept { return s_(3); }
  const State& state() const noexcept { return s_; }
  const Covariance& covariance() const noexcept { return P_; }
  const HumanoidFilterCounters& counters() const noexcept { return counters_; }

 private:
  // d² of z against the prediction; false if S is not positive definite.
  bool innovation(const Pose2D& z, const Eigen::Matrix3d& R, Eigen::Vector3d& y, Eigen::Matrix3d& S,
                  double& d2) const noexcept;
  void initialise(const Pose2D& z, const Eigen::Matrix3d& R) noexcept;
  void step(ir::HumanoidCommand in_force, double dt_s) noexcept;
  void correct(const Eigen::Vector3d& y, const Eigen::Matrix3d& S, const Eigen::Matrix3d& R) noexcept;

  HumanoidFilterConfig config_;
  State s_ = State::Zero();
  Covariance P_ = Covariance::Zero();
  bool initialised_ = false;
  ir::HumanoidCommand in_force_ = ir::HumanoidCommand::kStop;   // what the humanoid does now
  ir::HumanoidCommand requested_ = ir::HumanoidCommand::kStop;  // the last command handed over
  double pending_s_ = 0.0;                                      // until requested_ takes effect
  int consecutive_rejections_ = 0;
  HumanoidFilterCounters counters_{};
};

}  // namespace coopnav::navigation
