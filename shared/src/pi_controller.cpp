// PI controller with clamping anti-windup; see pi_controller.hpp.
#include "coopnav/shared/pi_controller.hpp"

#include <cmath>

namespace coopnav {
namespace {

float clamp(float value, float lo, float hi) noexcept {
  if (value < lo) return lo;
  if (value > hi) return hi;
  return value;
}

}  // namespace

PiConfigStatus validate(const PiConfig& config) noexcept {
  if (!std::isfinite(config.kp) || !std::isfinite(config.ki_per_s) || !std::isfinite(config.output_min) ||
      !std::isfinite(config.output_max) || !std::isfinite(config.period_s)) {
    return PiConfigStatus::kNonFinite;
  }
  if (config.kp < 0.0F || config.ki_per_s < 0.0F) return PiConfigStatus::kNegativeGain;
  if (!(config.output_min < config.output_max)) return PiConfigStatus::kEmptyOutputRange;
  if (!(config.period_s > 0.0F)) return PiConfigStatus::kBadPeriod;
  return PiConfigStatus::kOk;
}

PiConfigStatus PiController::configure(const PiConfig& config) noexcept {
  const PiConfigStatus status = validate(config);
  if (status == PiConfigStatus::kOk) {
    config_ = config;
    reset();
  }
  return status;
}

float PiController::update(float setpoint, float measurement) noexcept {
  const float error = setpoint - measurement;
  if (!std::isfinite(error)) {
    output_ = 0.0F;
    saturated_ = false;
    return output_;
  }
  const float proportional = config_.kp * error;
  const float candidate = integral_ + config_.ki_per_s * config_.period_s * error;
  const float unsaturated = proportional + candidate;
  // Clamping anti-windup: integrate only when that does not drive the output
  // further into the limit it is already beyond.
  const bool winding_up =
      (unsaturated > config_.output_max && error > 0.0F) || (unsaturated < config_.output_min && error < 0.0F);
  if (!winding_up) {
    integral_ = clamp(candidate, config_.output_min, config_.output_max);
  }
  const float raw = proportional + integral_;
  output_ = clamp(raw, config_.output_min, config_.output_max);
  saturated_ = output_ != raw;
  return output_;
}

void PiController::reset() noexcept {
  integral_ = 0.0F;
  output_ = 0.0F;
  saturated_ = false;
}

}  // namespace coopnav
