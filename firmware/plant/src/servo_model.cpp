// Hobby servo model; see servo_model.hpp.
#include "coopnav/firmware/plant/servo_model.hpp"

namespace coopnav::firmware::plant {

double ServoModel::commanded_angle_rad() const noexcept {
  return (static_cast<double>(pulse_ns_) - params_.center_pulse_ns) * params_.rad_per_ns;
}

void ServoModel::step(double dt_s) noexcept {
  if (!enabled_) return;
  const double max_step = params_.max_speed_rad_s * dt_s;
  const double delta = commanded_angle_rad() - angle_rad_;
  angle_rad_ += delta > max_step ? max_step : (delta < -max_step ? -max_step : delta);
}

}  // namespace coopnav::firmware::plant
