// Wheel configuration validation; see wheel_config.hpp.
#include "coopnav/firmware/core/wheel_config.hpp"

#include <cmath>

#include "coopnav/firmware/core/board_state.hpp"
#include "coopnav/firmware/core/velocity_estimator.hpp"

namespace coopnav::firmware {
namespace {

constexpr float kProtocolMaxVelocityRadS = 30.0F;  // VelocitySetpoint range of the DBC

bool finite_nonnegative(float value) noexcept { return std::isfinite(value) && value >= 0.0F; }

}  // namespace

WheelConfigStatus validate(const WheelConfig& config) noexcept {
  if (config.node_id != proto::kNodeWheelL && config.node_id != proto::kNodeWheelR)
    return WheelConfigStatus::kBadNodeId;
  if (config.timeout_action != TimeoutAction::kRampToZero && config.timeout_action != TimeoutAction::kBrake) {
    return WheelConfigStatus::kBadTimeoutAction;
  }
  if (config.command_timeout_ms == 0) return WheelConfigStatus::kBadTimeout;
  if (!finite_nonnegative(config.kp_duty_per_rad_s) || !finite_nonnegative(config.ki_duty_per_rad)) {
    return WheelConfigStatus::kBadGains;
  }
  if (!std::isfinite(config.duty_limit) || !(config.duty_limit > 0.0F) || config.duty_limit > 1.0F) {
    return WheelConfigStatus::kBadDutyLimit;
  }
  if (!std::isfinite(config.max_velocity_rad_s) || !(config.max_velocity_rad_s > 0.0F) ||
      config.max_velocity_rad_s > kProtocolMaxVelocityRadS) {
    return WheelConfigStatus::kBadVelocityLimit;
  }
  if (!std::isfinite(config.max_accel_rad_s2) || !(config.max_accel_rad_s2 > 0.0F)) {
    return WheelConfigStatus::kBadAccelLimit;
  }
  if (!std::isfinite(config.counts_per_rev) || !(config.counts_per_rev >= 1.0F) || config.velocity_window_ticks < 1 ||
      config.velocity_window_ticks > VelocityEstimator::kMaxWindow) {
    return WheelConfigStatus::kBadEncoder;
  }
  if (config.stall_time_ms == 0 || !std::isfinite(config.stall_duty) || !(config.stall_duty > 0.0F) ||
      config.stall_duty > 1.0F) {
    return WheelConfigStatus::kBadStallDetection;
  }
  return WheelConfigStatus::kOk;
}

}  // namespace coopnav::firmware
