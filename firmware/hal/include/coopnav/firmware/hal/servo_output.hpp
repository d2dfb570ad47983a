// coopnav/firmware/hal/servo_output.hpp — hobby-servo PWM outputs (50 Hz
// frames, pulse width sets the angle).
//
// Every call is noexcept, O(1), allocation free and real-time safe. The new
// pulse width takes effect at the next 20 ms frame (timer preload).
#pragma once

#include <cstddef>
#include <cstdint>

namespace coopnav::firmware::hal {

class ServoOutput {
 public:
  static constexpr std::size_t kChannels = 2;  // 0 = pan, 1 = tilt

  // Pulse width in nanoseconds; implementations clamp to their hardware
  // range. Out-of-range channels are ignored. Enables the channel.
  virtual void set_pulse_ns(std::size_t channel, std::uint32_t pulse_ns) noexcept = 0;
  // Stops the pulses on a channel (a hobby servo then goes limp).
  virtual void disable(std::size_t channel) noexcept = 0;

 protected:
  ServoOutput() = default;
  ~ServoOutput() = default;
  ServoOutput(const ServoOutput&) = default;
  ServoOutput& operator=(const ServoOutput&) = default;
};

}  // namespace coopnav::firmware::hal
