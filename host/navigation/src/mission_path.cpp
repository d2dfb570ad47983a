#include "coopnav/navigation/mission_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {

bool MissionPath::build(const coopnav::Pose2D& start, const MissionLeg* legs, std::size_t count) noexcept {
  if (count > kMaxLegs) return false;
  for (std::size_t i = 0; i < count; ++i) {
    const bool bad = legs[i].kind == MissionLeg::Kind::kStraight ? !(legs[i].value > 0.0) : legs[i].value == 0.0;
    if (bad || !std::isfinite(legs[i].value)) return false;
  }
  legs_.clear();
  poses_[0] = start;
  progress_at_[0] = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    legs_.push_back(legs[i]);  // count <= kMaxLegs: never full
    coopnav::Pose2D p = poses_[i];
    double progress = progress_at_[i];
    if (legs[i].kind == MissionLeg::Kind::kStraight) {
      p.x_m += legs[i].value * std::cos(p.yaw_rad);
      p.y_m += legs[i].value * std::sin(p.yaw_rad);
      progress += legs[i].value;
    } else {
      p.yaw_rad = wrap_angle(p.yaw_rad + legs[i].value);
    }
    poses_[i + 1] = p;
    progress_at_[i + 1] = progress;
  }
  length_m_ = progress_at_[count];
  return true;
}

coopnav::Pose2D MissionPath::point_on_leg(std::size_t i, double along_m) const noexcept {
  coopnav::Pose2D p = poses_[i];
  if (legs_[i].kind != MissionLeg::Kind::kStraight) return p;
  const double a = std::clamp(along_m, 0.0, legs_[i].value);
  p.x_m += a * std::cos(p.yaw_rad);
  p.y_m += a * std::sin(p.yaw_rad);
  return p;
}

PathProjection MissionPath::project(double x, double y) const noexcept {
  PathProjection best;
  best.distance_m = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < legs_.size(); ++i) {
    if (legs_[i].kind != MissionLeg::Kind::kStraight) continue;
    const coopnav::Pose2D& a = poses_[i];
    const double ux = std::cos(a.yaw_rad), uy = std::sin(a.yaw_rad);
    const double t = std::clamp((x - a.x_m) * ux + (y - a.y_m) * uy, 0.0, legs_[i].value);
    const double d = std::hypot(x - (a.x_m + t * ux), y - (a.y_m + t * uy));
    if (d < best.distance_m) {
      best.distance_m = d;
      best.progress_m = progress_at_[i] + t;
      best.leg = i;
    }
  }
  if (!std::isfinite(best.distance_m)) {  // a mission of turns only: distance from the start point
    best.distance_m = std::hypot(x - poses_[0].x_m, y - poses_[0].y_m);
  }
  return best;
}

}  // namespace coopnav::navigation
