#include "coopnav/navigation/follower.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {

namespace {

constexpr double kLastStepRad = 0.2;  // ~11°: a rest this small is what the last step left
constexpr double kPlanClearanceMarginM = 0.05;
constexpr double kFollowCheckAheadM = 0.05;   // sample step of the following reference's straight  // plans keep this
                                              // much beyond the footprint from every box
constexpr double kRegionToleranceRad = 0.09;  // ~5°: the region's φ range is widened by this
constexpr double kRegionNearFraction = 0.75;  // the region's distances: 0.75 d .. 1.4 d
constexpr double kRegionFarFraction = 1.4;

double bearing_of(const coopnav::Pose2D& R, const coopnav::Pose2D& H) noexcept {
  return wrap_angle(std::atan2(H.y_m - R.y_m, H.x_m - R.x_m) - R.yaw_rad);
}

}  // namespace

double viewing_angle(const coopnav::Pose2D& T_world_humanoid, double camera_x_m, double camera_y_m) noexcept {
  // Line of sight: from the camera to the humanoid. Lateral axis: yaw + 90°.
  const double sight = std::atan2(T_world_humanoid.y_m - camera_y_m, T_world_humanoid.x_m - camera_x_m);
  const double between = std::abs(wrap_angle(sight - (T_world_humanoid.yaw_rad + kPi / 2)));
  // Angle between two lines (not rays): fold into [0, π/2].
  const double folded = between > kPi / 2 ? kPi - between : between;
  return folded;
}

double Follower::lead_limit() const noexcept {
  return std::max(0.0, kPi / 2 - p_.critical_angle_rad - p_.view_margin_rad);
}

Follower::Follower(const FollowerParams& params) noexcept
    : p_(params), map_(params.robot_radius_m + kPlanClearanceMarginM) {
  planner_.view_limit_rad = std::max(0.0, p_.pan_limit_rad - p_.view_margin_rad);
}

bool Follower::plan_to_circle(const coopnav::Pose2D& R, const coopnav::Pose2D& H, double lead_rad,
                              double preferred_yaw_rad, RepositionPlan& plan) const noexcept {
  // Candidates on the circle of radius d, starting at the lead angle from
  // straight behind the humanoid (θ = 90° at lead 0, the thesis's P_D) and
  // moving away from it on both sides.
  const double centre = H.yaw_rad + kPi + lead_rad;
  const double step = kPi / static_cast<double>(std::max(1, p_.candidate_steps));
  for (int k = 0; k <= p_.candidate_steps; ++k) {
    for (int side : {1, -1}) {
      if (k == 0 && side < 0) continue;
      const double a = centre + side * k * step;
      const double x = H.x_m + p_.distance_m * std::cos(a);
      const double y = H.y_m + p_.distance_m * std::sin(a);
      if (map_.collides(x, y)) continue;
      if (!map_.line_of_sight(x, y, H.x_m, H.y_m) || viewing_angle(H, x, y) < p_.critical_angle_rad) continue;
      const RepositionPlan candidate = plan_reposition(R, x, y, H.x_m, H.y_m, preferred_yaw_rad, map_, planner_);
      if (candidate.feasible) {
        plan = candidate;
        return true;
      }
    }
  }
  return false;
}

void Follower::start_plan(const coopnav::Pose2D& R, const coopnav::Pose2D& H, double phi_min, double phi_max,
                          double preferred_yaw) noexcept {
  GoalRegion region;
  region.humanoid = H;
  region.phi_min_rad = phi_min;
  region.phi_max_rad = phi_max;
  region.dist_ideal_m = p_.distance_m;
  region.dist_min_m = kRegionNearFraction * p_.distance_m;
  region.dist_max_m = kRegionFarFraction * p_.distance_m;
  RepositionPlan plan = plan_into_region(R, region, preferred_yaw, map_, planner_);
  if (plan.feasible || plan_to_circle(R, H, 0.5 * (phi_min + phi_max), preferred_yaw, plan)) {
    plan_ = plan;
    segment_ = 0;
    mode_ = plan_.count > 0 ? FollowerMode::kRepositioning : FollowerMode::kFollowing;
    return;
  }
  mode_ = FollowerMode::kBlocked;
  blocked_phi_min_ = phi_min;
  blocked_phi_max_ = phi_max;
  blocked_preferred_yaw_ = preferred_yaw;
  blocked_cycles_ = 0;
}

