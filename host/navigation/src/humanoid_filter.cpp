#include "coopnav/navigation/humanoid_filter.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {
namespace {

struct Motion {
  double v_cmd_m_s = 0.0;
  double turn_rad_s = 0.0;
};

Motion motion_of(ir::HumanoidCommand c, const HumanoidGait& g) noexcept {
  switch (c) {
    case ir::HumanoidCommand::kWalkForward: return {g.walk_speed_m_s, 0.0};
    case ir::HumanoidCommand::kWalkBackward: return {-g.backward_speed_m_s, 0.0};
    case ir::HumanoidCommand::kTurnLeft: return {0.0, g.turn_rate_rad_s};
    case ir::HumanoidCommand::kTurnRight: return {0.0, -g.turn_rate_rad_s};
    case ir::HumanoidCommand::kStop: return {0.0, 0.0};
  }
  return {0.0, 0.0};
}

}  // namespace

HumanoidPoseFilter::HumanoidPoseFilter(const HumanoidFilterConfig& config) noexcept : config_(config) {}

void HumanoidPoseFilter::reset() noexcept {
  initialised_ = false;
  consecutive_rejections_ = 0;
  s_.setZero();
  P_.setZero();
  in_force_ = requested_ = ir::HumanoidCommand::kStop;
  pending_s_ = 0.0;
}

void HumanoidPoseFilter::predict(ir::HumanoidCommand command, double dt_s) noexcept {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;
  if (command != requested_) {  // a new command: in force after the latency
    requested_ = command;
    pending_s_ = config_.gait.command_latency_s;
  }
  if (requested_ != in_force_ && pending_s_ < dt_s) {
    // The step is split where the command takes effect.
    if (pending_s_ > 0.0) step(in_force_, pending_s_);
    const double rest = dt_s - std::max(0.0, pending_s_);
    in_force_ = requested_;
    pending_s_ = 0.0;
    if (rest > 0.0) step(in_force_, rest);
    return;
  }
  pending_s_ -= dt_s;
  step(in_force_, dt_s);
}

void HumanoidPoseFilter::step(ir::HumanoidCommand command, double dt_s) noexcept {
  if (!initialised_) return;
  const HumanoidFilterConfig& c = config_;
  const Motion m = motion_of(command, c.gait);
  const double th = s_(2), v = s_(3);
  const double ct = std::cos(th), st = std::sin(th);
  const double alpha = c.gait.speed_time_constant_s > 0.0 ? 1.0 - std::exp(-dt_s / c.gait.speed_time_constant_s) : 1.0;

  // s' = f(s): position moves with the speed at the start of the step.
  s_(0) += v * ct * dt_s;
  s_(1) += v * st * dt_s;
  s_(2) = wrap_angle(th + m.turn_rad_s * dt_s);
  s_(3) = v + alpha * (m.v_cmd_m_s - v);

  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = -v * st * dt_s;
  F(0, 3) = ct * dt_s;
  F(1, 2) = v * ct * dt_s;
  F(1, 3) = st * dt_s;
  F(3, 3) = 1.0 - alpha;

  // Q: isotropic position noise plus sideways slip (perpendicular to θ), the
  // heading's random walk plus the turn-rate scatter, the speed's random walk.
  const double slip = c.lateral_slip_ratio * std::abs(v);
  const double q_pos = c.position_noise_m_per_sqrt_s * c.position_noise_m_per_sqrt_s;
  const double q_slip = slip * slip * dt_s;  // (m/s)²·s per second of (slip·dt)²/dt
  const double turn_sigma = c.turn_rate_noise_ratio * std::abs(m.turn_rad_s);
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  Q(0, 0) = q_pos + q_slip * st * st;
  Q(1, 1) = q_pos + q_slip * ct * ct;
  Q(0, 1) = Q(1, 0) = -q_slip * st * ct;
  Q(2, 2) = c.heading_noise_rad_per_sqrt_s * c.heading_noise_rad_per_sqrt_s + turn_sigma * turn_sigma * dt_s;
  Q(3, 3) = c.speed_noise_m_s_per_sqrt_s * c.speed_noise_m_s_per_sqrt_s;
  P_ = F * P_ * F.transpose() + Q * dt_s;
  P_ = 0.5 * (P_ + P_.transpose());
}

