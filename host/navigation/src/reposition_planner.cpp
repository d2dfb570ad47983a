#include "coopnav/navigation/reposition_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

  double x() const { return x_; }
  double y() const { return y_; }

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

// Distance from (px, py) to the segment (x0, y0)–(x1, y1).
double segment_distance(double x0, double y0, double x1, double y1, double px, double py) {
  const double dx = x1 - x0, dy = y1 - y0;
  const double l2 = dx * dx + dy * dy;
  const double t = l2 > 0.0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(x0 + t * dx - px, y0 + t * dy - py);
}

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
  best.cost = std::numeric_limits<double>::infinity();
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

namespace coopnav::navigation {

RepositionPlan plan_into_region(const coopnav::Pose2D& start, const GoalRegion& g, double preferred_yaw,
                                const ObstacleMap& map, const PlannerParams& p) noexcept {
  RepositionPlan best;
  best.cost = std::numeric_limits<double>::infinity();
  const coopnav::Pose2D& H = g.humanoid;
  const double rear = H.yaw_rad + kPi;
  const double c0 = std::cos(start.yaw_rad), s0 = std::sin(start.yaw_rad);
  for (int i = 0; i < kCuspFirst; ++i) {
    const double s1 = -1.0 + 0.1 * i;
    const double x1 = start.x_m + s1 * c0, y1 = start.y_m + s1 * s0;
    if (segment_distance(start.x_m, start.y_m, x1, y1, H.x_m, H.y_m) < g.humanoid_clearance_m) continue;
    for (int k = 0; k <= kCuspHeadings; ++k) {
      const double h2 = k < kCuspHeadings ? start.yaw_rad + k * (2.0 * kPi / kCuspHeadings) : preferred_yaw;
      const double c2 = std::cos(h2), s2 = std::sin(h2);
      for (int j = 0; j < kCuspSecond; ++j) {
        const double len2 = -2.0 + 0.1 * j;
        const double x2 = x1 + len2 * c2, y2 = y1 + len2 * s2;
        const double dist = std::hypot(x2 - H.x_m, y2 - H.y_m);
        if (dist < g.dist_min_m || dist > g.dist_max_m) continue;
        const double phi = wrap_angle(std::atan2(y2 - H.y_m, x2 - H.x_m) - rear);
        if (phi < g.phi_min_rad || phi > g.phi_max_rad) continue;
        // Cost before the final rotation and the boxes: skip what cannot win.
        const double rot_lower = std::abs(wrap_angle(h2 - start.yaw_rad));
        const double length = std::abs(s1) + std::abs(len2);
        const double lower =
            rot_lower + p.length_cost_rad_per_m * length + p.distance_cost_rad_per_m * std::abs(dist - g.dist_ideal_m);
        if (lower >= best.cost) continue;
        if (segment_distance(x1, y1, x2, y2, H.x_m, H.y_m) < g.humanoid_clearance_m) continue;
        PlanBuilder b(start, map, p);
        if (std::abs(s1) > 1e-9) b.straight_to({x1, y1}, s1 < 0.0);
        if (std::abs(len2) > 1e-9) b.straight_to({x2, y2}, len2 < 0.0);  // along h2, forwards or backwards
        RepositionPlan plan = b.finish(H.x_m, H.y_m, preferred_yaw);
        plan.cost += p.length_cost_rad_per_m * length + p.distance_cost_rad_per_m * std::abs(dist - g.dist_ideal_m);
        if (plan.feasible && map.size() > 0 && !map.line_of_sight(x2, y2, H.x_m, H.y_m)) plan.feasible = false;
        if (plan.feasible && plan.cost < best.cost) best = plan;
      }
    }
  }
  if (!(best.cost < std::numeric_limits<double>::infinity())) best.feasible = false;
  return best;
}

}  // namespace coopnav::navigation
