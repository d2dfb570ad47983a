#include "coopnav/telemetry/path_figures.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::telemetry {

void PathFigureMeter::add(std::int64_t t_ns, const coopnav::Pose2D& p, bool manoeuvring,
                          bool humanoid_waiting) noexcept {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.yaw_rad)) return;
  if (started_) {
    const double dt_s = static_cast<double>(t_ns - prev_t_ns_) * 1e-9;
    const double dyaw = wrap_angle(p.yaw_rad - prev_.yaw_rad);
    const double dx = p.x_m - prev_.x_m, dy = p.y_m - prev_.y_m;
    const double step_m = std::hypot(dx, dy);
    f_.robot_rotation_total_deg += rad_to_deg(std::abs(dyaw));
    f_.robot_distance_m += step_m;
    const double mid_yaw = prev_.yaw_rad + 0.5 * dyaw;
    if (dx * std::cos(mid_yaw) + dy * std::sin(mid_yaw) < 0.0) f_.robot_reversing_distance_m += step_m;
    if (dt_s > 0.0) {
      if (manoeuvring) f_.manoeuvre_time_s += dt_s;
      if (humanoid_waiting) f_.humanoid_wait_time_s += dt_s;
    }
  }
  started_ = true;
  prev_t_ns_ = t_ns;
  prev_ = p;
}

}  // namespace coopnav::telemetry