bool HumanoidPoseFilter::innovation(const Pose2D& z, const Eigen::Matrix3d& R, Eigen::Vector3d& y, Eigen::Matrix3d& S,
                                    double& d2) const noexcept {
  y = Eigen::Vector3d(z.x_m - s_(0), z.y_m - s_(1), wrap_angle(z.yaw_rad - s_(2)));
  S = P_.topLeftCorner<3, 3>() + R;
  const Eigen::LLT<Eigen::Matrix3d> llt(S);
  if (llt.info() != Eigen::Success) return false;
  d2 = y.dot(llt.solve(y));
  return std::isfinite(d2);
}

void HumanoidPoseFilter::initialise(const Pose2D& z, const Eigen::Matrix3d& R) noexcept {
  s_ = State(z.x_m, z.y_m, wrap_angle(z.yaw_rad), 0.0);
  P_.setZero();
  P_.topLeftCorner<3, 3>() = R;
  P_(3, 3) = config_.initial_speed_sigma_m_s * config_.initial_speed_sigma_m_s;
  initialised_ = true;
  consecutive_rejections_ = 0;
  ++counters_.initialisations;
}

void HumanoidPoseFilter::correct(const Eigen::Vector3d& y, const Eigen::Matrix3d& S,
                                 const Eigen::Matrix3d& R) noexcept {
  // K = P Hᵀ S⁻¹ with H = [I 0]; Joseph form for P.
  const Eigen::Matrix<double, 4, 3> PHt = P_.leftCols<3>();
  const Eigen::Matrix<double, 4, 3> K = S.llt().solve(PHt.transpose()).transpose();
  s_ += K * y;
  s_(2) = wrap_angle(s_(2));
  Eigen::Matrix4d IKH = Eigen::Matrix4d::Identity();
  IKH.leftCols<3>() -= K;
  P_ = IKH * P_ * IKH.transpose() + K * R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
  consecutive_rejections_ = 0;
}

FilterUpdate HumanoidPoseFilter::update(const Pose2D& z, const Eigen::Matrix3d& covariance, const Pose2D* alternative,
                                        double* mahalanobis_sq) noexcept {
  if (mahalanobis_sq != nullptr) *mahalanobis_sq = 0.0;
  Eigen::Matrix3d R = 0.5 * (covariance + covariance.transpose());
  for (int i = 0; i < 3; ++i) R(i, i) = std::max(R(i, i), config_.min_measurement_variance);
  const bool finite = std::isfinite(z.x_m) && std::isfinite(z.y_m) && std::isfinite(z.yaw_rad) && R.allFinite();
  if (!finite || Eigen::LLT<Eigen::Matrix3d>(R).info() != Eigen::Success) {
    ++counters_.bad;
    return FilterUpdate::kBadMeasurement;
  }
  if (!initialised_ || consecutive_rejections_ >= config_.reinit_after_rejections) {
    initialise(z, R);
    return FilterUpdate::kInitialised;
  }
  Eigen::Vector3d y;
  Eigen::Matrix3d S;
  double d2 = 0.0;
  if (!innovation(z, R, y, S, d2)) {
    ++counters_.bad;
    return FilterUpdate::kBadMeasurement;
  }
  if (mahalanobis_sq != nullptr) *mahalanobis_sq = d2;
  if (d2 <= config_.gate_chi2) {
    correct(y, S, R);
    ++counters_.accepted;
    return FilterUpdate::kAccepted;
  }
  if (alternative != nullptr && std::isfinite(alternative->x_m) && std::isfinite(alternative->y_m) &&
      std::isfinite(alternative->yaw_rad)) {
    Eigen::Vector3d ya;
    Eigen::Matrix3d Sa;
    double d2a = 0.0;
    if (innovation(*alternative, R, ya, Sa, d2a) && d2a <= config_.gate_chi2) {
      if (mahalanobis_sq != nullptr) *mahalanobis_sq = d2a;
      correct(ya, Sa, R);
      ++counters_.accepted_alternative;
      return FilterUpdate::kAcceptedAlternative;
    }
  }
  ++consecutive_rejections_;
  ++counters_.rejected;
  return FilterUpdate::kRejected;
}

}  // namespace coopnav::navigation
