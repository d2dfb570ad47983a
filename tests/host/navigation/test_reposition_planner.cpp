#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/reposition_planner.hpp"

using coopnav::deg_to_rad;
using coopnav::kPi;
using coopnav::Pose2D;
using coopnav::wrap_angle;
using namespace coopnav::navigation;

namespace {

// The largest single rotation of a plan, from the start heading on.
double largest_rotation(const RepositionPlan& plan, double start_yaw) {
  double yaw = start_yaw, largest = 0.0;
  for (std::size_t i = 0; i < plan.count; ++i) {
    largest = std::max(largest, std::abs(wrap_angle(plan.segments[i].yaw_rad - yaw)));
    yaw = plan.segments[i].yaw_rad;
  }
  return largest;
}

}  // namespace

TEST_GROUP(RepositionPlanner) {
  PlannerParams params;
  ObstacleMap empty{0.25};
};

TEST(RepositionPlanner, AGoalBehindIsReachedBackwardsWithoutTurning) {
  // Facing the humanoid at (1.2, 0); the goal 1 m straight behind the robot.
  const RepositionPlan plan = plan_reposition({0, 0, 0}, -1.0, 0.0, 1.2, 0.0, 0.0, empty, params);
  CHECK_TRUE(plan.feasible);
  LONGS_EQUAL(1, plan.count);
  CHECK(plan.segments[0].kind == SegmentKind::kStraight);
  CHECK_TRUE(plan.segments[0].reverse);
  DOUBLES_EQUAL(0.0, plan.rotation_rad, 1e-12);
  DOUBLES_EQUAL(1.0, plan.reverse_m, 1e-12);
}

TEST(RepositionPlanner, RotationsGoTheShortWayAcrossPlusMinus180Degrees) {
  // Heading 170°, the goal along −170°: 20° to the left, not 340° to the right.
  const double chord = deg_to_rad(-170);
  const RepositionPlan plan = plan_reposition({0, 0, deg_to_rad(170)}, std::cos(chord), std::sin(chord),
                                              5 * std::cos(chord), 5 * std::sin(chord), chord, empty, params);
  CHECK_TRUE(plan.feasible);
  DOUBLES_EQUAL(deg_to_rad(20), plan.rotation_rad, 1e-9);
}

TEST(RepositionPlanner, NoRotationSegmentExceedsAHalfTurn) {
  for (int deg = -180; deg <= 180; deg += 15) {
    const double a = deg_to_rad(deg);
    const RepositionPlan plan =
        plan_reposition({0, 0, 0}, std::cos(a), std::sin(a), 0.0, 2.0, deg_to_rad(90), empty, params);
    CHECK_TRUE(plan.feasible);
    CHECK(largest_rotation(plan, 0.0) <= kPi + 1e-12);
    // Forwards or backwards: the chord's own direction is never more than 90° away.
    CHECK(plan.rotation_rad <= 2 * kPi);
  }
}

TEST(RepositionPlanner, ItEndsWithTheLookPointInViewButDoesNotTurnFurther) {
  // From the origin facing +x to (0, -1.2), the humanoid at (0, 0) straight "above" the goal.
  const RepositionPlan plan = plan_reposition({0, 0, 0}, 1.2, -1.2, 1.2, 0.0, kPi / 2, empty, params);
  CHECK_TRUE(plan.feasible);
  const double bearing = wrap_angle(std::atan2(1.2, 0.0) - plan.final_yaw_rad);
  CHECK(std::abs(bearing) <= params.view_limit_rad + 1e-9);
  // The last rotation (if any) stops at the edge of the view, not facing the humanoid.
  if (plan.segments[plan.count - 1].kind == SegmentKind::kRotate) {
    DOUBLES_EQUAL(params.view_limit_rad, std::abs(bearing), 1e-9);
  }
}

TEST(RepositionPlanner, HeadingInViewKeepsAHeadingThatAlreadySees) {
  DOUBLES_EQUAL(0.3, heading_in_view(0.3, 0, 0, 1, 0, 0.5), 1e-12);
  DOUBLES_EQUAL(0.5, heading_in_view(0.9, 0, 0, 1, 0, 0.5), 1e-12);
  DOUBLES_EQUAL(-0.5, heading_in_view(-2.0, 0, 0, 1, 0, 0.5), 1e-12);
}

