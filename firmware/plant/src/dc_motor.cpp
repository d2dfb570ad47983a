// DC motor plant; see dc_motor.hpp.
#include "coopnav/firmware/plant/dc_motor.hpp"

#include <cmath>

namespace coopnav::firmware::plant {
namespace {

double sign(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

}  // namespace

void DcMotor::step(double duty, hal::MotorMode mode, double dt_s) noexcept {
  const double k = gain_rad_s_per_v();
  const double tau = params_.time_constant_s;
  const double w0 = velocity_rad_s_;
  double w1 = w0;
  if (mode == hal::MotorMode::kCoast) {
    const double decel = k * params_.friction_v / tau;
    const double dw = decel * dt_s;
    w1 = std::fabs(w0) <= dw ? 0.0 : w0 - sign(w0) * dw;
  } else {
    if (std::isnan(duty)) duty = 0.0;
    duty = duty > 1.0 ? 1.0 : (duty < -1.0 ? -1.0 : duty);
    const double v = mode == hal::MotorMode::kDrive ? duty * params_.supply_voltage_v : 0.0;
    if (w0 == 0.0 && std::fabs(v) <= params_.friction_v) {
      w1 = 0.0;  // stiction: the drive does not overcome friction
    } else {
      const double direction = w0 != 0.0 ? sign(w0) : sign(v);
      const double target = k * (v - params_.friction_v * direction);
      w1 = target + (w0 - target) * std::exp(-dt_s / tau);
      if (w0 != 0.0 && sign(w1) != sign(w0)) w1 = 0.0;  // friction stops it at zero within the step
    }
  }
  angle_rad_ += 0.5 * (w0 + w1) * dt_s;
  velocity_rad_s_ = w1;
}

}  // namespace coopnav::firmware::plant
