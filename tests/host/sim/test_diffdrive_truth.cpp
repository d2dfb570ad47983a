// Ground truth of the differential-drive robot: path cutting, errors, slip, encoder ticks.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/diffdrive_truth.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {

RobotSpec robot_with(std::vector<PathSegment> path) {
  RobotSpec r;
  r.start = {1.0, 2.0, 0.0};
  r.path = std::move(path);
  r.step_m = 0.03;
  r.step_rad = deg_to_rad(6.0);
  return r;
}

OdometrySpec perfect_odometry() {
  OdometrySpec o;
  o.wheel_radius_m = 0.03;
  o.baseline_m = 0.25;
  o.ticks_per_rev = 1 << 20;
  return o;
}

coopnav::Pose2D run_to_end(DiffDriveTruth& t) {
  TruthStep s;
  while (t.step(s)) {
  }
  return t.pose();
}

}  // namespace

TEST_GROUP(DiffDriveTruth){};

TEST(DiffDriveTruth, PathIsCutIntoEqualIterationsNoLargerThanTheStep) {
  const auto plan = plan_iterations(robot_with(
      {{PathSegment::Kind::kForward, 0.1, 0.0, 0.0}, {PathSegment::Kind::kRotate, 0.0, deg_to_rad(90.0), 0.0}}));
  LONGS_EQUAL(4 + 15, plan.size());
  DOUBLES_EQUAL(0.025, plan[0].linear_m, 1e-12);
  DOUBLES_EQUAL(deg_to_rad(6.0), plan[4].angular_rad, 1e-12);
  DOUBLES_EQUAL(0.0, plan[4].linear_m, 0.0);
}

TEST(DiffDriveTruth, WithoutErrorsTheRobotFollowsThePathExactly) {
  DiffDriveTruth t(
      robot_with({{PathSegment::Kind::kForward, 1.0, 0.0, 0.0}, {PathSegment::Kind::kArc, 0.0, kPi / 2, 0.5}}),
      perfect_odometry(), 1);
  const coopnav::Pose2D end = run_to_end(t);
  DOUBLES_EQUAL(2.5, end.x_m, 1e-9);
  DOUBLES_EQUAL(2.5, end.y_m, 1e-9);
  DOUBLES_EQUAL(kPi / 2, end.yaw_rad, 1e-9);
}

TEST(DiffDriveTruth, LargerTrueBaselineTurnsLessThanCommanded) {
  OdometrySpec o = perfect_odometry();
  o.baseline_error = 0.02;
  DiffDriveTruth t(robot_with({{PathSegment::Kind::kRotate, 0.0, kPi, 0.0}}), o, 1);
  const coopnav::Pose2D end = run_to_end(t);
  DOUBLES_EQUAL(kPi / 1.02, end.yaw_rad, 1e-9);
}

TEST(DiffDriveTruth, EncoderIncrementsAreWholeTicksAndDoNotAccumulateError) {
  OdometrySpec o = perfect_odometry();
  o.ticks_per_rev = 100;
  DiffDriveTruth t(robot_with({{PathSegment::Kind::kForward, 2.0, 0.0, 0.0}}), o, 1);
  const double tick_rad = 2.0 * kPi / 100;
  double sum_rad = 0.0;
  TruthStep s;
  while (t.step(s)) {
    const double ticks = s.odometry.right_rad / tick_rad;
    DOUBLES_EQUAL(std::round(ticks), ticks, 1e-9);
    sum_rad += s.odometry.right_rad;
  }
  // Total encoder angle within one tick of the true 2 m / r wheel rotation.
  DOUBLES_EQUAL(2.0 / 0.03, sum_rad, tick_rad);
}

TEST(DiffDriveTruth, SlipIsSeededAndMakesOdometryDrift) {
  OdometrySpec o = perfect_odometry();
  o.slip_sigma = 0.02;
  const RobotSpec r = robot_with({{PathSegment::Kind::kForward, 3.0, 0.0, 0.0}});
  DiffDriveTruth a(r, o, 5), b(r, o, 5), c(r, o, 6);
  const coopnav::Pose2D pa = run_to_end(a), pb = run_to_end(b), pc = run_to_end(c);
  DOUBLES_EQUAL(pa.x_m, pb.x_m, 0.0);  // same seed, same truth
  CHECK(std::abs(pa.x_m - pc.x_m) > 1e-6);
  CHECK(std::abs(pa.yaw_rad) > 1e-4);  // slip turned the robot; the encoders cannot see it
}
