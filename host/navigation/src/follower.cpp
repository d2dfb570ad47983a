#include "coopnav/navigation/follower.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {

double viewing_angle(const coopnav::Pose2D& T_world_humanoid, double camera_x_m, double camera_y_m) noexcept {
  // Line of sight: from the camera to the humanoid. Lateral axis: yaw + 90°.
  const double sight = std::atan2(T_world_humanoid.y_m - camera_y_m, T_world_humanoid.x_m - camera_x_m);
  const double between = std::abs(wrap_angle(sight - (T_world_humanoid.yaw_rad + kPi / 2)));
  // Angle between two lines (not rays): fold into [0, π/2].
  const double folded = between > kPi / 2 ? kPi - between : between;
  return folded;
}

bool Follower::add_obstacle(const Box& box) noexcept { return obstacles_.push_back(box); }

bool Follower::collides(double x, double y) const noexcept {
  for (const Box& b : obstacles_) {
    const double cx = std::clamp(x, b.x_min_m, b.x_max_m);
    const double cy = std::clamp(y, b.y_min_m, b.y_max_m);
    if (std::hypot(x - cx, y - cy) < p_.robot_radius_m) return true;
  }
  return false;
}

bool Follower::line_of_sight(double x0, double y0, double x1, double y1) const noexcept {
  // Slab test of the segment against each box.
  for (const Box& b : obstacles_) {
    double t0 = 0.0, t1 = 1.0;
    const double d[2] = {x1 - x0, y1 - y0};
    const double o[2] = {x0, y0};
    const double lo[2] = {b.x_min_m, b.y_min_m};
    const double hi[2] = {b.x_max_m, b.y_max_m};
    bool hit = true;
    for (int k = 0; k < 2 && hit; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        if (o[k] < lo[k] || o[k] > hi[k]) hit = false;
      } else {
        double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) hit = false;
      }
    }
    if (hit) return false;
  }
  return true;
}

PolarTarget Follower::reposition_target(const coopnav::Pose2D& H, bool& sees_marker) const noexcept {
  // Candidates on the circle of radius d, starting straight behind the humanoid
  // (θ = 90°, the thesis's P_D) and moving away from it on both sides.
  const double behind = H.yaw_rad + kPi;
  const double step = kPi / static_cast<double>(std::max(1, p_.candidate_steps));
  PolarTarget fallback{};
  bool have_fallback = false;
  for (int k = 0; k <= p_.candidate_steps; ++k) {
    for (int side : {1, -1}) {
      if (k == 0 && side < 0) continue;
      const double a = behind + side * k * step;
      const double x = H.x_m + p_.distance_m * std::cos(a);
      const double y = H.y_m + p_.distance_m * std::sin(a);
      if (collides(x, y)) continue;
      PolarTarget t{x, y, wrap_angle(a + kPi)};  // facing the humanoid
      if (line_of_sight(x, y, H.x_m, H.y_m) && viewing_angle(H, x, y) >= p_.critical_angle_rad) {
        sees_marker = true;
        return t;
      }
      if (!have_fallback) {
        fallback = t;
        have_fallback = true;
      }
    }
  }
  sees_marker = false;
  if (have_fallback) return fallback;
  // Boxed in on every side: stay where P_D is and let the mission logic abort.
  return {H.x_m + p_.distance_m * std::cos(behind), H.y_m + p_.distance_m * std::sin(behind), H.yaw_rad};
}

void Follower::begin_reposition(const coopnav::Pose2D& H) noexcept {
  reposition_ = reposition_target(H, reposition_sees_marker_);
  mode_ = FollowerMode::kRepositioning;
}

FollowerOutput Follower::update(const coopnav::Pose2D& R, const coopnav::Pose2D& H) noexcept {
  FollowerOutput out;
  out.viewing_angle_rad = viewing_angle(H, R.x_m, R.y_m);
  const double to_h = std::atan2(H.y_m - R.y_m, H.x_m - R.x_m);
  const double bearing = wrap_angle(to_h - R.yaw_rad);
  out.pan_rad = std::clamp(bearing, -p_.pan_limit_rad, p_.pan_limit_rad);

  if (mode_ == FollowerMode::kFollowing && out.viewing_angle_rad < p_.critical_angle_rad) {
    reposition_ = reposition_target(H, reposition_sees_marker_);
    mode_ = FollowerMode::kRepositioning;
  }
  switch (mode_) {
    case FollowerMode::kFollowing: {
      // Stay on the line of sight at distance d, facing the humanoid.
      const double dist = std::hypot(H.x_m - R.x_m, H.y_m - R.y_m);
      const double k = dist > 1e-9 ? (dist - p_.distance_m) / dist : 0.0;
      out.robot_target = {R.x_m + k * (H.x_m - R.x_m), R.y_m + k * (H.y_m - R.y_m), to_h};
      break;
    }
    case FollowerMode::kRepositioning: {
      out.robot_target = reposition_;
      out.stop_humanoid = true;
      out.marker_visible_expected = reposition_sees_marker_;
      if (std::hypot(reposition_.x_m - R.x_m, reposition_.y_m - R.y_m) < p_.reposition_tolerance_m) {
        mode_ = FollowerMode::kCentering;
      }
      break;
    }
    case FollowerMode::kCentering: {
      // Turn in place until the humanoid is straight ahead, then resume.
      out.robot_target = {R.x_m, R.y_m, to_h};
      out.stop_humanoid = true;
      if (std::abs(bearing) < p_.centred_tolerance_rad) mode_ = FollowerMode::kFollowing;
      break;
    }
  }
  out.mode = mode_;
  return out;
}

}  // namespace coopnav::navigation
