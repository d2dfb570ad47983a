// coopnav/firmware/plant/plant_hal.hpp — HAL devices backed by the plant
// models: what the POSIX port (and unit tests of closed-loop behaviour) give
// the real board cores instead of registers.
//
// WheelPlant is the H-bridge + motor + encoder of one wheel; PanTiltPlant the
// two servos. step(dt) advances the physics by one period with the outputs the
// core last set. Memory: inline (~5 KiB, the encoder's PRNG). Every call O(1),
// noexcept, allocation free.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/hal/encoder_counter.hpp"
#include "coopnav/firmware/hal/motor_driver.hpp"
#include "coopnav/firmware/hal/servo_output.hpp"
#include "coopnav/firmware/plant/dc_motor.hpp"
#include "coopnav/firmware/plant/quadrature_encoder.hpp"
#include "coopnav/firmware/plant/servo_model.hpp"

namespace coopnav::firmware::plant {

class WheelPlant final : public hal::MotorDriver, public hal::EncoderCounter {
 public:
  WheelPlant(const DcMotorParams& motor, const QuadratureEncoderParams& encoder) noexcept
      : motor_(motor), encoder_(encoder), raw_(encoder_.read(0.0)) {}

  // MotorDriver
  void set_duty(float duty) noexcept override {
    duty_ = duty;
    mode_ = hal::MotorMode::kDrive;
  }
  void brake() noexcept override { mode_ = hal::MotorMode::kBrake; }
  void coast() noexcept override { mode_ = hal::MotorMode::kCoast; }
  bool over_current() const noexcept override { return over_current_; }
  // EncoderCounter: latched at the last step() (the counter the core samples).
  std::uint16_t count() const noexcept override { return raw_; }

  void step(double dt_s) noexcept {
    motor_.step(static_cast<double>(duty_), mode_, dt_s);
    raw_ = encoder_.read(motor_.angle_rad());
  }
  void set_over_current(bool active) noexcept { over_current_ = active; }
  const DcMotor& motor() const noexcept { return motor_; }
  DcMotor& motor() noexcept { return motor_; }
  hal::MotorMode mode() const noexcept { return mode_; }
  float duty() const noexcept { return mode_ == hal::MotorMode::kDrive ? duty_ : 0.0F; }

 private:
  DcMotor motor_;
  QuadratureEncoder encoder_;
  float duty_ = 0.0F;
  hal::MotorMode mode_ = hal::MotorMode::kCoast;
  bool over_current_ = false;
  std::uint16_t raw_ = 0;
};

class PanTiltPlant final : public hal::ServoOutput {
 public:
  explicit PanTiltPlant(const ServoModelParams& params = {}) noexcept
      : servo_{ServoModel(params), ServoModel(params)} {}

  void set_pulse_ns(std::size_t channel, std::uint32_t pulse_ns) noexcept override {
    if (channel < kChannels) servo_[channel].set_pulse_ns(pulse_ns);
  }
  void disable(std::size_t channel) noexcept override {
    if (channel < kChannels) servo_[channel].disable();
  }
  void step(double dt_s) noexcept {
    for (ServoModel& servo : servo_) servo.step(dt_s);
  }
  const ServoModel& servo(std::size_t channel) const noexcept { return servo_[channel]; }

 private:
  ServoModel servo_[kChannels];
};

}  // namespace coopnav::firmware::plant
