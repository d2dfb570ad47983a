// coopnav/shared/pi_controller.hpp — discrete PI controller with output
// saturation and clamping anti-windup (conditional integration).
//
// Thesis §1.4.1: each wheel board embeds a PI velocity controller fed by the
// wheel's encoder. This is that controller, framework-free (PX4 rate_control
// style); the wheel board core is the thin wiring around it.
//
// Law, per period T (forward-Euler integral):
//   e[k]  = r[k] - y[k]
//   I'    = I[k-1] + Ki * T * e[k]
//   u[k]  = sat(Kp * e[k] + I')
// Anti-windup by clamping: the integral is not advanced when the unsaturated
// output is beyond a limit and e[k] pushes further into it, and the integral
// itself never leaves [output_min, output_max]. After any saturation the
// integral is therefore bounded and recovery has no wind-up overshoot.
//
// Memory: 28 bytes, no heap. update()/reset() are O(1), noexcept, allocation
// free and real-time safe (MCU ISR or 1 kHz tick). configure() is O(1) too but
// is meant for configuration time.
#pragma once

#include <cstdint>

namespace coopnav {

struct PiConfig {
  float kp = 0.0F;        // output per unit of error
  float ki_per_s = 0.0F;  // output per unit of error and second
  float output_min = -1.0F;
  float output_max = 1.0F;
  float period_s = 0.001F;  // controller period T
};

enum class PiConfigStatus : std::uint8_t {
  kOk = 0,
  kNonFinite,         // a field is NaN or infinite
  kNegativeGain,      // kp < 0 or ki_per_s < 0
  kEmptyOutputRange,  // output_min >= output_max
  kBadPeriod,         // period_s <= 0
};

// Checks a configuration without applying it. O(1), real-time safe.
PiConfigStatus validate(const PiConfig& config) noexcept;

class PiController {
 public:
  // Applies `config` when valid (and resets the state); otherwise keeps the
  // previous configuration and returns why it was refused.
  PiConfigStatus configure(const PiConfig& config) noexcept;

  // One controller period. Inputs are expected finite; a non-finite error
  // returns 0 output with the integral unchanged (the safe choice for a motor).
  float update(float setpoint, float measurement) noexcept;

  // Zeroes the integral and the last output (e.g. when the motor is disabled).
  void reset() noexcept;

  float integral() const noexcept { return integral_; }
  float output() const noexcept { return output_; }
  // True when the last update() clamped the output.
  bool saturated() const noexcept { return saturated_; }
  const PiConfig& config() const noexcept { return config_; }

 private:
  PiConfig config_{};
  float integral_ = 0.0F;
  float output_ = 0.0F;
  bool saturated_ = false;
};

}  // namespace coopnav
