#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/follower.hpp"

using coopnav::deg_to_rad;
using coopnav::kPi;
using coopnav::Pose2D;
using coopnav::wrap_angle;
using namespace coopnav::navigation;

namespace {

// Where the plan ends: the last straight's end.
void plan_end(const RepositionPlan& plan, double& x, double& y) {
  for (std::size_t i = 0; i < plan.count; ++i) {
    if (plan.segments[i].kind == SegmentKind::kStraight) {
      x = plan.segments[i].x_m;
      y = plan.segments[i].y_m;
    }
  }
}

// Walks the robot through the plan, one segment's end pose per update.
Pose2D execute_plan(Follower& f, Pose2D robot, const Pose2D& humanoid) {
  for (int i = 0; i < 10 && f.mode() == FollowerMode::kRepositioning; ++i) {
    const PlanSegment& s = f.plan().segments[f.plan_segment()];
    if (s.kind == SegmentKind::kRotate) {
      robot.yaw_rad = s.yaw_rad;
    } else {
      robot.x_m = s.x_m;
      robot.y_m = s.y_m;
    }
    f.update(robot, humanoid);
  }
  return robot;
}

}  // namespace

TEST_GROUP(Follower) {
  FollowerParams params;
  Follower follower{params};
  // Straight behind a humanoid at the origin facing `yaw`, at distance d, facing it.
  Pose2D behind(double yaw) const {
    return {-params.distance_m * std::cos(yaw), -params.distance_m * std::sin(yaw), yaw};
  }
};

TEST(Follower, ViewingAngleIsNinetyDegreesStraightBehindAndZeroAtTheSide) {
  const Pose2D h{0, 0, 0};  // facing +x; its back faces -x
  DOUBLES_EQUAL(kPi / 2, viewing_angle(h, -1.0, 0.0), 1e-12);
  DOUBLES_EQUAL(0.0, viewing_angle(h, 0.0, -1.0), 1e-12);
  DOUBLES_EQUAL(deg_to_rad(45), viewing_angle(h, -1.0, -1.0), 1e-12);
}

TEST(Follower, KeepsDistanceDOnTheLineOfSightWithoutTurningToFaceTheHumanoid) {
  const FollowerOutput out = follower.update({0, 0, 0}, {2.0, 0.0, 0.0});
  CHECK(out.mode == FollowerMode::kFollowing);
  DOUBLES_EQUAL(2.0 - params.distance_m, out.robot_target.x_m, 1e-12);
  DOUBLES_EQUAL(0.0, out.robot_target.y_m, 1e-12);
  CHECK_FALSE(out.robot_target.yaw_rad.has_value());  // the pan centres the marker
  CHECK_FALSE(out.stop_humanoid);
}

TEST(Follower, TurnsToFaceTheHumanoidOnlyWhenThePanCouldNotCentreIt) {
  const Pose2D h{1.2, 0.0, 0.0};
  const FollowerOutput side = follower.update({0, 0, deg_to_rad(60)}, h);  // bearing -60°: in view
  CHECK_FALSE(side.robot_target.yaw_rad.has_value());
  const FollowerOutput far_side = follower.update({0, 0, deg_to_rad(85)}, h);  // bearing -85°: beyond 80 - 10
  CHECK_TRUE(far_side.robot_target.yaw_rad.has_value());
  DOUBLES_EQUAL(0.0, *far_side.robot_target.yaw_rad, 1e-12);
}

TEST(Follower, PanCentresAHumanoidOffToTheSide) {
  const FollowerOutput out = follower.update({0, 0, 0}, {1.0, 1.0, deg_to_rad(45)});
  DOUBLES_EQUAL(deg_to_rad(45), out.pan_rad, 1e-12);
}

TEST(Follower, BelowTheCriticalAngleStopsTheHumanoidAndPlansAPathRoundPD) {
  // Humanoid at (1.2, 0) turned to face +y: the robot at the origin sees its side.
  const Pose2D h{1.2, 0.0, kPi / 2};
  const FollowerOutput out = follower.update({0, 0, 0}, h);
  CHECK(out.mode == FollowerMode::kRepositioning);
  CHECK_TRUE(out.stop_humanoid);
  // Round P_D (straight behind, at d): within the lead limit of it, near d.
  double x = 0, y = 0;
  plan_end(follower.plan(), x, y);
  const double phi = wrap_angle(std::atan2(y - h.y_m, x - h.x_m) - (h.yaw_rad + kPi));
  CHECK(std::abs(phi) <= follower.lead_limit() + deg_to_rad(5) + 1e-9);
  CHECK(viewing_angle(h, x, y) >= params.critical_angle_rad);
  const double dist = std::hypot(x - h.x_m, y - h.y_m);
  CHECK(dist >= 0.75 * params.distance_m - 1e-9 && dist <= 1.4 * params.distance_m + 1e-9);
  // Where it ends, the pan centres the marker.
  const double bearing = wrap_angle(std::atan2(h.y_m - y, h.x_m - x) - follower.plan().final_yaw_rad);
  CHECK(std::abs(bearing) <= params.pan_limit_rad - params.view_margin_rad + 1e-9);
  // It never turns more than half a turn at once, and less than a full turn in all.
  CHECK(follower.plan().rotation_rad < 2 * kPi);
}

