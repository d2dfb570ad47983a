// coopnav/navigation/reposition_planner.hpp — a purposeful path for the
// wheeled robot to a repositioning pose (P_D of thesis §4.7, and each curve
// step's pose of §4.5): rotate on the spot, drive straight (forwards or
// backwards), rotate — the shortest-path family of a differential drive that
// can turn on the spot (docs/mission.md, "Repositioning", says why this one).
//
// The plan:
//   - every rotation goes the short way (wrapped to (−π, π]: never more than
//     180° in one segment);
//   - each straight is driven forwards or backwards, whichever costs less;
//   - it ends with the look point (the standing humanoid) within
//     view_limit_rad of the heading, so the pan axis centres the marker —
//     the robot need not face the humanoid, and does not turn further than
//     that;
//   - the cost of a candidate is its rotation plus the rotation still owed to
//     `preferred_yaw_rad` (where the robot will be heading once the humanoid
//     walks on) plus a small charge per metre driven backwards; the cheapest
//     collision-free candidate wins;
//   - candidates: the direct straight, or two straights through a via point
//     off the circle around the look point (when a box is in the way).
// Speed and acceleration limits are the tracking controller's
// (polar_controller.hpp): the plan is geometric.
//
// Memory: a RepositionPlan is ~250 B, by value. plan_reposition() tries at
// most 2 + 4 × kViaCandidates candidates, each O(length / step × obstacles):
// bounded, noexcept, no allocation: real-time safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/navigation/obstacle_map.hpp"

namespace coopnav::navigation {

inline constexpr std::size_t kMaxPlanSegments = 5;  // rotate, straight, rotate, straight, rotate
inline constexpr int kViaCandidates = 4;

struct PlannerParams {
  double view_limit_rad = 1.22;          // |bearing| of the look point the pan axis still centres (70°)
  double reverse_cost_rad_per_m = 0.05;  // tie-break: forwards when it costs the same
  double path_check_step_m = 0.05;       // collision samples along a straight
  double via_clearance_m = 0.45;         // via points this far beyond the goal's distance from the look point
  double length_cost_rad_per_m = 0.6;    // plan_into_region: time spent driving
  double distance_cost_rad_per_m = 0.5;  // plan_into_region: ending away from dist_ideal
};

enum class SegmentKind : std::uint8_t { kRotate, kStraight };

struct PlanSegment {
  SegmentKind kind = SegmentKind::kRotate;
  double x_m = 0.0, y_m = 0.0;  // kStraight: where it ends (kRotate: where it turns)
  double yaw_rad = 0.0;         // kRotate: the heading to turn to; kStraight: the heading driven at
  bool reverse = false;         // kStraight: driven backwards
};

struct RepositionPlan {
  std::array<PlanSegment, kMaxPlanSegments> segments{};
  std::size_t count = 0;
  bool feasible = false;      // false: every candidate hit a box
  double rotation_rad = 0.0;  // Σ |rotation| of the segments
  double length_m = 0.0;
  double reverse_m = 0.0;
  double final_yaw_rad = 0.0;
  double cost = 0.0;
};

// Where a repositioning may end: around the standing humanoid (the look
// point) at an angle φ from straight behind it (CCW positive) in
// [phi_min, phi_max] and a distance in [dist_min, dist_max].
struct GoalRegion {
  coopnav::Pose2D humanoid;
  double phi_min_rad = 0.0, phi_max_rad = 0.0;
  double dist_min_m = 0.9, dist_ideal_m = 1.2, dist_max_m = 1.7;
  double humanoid_clearance_m = 0.6;  // no straight passes nearer the humanoid's centre than this
};

// The cheapest plan of the form straight – rotate – straight – rotate (each
// straight forwards or backwards, the first along the current heading) that
// ends in `region` with the humanoid in view, the rotation still owed to
// preferred_yaw_rad, the length driven and the distance from dist_ideal all
// counted in its cost: the cusp paths of Reeds–Shepp's family that a robot
// turning on the spot can drive. Searched on a grid (kCuspFirst ×
// kCuspHeadings × kCuspSecond candidates, O(1) each; the straights of a
// candidate are checked against the boxes only when it is the best so far).
// feasible is false when no candidate is collision-free.
RepositionPlan plan_into_region(const coopnav::Pose2D& start, const GoalRegion& region, double preferred_yaw_rad,
                                const ObstacleMap& map, const PlannerParams& params) noexcept;

inline constexpr int kCuspFirst = 21;     // first straight: -1.0 .. 1.0 m every 0.1 m
inline constexpr int kCuspHeadings = 24;  // second heading: every 15° (and the preferred one)
inline constexpr int kCuspSecond = 41;    // second straight: -2.0 .. 2.0 m every 0.1 m

// The plan from `start` to (goal_x, goal_y), ending with (look_x, look_y) in view.
RepositionPlan plan_reposition(const coopnav::Pose2D& start, double goal_x_m, double goal_y_m, double look_x_m,
                               double look_y_m, double preferred_yaw_rad, const ObstacleMap& map,
                               const PlannerParams& params) noexcept;

// The heading nearest to yaw_rad from which (look_x, look_y), seen from (x, y),
// lies within limit_rad of straight ahead (yaw_rad itself when it already does).
double heading_in_view(double yaw_rad, double x_m, double y_m, double look_x_m, double look_y_m,
                       double limit_rad) noexcept;

}  // namespace coopnav::navigation
