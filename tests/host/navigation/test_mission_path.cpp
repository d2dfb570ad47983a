#include <CppUTest/TestHarness.h>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/mission_path.hpp"

using coopnav::deg_to_rad;
using coopnav::kPi;
using namespace coopnav::navigation;

namespace {
using Kind = MissionLeg::Kind;
const MissionLeg kCurve90[] = {{Kind::kStraight, 2.0}, {Kind::kTurn, kPi / 2}, {Kind::kStraight, 1.5}};
}  // namespace

TEST_GROUP(MissionPath) { MissionPath path; };

TEST(MissionPath, CornersFollowTheLegsFromTheStartPose) {
  CHECK_TRUE(path.build({1.0, 1.0, 0.0}, kCurve90, 3));
  DOUBLES_EQUAL(3.0, path.pose_at_leg_start(1).x_m, 1e-12);
  DOUBLES_EQUAL(kPi / 2, path.pose_at_leg_start(2).yaw_rad, 1e-12);
  DOUBLES_EQUAL(3.0, path.end_pose().x_m, 1e-12);
  DOUBLES_EQUAL(2.5, path.end_pose().y_m, 1e-12);
  DOUBLES_EQUAL(3.5, path.length_m(), 1e-12);
}

TEST(MissionPath, ProjectionGivesLateralDeviationAndProgress) {
  CHECK_TRUE(path.build({0, 0, 0}, kCurve90, 3));
  const PathProjection p = path.project(1.0, 0.2);
  DOUBLES_EQUAL(0.2, p.distance_m, 1e-12);
  DOUBLES_EQUAL(1.0, p.progress_m, 1e-12);
  const PathProjection q = path.project(2.1, 1.0);  // beside the second straight
  DOUBLES_EQUAL(0.1, q.distance_m, 1e-12);
  DOUBLES_EQUAL(3.0, q.progress_m, 1e-12);
  LONGS_EQUAL(2, q.leg);
}

TEST(MissionPath, RefusesBadLegs) {
  const MissionLeg zero_turn[] = {{Kind::kTurn, 0.0}};
  const MissionLeg negative[] = {{Kind::kStraight, -1.0}};
  CHECK_FALSE(path.build({0, 0, 0}, zero_turn, 1));
  CHECK_FALSE(path.build({0, 0, 0}, negative, 1));
  MissionLeg many[kMaxLegs + 1];
  for (auto& l : many) l = {Kind::kStraight, 1.0};
  CHECK_FALSE(path.build({0, 0, 0}, many, kMaxLegs + 1));
}

TEST(MissionPath, PointOnLegIsClampedToTheLeg) {
  CHECK_TRUE(path.build({0, 0, deg_to_rad(90)}, kCurve90, 1));
  DOUBLES_EQUAL(2.0, path.point_on_leg(0, 5.0).y_m, 1e-12);
  DOUBLES_EQUAL(0.0, path.point_on_leg(0, -1.0).y_m, 1e-12);
}