TEST(Follower, ThePlanIsTrackedSegmentBySegmentThenFollowingResumes) {
  const Pose2D h{1.2, 0.0, kPi / 2};
  FollowerOutput out = follower.update({0, 0, 0}, h);
  const PlanSegment first = follower.plan().segments[0];
  // The reference is the current segment's: a rotation on the spot or a straight's end.
  if (first.kind == SegmentKind::kRotate) {
    DOUBLES_EQUAL(first.yaw_rad, *out.robot_target.yaw_rad, 1e-12);
  } else {
    DOUBLES_EQUAL(first.x_m, out.robot_target.x_m, 1e-12);
  }
  const Pose2D end = execute_plan(follower, {0, 0, 0}, h);
  CHECK(follower.mode() == FollowerMode::kFollowing);
  out = follower.update(end, h);
  CHECK_FALSE(out.stop_humanoid);
  CHECK(out.viewing_angle_rad >= params.critical_angle_rad);
}

TEST(Follower, ACurveStepThatStillSeesTheMarkerWellNeedsNoRepositioning) {
  const Pose2D h{0, 0, 0};
  follower.begin_curve_reposition(behind(0.0), h, deg_to_rad(30), kPi / 2);
  CHECK(follower.mode() == FollowerMode::kFollowing);
}

TEST(Follower, ACurveStepThatWouldLoseTheMarkerSendsTheRobotAheadOfTheTurn) {
  // The humanoid has turned its first 30° step of a 90° curve; the robot is still where it was.
  const Pose2D h{0, 0, deg_to_rad(30)};
  const Pose2D r = behind(0.0);
  follower.begin_curve_reposition(r, h, deg_to_rad(60), kPi / 2);
  CHECK(follower.mode() == FollowerMode::kRepositioning);
  double x = 0, y = 0;
  plan_end(follower.plan(), x, y);
  // Lead: L = 90° − θc − margin beyond straight behind, on the side the
  // humanoid turns to (the rest, 60°, is more than L + the end lead).
  const double lead = wrap_angle(std::atan2(y, x) - (h.yaw_rad + kPi));
  DOUBLES_EQUAL(follower.lead_limit(), lead, deg_to_rad(5) + 1e-9);
  // No rotation over 180°, and the whole plan turns less than a half turn.
  double yaw = r.yaw_rad;
  for (std::size_t i = 0; i < follower.plan().count; ++i) {
    CHECK(std::abs(wrap_angle(follower.plan().segments[i].yaw_rad - yaw)) <= kPi);
    yaw = follower.plan().segments[i].yaw_rad;
  }
  CHECK(follower.plan().rotation_rad < kPi);
}

TEST(Follower, AfterTheLastStepItStaysWhenNearStraightBehind) {
  const Pose2D h{0, 0, kPi / 2};
  follower.begin_curve_reposition(behind(kPi / 2 - deg_to_rad(20)), h, kPi / 2, kPi / 2);  // φ = −20°
  CHECK(follower.mode() == FollowerMode::kFollowing);
}

TEST(Follower, WhileTheHumanoidTurnsFollowingHoldsThePosition) {
  const Pose2D r = behind(0.0);
  const FollowerOutput out = follower.update({r.x_m - 0.3, r.y_m, 0.0}, {0, 0, deg_to_rad(20)}, false);
  DOUBLES_EQUAL(r.x_m - 0.3, out.robot_target.x_m, 1e-12);  // 0.3 m too far, and it waits
  DOUBLES_EQUAL(r.y_m, out.robot_target.y_m, 1e-12);
}

TEST(Follower, AnObstacleAtThePoseGivesTheNearestFreeOneThatStillSeesTheMarker) {
  CHECK_TRUE(follower.add_obstacle({1.0, -1.5, 1.4, -1.0}));  // a box right on P_D = (1.2, -1.2)
  const Pose2D h{1.2, 0.0, kPi / 2};
  RepositionPlan plan;
  CHECK_TRUE(follower.plan_to_circle({0, 0, 0}, h, 0.0, h.yaw_rad, plan));
  double x = 0, y = 0;
  plan_end(plan, x, y);
  CHECK_FALSE(follower.obstacles().collides(x, y));
  CHECK_TRUE(follower.obstacles().line_of_sight(x, y, h.x_m, h.y_m));
  CHECK(viewing_angle(h, x, y) >= params.critical_angle_rad);
  DOUBLES_EQUAL(params.distance_m, std::hypot(x - h.x_m, y - h.y_m), 1e-9);
}

TEST(Follower, BoxedInItHoldsStillAndKeepsTheHumanoidStopped) {
  // A wall of boxes round the humanoid at distance d: no pose on the circle is free.
  CHECK_TRUE(follower.add_obstacle({-2.0, -2.0, 2.0, -0.9}));
  CHECK_TRUE(follower.add_obstacle({-2.0, 0.9, 2.0, 2.0}));
  CHECK_TRUE(follower.add_obstacle({-2.0, -2.0, -0.9, 2.0}));
  CHECK_TRUE(follower.add_obstacle({0.9, -2.0, 2.0, 2.0}));
  const Pose2D h{0.0, 0.0, kPi / 2};
  for (int i = 0; i < 3 * kBlockedRetryCycles; ++i) {
    const FollowerOutput out = follower.update({-0.5, 0.0, 0.0}, h);  // θ = 0: it must reposition
    CHECK(out.mode == FollowerMode::kBlocked);
    CHECK_TRUE(out.hold);
    CHECK_TRUE(out.stop_humanoid);
  }
}

TEST(Follower, CancelEndsThePlanAtOnce) {
  follower.update({0, 0, 0}, {1.2, 0.0, kPi / 2});
  CHECK(follower.mode() == FollowerMode::kRepositioning);
  follower.cancel();
  CHECK(follower.mode() == FollowerMode::kFollowing);
}
