// coopnav/firmware/hal/motor_driver.hpp — one DC motor behind an H-bridge
// driven by PWM, plus the bridge's over-current comparator input.
//
// Every call is noexcept, O(1), allocation free and real-time safe (called
// from the 1 kHz control tick). Implementations: TIM PWM + GPIO on the STM32,
// the DC-motor plant on the POSIX port, a recording fake in tests.
#pragma once

namespace coopnav::firmware::hal {

enum class MotorMode : unsigned char {
  kDrive = 0,  // PWM at the last set_duty()
  kBrake,      // both low sides on: the motor is shorted (dynamic brake)
  kCoast,      // bridge off: the motor spins freely
};

class MotorDriver {
 public:
  // Signed duty cycle in [-1, 1] (sign = direction); values outside are
  // clamped by the implementation, NaN is treated as 0. Enters kDrive.
  virtual void set_duty(float duty) noexcept = 0;
  virtual void brake() noexcept = 0;
  virtual void coast() noexcept = 0;
  // True while the bridge reports over-current (a latched fault in the core).
  virtual bool over_current() const noexcept = 0;

 protected:
  MotorDriver() = default;
  ~MotorDriver() = default;
  MotorDriver(const MotorDriver&) = default;
  MotorDriver& operator=(const MotorDriver&) = default;
};

}  // namespace coopnav::firmware::hal
