// coopnav/firmware/plant/dc_motor.hpp — a DC motor with gearbox as a
// first-order speed model with Coulomb friction, seen at the wheel.
//
//   τ · dω/dt = K · (V − V_f · sgn ω) − ω        (drive: V = duty · V_supply;
//                                                   brake: V = 0, motor shorted)
//   dω/dt     = −(K · V_f / τ) · sgn ω            (coast: bridge open, friction only)
//
// ω is the wheel speed (after the gearbox), K = motor_gain / gear_ratio the
// steady-state wheel speed per volt, V_f the friction expressed as the voltage
// the motor needs to overcome it (it does not start below V_f: stiction).
// The linear part is integrated exactly over each step. Memory: 64 bytes.
// step() is O(1), noexcept, allocation free.
#pragma once

#include "coopnav/firmware/hal/motor_driver.hpp"

namespace coopnav::firmware::plant {

struct DcMotorParams {
  double motor_gain_rad_s_per_v = 52.4;  // motor shaft no-load speed per volt (6000 rpm at 12 V)
  double gear_ratio = 30.0;              // motor turns per wheel turn (wheel: 21 rad/s at 12 V)
  double time_constant_s = 0.05;         // mechanical time constant τ
  double friction_v = 0.6;               // Coulomb friction as a voltage V_f
  double supply_voltage_v = 12.0;
};

class DcMotor {
 public:
  explicit DcMotor(const DcMotorParams& params = {}) noexcept : params_(params) {}

  void step(double duty, hal::MotorMode mode, double dt_s) noexcept;

  double velocity_rad_s() const noexcept { return velocity_rad_s_; }
  double angle_rad() const noexcept { return angle_rad_; }
  void set_velocity(double velocity_rad_s) noexcept { velocity_rad_s_ = velocity_rad_s; }
  // Steady-state wheel speed per volt, K.
  double gain_rad_s_per_v() const noexcept { return params_.motor_gain_rad_s_per_v / params_.gear_ratio; }
  // Steady-state wheel speed per unit duty (above friction): K · V_supply.
  double gain_rad_s_per_duty() const noexcept { return gain_rad_s_per_v() * params_.supply_voltage_v; }
  const DcMotorParams& params() const noexcept { return params_; }

 private:
  DcMotorParams params_;
  double velocity_rad_s_ = 0.0;
  double angle_rad_ = 0.0;
};

}  // namespace coopnav::firmware::plant
