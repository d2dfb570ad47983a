#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/follower.hpp"

using coopnav::deg_to_rad;
using coopnav::kPi;
using coopnav::Pose2D;
using namespace coopnav::navigation;

TEST_GROUP(Follower) {
  FollowerParams params;
  Follower follower{params};
};

TEST(Follower, ViewingAngleIsNinetyDegreesStraightBehindAndZeroAtTheSide) {
  const Pose2D h{0, 0, 0};  // facing +x; its back faces -x
  DOUBLES_EQUAL(kPi / 2, viewing_angle(h, -1.0, 0.0), 1e-12);
  DOUBLES_EQUAL(0.0, viewing_angle(h, 0.0, -1.0), 1e-12);
  DOUBLES_EQUAL(deg_to_rad(45), viewing_angle(h, -1.0, -1.0), 1e-12);
}

TEST(Follower, KeepsDistanceDOnTheLineOfSightFacingTheHumanoid) {
  const FollowerOutput out = follower.update({0, 0, 0}, {2.0, 0.0, 0.0});
  CHECK(out.mode == FollowerMode::kFollowing);
  DOUBLES_EQUAL(2.0 - params.distance_m, out.robot_target.x_m, 1e-12);
  DOUBLES_EQUAL(0.0, out.robot_target.y_m, 1e-12);
  DOUBLES_EQUAL(0.0, *out.robot_target.yaw_rad, 1e-12);
  CHECK_FALSE(out.stop_humanoid);
}

TEST(Follower, PanCentresAHumanoidOffToTheSide) {
  const FollowerOutput out = follower.update({0, 0, 0}, {1.0, 1.0, deg_to_rad(45)});
  DOUBLES_EQUAL(deg_to_rad(45), out.pan_rad, 1e-12);
}

TEST(Follower, BelowTheCriticalAngleStopsTheHumanoidAndGoesToPD) {
  // Humanoid at (1.2, 0) turned to face +y: the robot at the origin sees its side.
  const Pose2D h{1.2, 0.0, kPi / 2};
  const FollowerOutput out = follower.update({0, 0, 0}, h);
  CHECK(out.mode == FollowerMode::kRepositioning);
  CHECK_TRUE(out.stop_humanoid);
  // P_D: distance d straight behind the humanoid, facing it.
  DOUBLES_EQUAL(1.2, out.robot_target.x_m, 1e-9);
  DOUBLES_EQUAL(-params.distance_m, out.robot_target.y_m, 1e-9);
  DOUBLES_EQUAL(kPi / 2, *out.robot_target.yaw_rad, 1e-9);
}

TEST(Follower, AtPDTurnsUntilCentredThenResumesFollowing) {
  const Pose2D h{1.2, 0.0, kPi / 2};
  follower.update({0, 0, 0}, h);
  const FollowerOutput arrived = follower.update({1.2, -params.distance_m, 0.0}, h);
  CHECK(arrived.mode == FollowerMode::kCentering);
  CHECK(follower.update({1.2, -params.distance_m, 0.5}, h).mode == FollowerMode::kCentering);
  CHECK(follower.update({1.2, -params.distance_m, kPi / 2}, h).mode == FollowerMode::kFollowing);
}

TEST(Follower, AnObstacleAtPDGivesTheNearestFreePoseThatStillSeesTheMarker) {
  CHECK_TRUE(follower.add_obstacle({1.0, -1.5, 1.4, -1.0}));  // a box right on P_D = (1.2, -1.2)
  const Pose2D h{1.2, 0.0, kPi / 2};
  bool sees = false;
  const PolarTarget t = follower.reposition_target(h, sees);
  CHECK_TRUE(sees);
  CHECK_FALSE(follower.collides(t.x_m, t.y_m));
  CHECK_TRUE(follower.line_of_sight(t.x_m, t.y_m, h.x_m, h.y_m));
  CHECK(viewing_angle(h, t.x_m, t.y_m) >= params.critical_angle_rad);
  DOUBLES_EQUAL(params.distance_m, std::hypot(t.x_m - h.x_m, t.y_m - h.y_m), 1e-9);
}

TEST(Follower, LineOfSightIsBlockedByABoxBetween) {
  CHECK_TRUE(follower.add_obstacle({0.4, -0.1, 0.6, 0.1}));
  CHECK_FALSE(follower.line_of_sight(0, 0, 1, 0));
  CHECK_TRUE(follower.line_of_sight(0, 0.5, 1, 0.5));
}
