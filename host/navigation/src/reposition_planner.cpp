#include "coopnav/navigation/reposition_planner.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {

namespace {

constexpr double kMinStraightM = 0.01;    // shorter displacements are not driven
constexpr double kMinRotationRad = 0.01;  // smaller rotations are not turned

struct Point {
  double x = 0.0, y = 0.0;
};

class PlanBuilder {
 public:
  PlanBuilder(const coopnav::Pose2D& start, const ObstacleMap& map, const PlannerParams& p)
      : map_(map), p_(p), x_(start.x_m), y_(start.y_m), yaw_(start.yaw_rad) {
    plan_.feasible = true;
  }

  void rotate_to(double yaw_rad) {
    const double r = wrap_angle(yaw_rad - yaw_);
    if (std::abs(r) < kMinRotationRad) return;
    yaw_ = wrap_angle(yaw_ + r);
    plan_.rotation_rad += std::abs(r);
    push({SegmentKind::kRotate, x_, y_, yaw_, false});
  }

  void straight_to(const Point& w, bool reverse) {
    const double dx = w.x - x_, dy = w.y - y_;
    const double length = std::hypot(dx, dy);
    if (length < kMinStraightM) return;
    const double chord = std::atan2(dy, dx);
    rotate_to(reverse ? wrap_angle(chord + kPi) : chord);
    if (!map_.segment_free(x_, y_, w.x, w.y, p_.path_check_step_m)) plan_.feasible = false;
    plan_.length_m += length;
    if (reverse) plan_.reverse_m += length;
    x_ = w.x;
    y_ = w.y;
    push({SegmentKind::kStraight, x_, y_, yaw_, reverse});
  }

  RepositionPlan finish(double look_x, double look_y, double preferred_yaw) {
    rotate_to(heading_in_view(yaw_, x_, y_, look_x, look_y, p_.view_limit_rad));
    plan_.final_yaw_rad = yaw_;
    plan_.cost =
        plan_.rotation_rad + std::abs(wrap_angle(preferred_yaw - yaw_)) + p_.reverse_cost_rad_per_m * plan_.reverse_m;
    return plan_;
  }

 private:
  void push(const PlanSegment& s) {
    if (plan_.count < plan_.segments.size()) {
      plan_.segments[plan_.count++] = s;
    } else {
      plan_.feasible = false;  // cannot happen with two straights; refused rather than truncated
    }
  }

  const ObstacleMap& map_;
  const PlannerParams& p_;
  RepositionPlan plan_;
  double x_, y_, yaw_;
};

bool better(const RepositionPlan& a, const RepositionPlan& b) {
  if (a.feasible != b.feasible) return a.feasible;
  return a.cost < b.cost;
}

}  // namespace

double heading_in_view(double yaw, double x, double y, double look_x, double look_y, double limit) noexcept {
  if (std::hypot(look_x - x, look_y - y) < 1e-9) return yaw;
  const double dir = std::atan2(look_y - y, look_x - x);
  const double off = wrap_angle(yaw - dir);  // the look point's bearing is −off
  if (std::abs(off) <= limit) return yaw;
  return wrap_angle(dir + (off > 0 ? limit : -limit));
}

RepositionPlan plan_reposition(const coopnav::Pose2D& start, double gx, double gy, double lx, double ly,
                               double preferred_yaw, const ObstacleMap& map, const PlannerParams& p) noexcept {
  RepositionPlan best;
  best.cost = INFINITY;
  const Point goal{gx, gy};
  // The direct straight, forwards or backwards.
  for (bool reverse : {false, true}) {
    PlanBuilder b(start, map, p);
    b.straight_to(goal, reverse);
    const RepositionPlan plan = b.finish(lx, ly, preferred_yaw);
    if (better(plan, best)) best = plan;
  }
  if (best.feasible || map.size() == 0) return best;
  // Round a box: through a via point farther out from the look point, at
  // angles between and beside the start's and the goal's.
  const double a0 = std::atan2(start.y_m - ly, start.x_m - lx);
  const double a1 = std::atan2(gy - ly, gx - lx);
  const double span = wrap_angle(a1 - a0);
  const double r = std::hypot(gx - lx, gy - ly) + p.via_clearance_m;
  constexpr double kViaFractions[kViaCandidates] = {0.5, 0.25, 0.75, 1.0};
  for (double f : kViaFractions) {
    const double a = a0 + f * span;
    const Point via{lx + r * std::cos(a), ly + r * std::sin(a)};
    if (map.collides(via.x, via.y)) continue;
    for (int dirs = 0; dirs < 4; ++dirs) {
      PlanBuilder b(start, map, p);
      b.straight_to(via, (dirs & 1) != 0);
      b.straight_to(goal, (dirs & 2) != 0);
      const RepositionPlan plan = b.finish(lx, ly, preferred_yaw);
      if (better(plan, best)) best = plan;
    }
  }
  return best;
}

}  // namespace coopnav::navigation
