// coopnav/firmware/plant/servo_model.hpp — a hobby servo: it turns toward the
// angle its pulse width commands at a limited speed; without pulses it stays
// where it is (limp, no load).
//
//   θ_cmd = (pulse − center_pulse) · rad_per_ns,  |dθ/dt| <= max_speed
//
// Memory: 40 bytes. step() O(1), noexcept, allocation free.
#pragma once

#include <cstdint>

namespace coopnav::firmware::plant {

struct ServoModelParams {
  double center_pulse_ns = 1.5e6;           // pulse of angle 0
  double rad_per_ns = 3.14159265358979e-6;  // 1.0–2.0 ms ↔ ±π/2 (π rad per ms)
  double max_speed_rad_s = 5.0;             // about 0.2 s / 60°
};

class ServoModel {
 public:
  explicit ServoModel(const ServoModelParams& params = {}) noexcept : params_(params) {}

  void set_pulse_ns(std::uint32_t pulse_ns) noexcept {
    pulse_ns_ = pulse_ns;
    enabled_ = true;
  }
  void disable() noexcept { enabled_ = false; }
  void step(double dt_s) noexcept;

  double angle_rad() const noexcept { return angle_rad_; }
  double commanded_angle_rad() const noexcept;
  bool enabled() const noexcept { return enabled_; }

 private:
  ServoModelParams params_;
  double angle_rad_ = 0.0;
  std::uint32_t pulse_ns_ = 1'500'000;
  bool enabled_ = false;
};

}  // namespace coopnav::firmware::plant
