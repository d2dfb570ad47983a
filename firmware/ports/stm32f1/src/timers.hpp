// timers.hpp — the STM32F103 timers of the boards (RM0008 §15):
//   TIM2 encoder mode 3 (x4) on PA0/PA1: the wheel's quadrature counter;
//   TIM3 PWM on PA6/PA7: the wheel's two-input H-bridge (IN1/IN2, 20 kHz)
//        with its active-low fault output on PB0, or the pan-tilt's two servos
//        (50 Hz, 1/3 µs resolution).
// Every method except init() is O(1), noexcept and real-time safe (the 1 kHz
// tick). Memory: a few bytes each, no heap.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/hal/encoder_counter.hpp"
#include "coopnav/firmware/hal/motor_driver.hpp"
#include "coopnav/firmware/hal/servo_output.hpp"

namespace coopnav::stm32f1 {

class Tim2Encoder final : public firmware::hal::EncoderCounter {
 public:
  void init() noexcept;
  std::uint16_t count() const noexcept override;
};

// Two-input H-bridge (DRV887x style): IN1 = PWM, IN2 = 0 forward; IN1 = 0,
// IN2 = PWM reverse; both high = brake; both low = coast.
class Tim3HBridge final : public firmware::hal::MotorDriver {
 public:
  static constexpr std::uint32_t kPwmHz = 20'000;
  void init() noexcept;
  void set_duty(float duty) noexcept override;
  void brake() noexcept override;
  void coast() noexcept override;
  bool over_current() const noexcept override;  // PB0 low (bridge nFAULT)
};

class Tim3Servos final : public firmware::hal::ServoOutput {
 public:
  void init() noexcept;
  void set_pulse_ns(std::size_t channel, std::uint32_t pulse_ns) noexcept override;
  void disable(std::size_t channel) noexcept override;
};

}  // namespace coopnav::stm32f1