TEST(RepositionPlanner, ABoxAcrossTheStraightIsDrivenRoundThroughAViaPoint) {
  ObstacleMap map{0.25};
  CHECK_TRUE(map.add({0.9, -0.2, 1.1, 0.2}));  // on the straight from (0, 0) to (2, 0)
  const RepositionPlan plan = plan_reposition({0, 0, 0}, 2.0, 0.0, 1.0, 1.5, 0.0, map, params);
  CHECK_TRUE(plan.feasible);
  int straights = 0;
  double x = 0, y = 0;
  for (std::size_t i = 0; i < plan.count; ++i) {
    const PlanSegment& s = plan.segments[i];
    if (s.kind != SegmentKind::kStraight) continue;
    CHECK_TRUE(map.segment_free(x, y, s.x_m, s.y_m, 0.01));
    x = s.x_m;
    y = s.y_m;
    ++straights;
  }
  LONGS_EQUAL(2, straights);
  DOUBLES_EQUAL(2.0, x, 1e-12);
  DOUBLES_EQUAL(0.0, y, 1e-12);
}

TEST(RepositionPlanner, AGoalInsideABoxIsInfeasible) {
  ObstacleMap map{0.25};
  CHECK_TRUE(map.add({1.5, -0.5, 2.5, 0.5}));
  CHECK_FALSE(plan_reposition({0, 0, 0}, 2.0, 0.0, 1.0, 1.5, 0.0, map, params).feasible);
}

TEST_GROUP(ObstacleMap){};

TEST(ObstacleMap, LineOfSightIsBlockedByABoxBetween) {
  ObstacleMap map{0.25};
  CHECK_TRUE(map.add({0.4, -0.1, 0.6, 0.1}));
  CHECK_FALSE(map.line_of_sight(0, 0, 1, 0));
  CHECK_TRUE(map.line_of_sight(0, 0.5, 1, 0.5));
}

TEST(ObstacleMap, TheFootprintCollidesWithinItsRadiusOfABox) {
  ObstacleMap map{0.25};
  CHECK_TRUE(map.add({1.0, -0.5, 2.0, 0.5}));
  CHECK_TRUE(map.collides(0.8, 0.0));
  CHECK_FALSE(map.collides(0.7, 0.0));
  CHECK_FALSE(map.segment_free(0.0, 0.0, 3.0, 0.0, 0.05));
  CHECK_TRUE(map.segment_free(0.0, 1.0, 3.0, 1.0, 0.05));
}

TEST(RepositionPlanner, ACuspPathIntoTheRegionCostsLessThanRotateStraightRotate) {
  // The humanoid at the origin has turned to 30°; the robot stands where it
  // was, 1.2 m behind its old heading, facing it. The region: 0..30° of lead.
  const Pose2D humanoid{0, 0, deg_to_rad(30)};
  const Pose2D robot{-1.2, 0.0, 0.0};
  GoalRegion region;
  region.humanoid = humanoid;
  region.phi_min_rad = 0.0;
  region.phi_max_rad = deg_to_rad(30);
  const RepositionPlan cusp = plan_into_region(robot, region, deg_to_rad(60), empty, params);
  CHECK_TRUE(cusp.feasible);
  // The end is in the region.
  double x = robot.x_m, y = robot.y_m;
  for (std::size_t i = 0; i < cusp.count; ++i) {
    if (cusp.segments[i].kind == SegmentKind::kStraight) {
      x = cusp.segments[i].x_m;
      y = cusp.segments[i].y_m;
    }
  }
  const double phi = wrap_angle(std::atan2(y, x) - (humanoid.yaw_rad + kPi));
  CHECK(phi >= region.phi_min_rad - 1e-9 && phi <= region.phi_max_rad + 1e-9);
  const double dist = std::hypot(x, y);
  CHECK(dist >= region.dist_min_m && dist <= region.dist_max_m);
  // Against the straight to the circle at the middle of the region, both
  // charged the rotation still owed to 60°.
  const double mid = humanoid.yaw_rad + kPi + deg_to_rad(15);
  const RepositionPlan rtr =
      plan_reposition(robot, 1.2 * std::cos(mid), 1.2 * std::sin(mid), 0.0, 0.0, deg_to_rad(60), empty, params);
  const double owed_cusp = std::abs(wrap_angle(deg_to_rad(60) - cusp.final_yaw_rad));
  const double owed_rtr = std::abs(wrap_angle(deg_to_rad(60) - rtr.final_yaw_rad));
  CHECK(cusp.rotation_rad + owed_cusp < rtr.rotation_rad + owed_rtr);
  CHECK(largest_rotation(cusp, robot.yaw_rad) <= kPi);
}