void Follower::begin_curve_reposition(const coopnav::Pose2D& R, const coopnav::Pose2D& H, double next_step_yaw_rad,
                                      double final_yaw_rad) noexcept {
  const double L = lead_limit();
  const double end_lead = std::min(L, kEndLeadRad);
  // φ: where the robot stands around the humanoid, from straight behind it
  // (CCW positive); a CCW turn of the humanoid decreases it by the turn.
  const double phi = wrap_angle(std::atan2(R.y_m - H.y_m, R.x_m - H.x_m) - (H.yaw_rad + kPi));
  const double rest = wrap_angle(final_yaw_rad - H.yaw_rad);
  const double next = wrap_angle(next_step_yaw_rad - H.yaw_rad);
  const bool last = std::abs(rest) <= kLastStepRad;  // the curve's last step is done
  const bool in_view = std::abs(bearing_of(R, H)) <= p_.pan_limit_rad;
  // Stays when it still sees well: through the next step, or at the end near straight behind.
  if (in_view && (last ? std::abs(phi - rest) <= end_lead : std::abs(phi - next) <= L + kRegionToleranceRad)) return;
  // Leads that keep |φ| ≤ L now and end within end_lead of straight behind
  // after the rest of the turn; when the rest is too long for that, the
  // largest lead. Mirrored for a clockwise turn.
  const double r = std::abs(rest);
  double lo = std::max(-L, r - end_lead), hi = std::min(L, r + end_lead);
  if (lo > hi) lo = hi = L;
  lo -= kRegionToleranceRad;
  hi += kRegionToleranceRad;
  if (rest >= 0.0) {
    start_plan(R, H, lo, hi, final_yaw_rad);
  } else {
    start_plan(R, H, -hi, -lo, final_yaw_rad);
  }
}

void Follower::follow(const coopnav::Pose2D& R, const coopnav::Pose2D& H, bool walks,
                      FollowerOutput& out) const noexcept {
  // Stay on the line of sight at distance d (where the robot is while the
  // humanoid does not walk); face the humanoid only when the pan could no
  // longer centre it comfortably.
  const double dist = std::hypot(H.x_m - R.x_m, H.y_m - R.y_m);
  const double k = dist > 1e-9 && walks ? (dist - p_.distance_m) / dist : 0.0;
  out.robot_target = {R.x_m + k * (H.x_m - R.x_m), R.y_m + k * (H.y_m - R.y_m), std::nullopt};
  if (std::abs(bearing_of(R, H)) > planner_.view_limit_rad)
    out.robot_target.yaw_rad = std::atan2(H.y_m - R.y_m, H.x_m - R.x_m);
}

void Follower::track(const coopnav::Pose2D& R, FollowerOutput& out) noexcept {
  while (segment_ < plan_.count) {
    const PlanSegment& s = plan_.segments[segment_];
    if (s.kind == SegmentKind::kRotate) {
      if (std::abs(wrap_angle(s.yaw_rad - R.yaw_rad)) >= p_.centred_tolerance_rad) {
        out.robot_target = {R.x_m, R.y_m, s.yaw_rad};  // on the spot
        return;
      }
    } else {
      const double dx = s.x_m - R.x_m, dy = s.y_m - R.y_m;
      const double travel = s.reverse ? s.yaw_rad + kPi : s.yaw_rad;
      const bool passed = dx * std::cos(travel) + dy * std::sin(travel) < 0.0;
      if (std::hypot(dx, dy) >= p_.reposition_tolerance_m && !passed) {
        out.robot_target = {s.x_m, s.y_m, std::nullopt, s.reverse ? Drive::kBackward : Drive::kForward};
        return;
      }
    }
    ++segment_;
    out.new_segment = true;
  }
  mode_ = FollowerMode::kFollowing;
}

FollowerOutput Follower::update(const coopnav::Pose2D& R, const coopnav::Pose2D& H, bool walks) noexcept {
  FollowerOutput out;
  out.viewing_angle_rad = viewing_angle(H, R.x_m, R.y_m);
  const double bearing = bearing_of(R, H);
  out.pan_rad = std::clamp(bearing, -p_.pan_limit_rad, p_.pan_limit_rad);
  out.marker_expected = std::abs(bearing) <= p_.pan_limit_rad && out.viewing_angle_rad >= p_.critical_angle_rad &&
                        map_.line_of_sight(R.x_m, R.y_m, H.x_m, H.y_m);

  if (mode_ == FollowerMode::kFollowing && out.viewing_angle_rad < p_.critical_angle_rad) {
    start_plan(R, H, -lead_limit(), lead_limit(), H.yaw_rad);  // round P_D; heading on along the humanoid's
    out.new_segment = true;
  }
  if (mode_ == FollowerMode::kFollowing && map_.size() > 0) {
    // Following never drives into a box: a reference whose straight is not
    // free becomes a plan round it (the humanoid stops meanwhile).
    FollowerOutput probe;
    follow(R, H, walks, probe);
    if (!map_.segment_free(R.x_m, R.y_m, probe.robot_target.x_m, probe.robot_target.y_m, kFollowCheckAheadM)) {
      start_plan(R, H, -lead_limit(), lead_limit(), H.yaw_rad);
      out.new_segment = true;
    }
  }
  if (mode_ == FollowerMode::kBlocked && ++blocked_cycles_ >= kBlockedRetryCycles) {
    start_plan(R, H, blocked_phi_min_, blocked_phi_max_, blocked_preferred_yaw_);
    out.new_segment = true;
  }
  if (mode_ == FollowerMode::kRepositioning) track(R, out);
  switch (mode_) {
    case FollowerMode::kFollowing: follow(R, H, walks, out); break;
    case FollowerMode::kRepositioning: out.stop_humanoid = true; break;
    case FollowerMode::kBlocked:
      out.robot_target = {R.x_m, R.y_m, std::nullopt};
      out.hold = true;
      out.stop_humanoid = true;
      break;
  }
  out.mode = mode_;
  return out;
}

}  // namespace coopnav::navigation
