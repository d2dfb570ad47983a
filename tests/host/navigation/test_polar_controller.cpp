#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/polar_controller.hpp"

using coopnav::Pose2D;
using namespace coopnav::navigation;

namespace {

// Moves a differential-drive robot by its wheel commands for dt (exact kinematics, midpoint heading).
void drive(Pose2D& pose, const WheelCommand& w, const PolarControllerParams& p, double dt) {
  const double v = 0.5 * p.wheel_radius_m * (w.right_rad_s + w.left_rad_s);
  const double omega = p.wheel_radius_m * (w.right_rad_s - w.left_rad_s) / p.wheel_base_m;
  const double mid = pose.yaw_rad + 0.5 * omega * dt;
  pose.x_m += v * dt * std::cos(mid);
  pose.y_m += v * dt * std::sin(mid);
  pose.yaw_rad = coopnav::wrap_angle(pose.yaw_rad + omega * dt);
}

}  // namespace

TEST_GROUP(PolarController) { PolarControllerParams params; };

TEST(PolarController, StraightMotionTurnsBothWheelsEqually) {
  const WheelCommand w = to_wheels(0.2, 0.0, params);
  DOUBLES_EQUAL(0.2 / params.wheel_radius_m, w.left_rad_s, 1e-12);
  DOUBLES_EQUAL(w.left_rad_s, w.right_rad_s, 1e-12);
  CHECK_FALSE(w.saturated);
}

TEST(PolarController, TurningOnTheSpotTurnsTheWheelsOppositely) {
  const WheelCommand w = to_wheels(0.0, 1.0, params);
  DOUBLES_EQUAL(-w.left_rad_s, w.right_rad_s, 1e-12);
  CHECK(w.right_rad_s > 0);  // counter-clockwise: right wheel forward
}

TEST(PolarController, SaturationScalesBothWheelsAndKeepsTheCurvature) {
  const WheelCommand free = to_wheels(0.4, 2.0, PolarControllerParams{.max_wheel_rad_s = 1e9});
  const WheelCommand w = to_wheels(0.4, 2.0, params);
  CHECK_TRUE(w.saturated);
  DOUBLES_EQUAL(params.max_wheel_rad_s, std::max(std::abs(w.left_rad_s), std::abs(w.right_rad_s)), 1e-9);
  DOUBLES_EQUAL(free.right_rad_s / free.left_rad_s, w.right_rad_s / w.left_rad_s, 1e-9);
}

TEST(PolarController, TargetToTheLeftSpeedsUpTheRightWheel) {
  PolarController c(params);
  const WheelCommand w = c.update({0, 0, 0}, {1.0, 0.3, {}}, 0.02);
  CHECK(w.right_rad_s > w.left_rad_s);
  CHECK(w.left_rad_s > 0);
}

TEST(PolarController, TargetBehindTurnsOnTheSpotFirst) {
  PolarController c(params);
  const WheelCommand w = c.update({0, 0, 0}, {-1.0, 0.1, {}}, 0.02);
  DOUBLES_EQUAL(-w.left_rad_s, w.right_rad_s, 1e-9);
}

TEST(PolarController, TurnRateIsLimited) {
  params.max_wheel_accel_rad_s2 = 0.0;  // the turn-rate limit alone
  PolarController c(params);
  const WheelCommand w = c.update({0, 0, 0}, {0.0, 0.0, coopnav::kPi / 2}, 0.02);  // turn in place by 90°
  const double omega = params.wheel_radius_m * (w.right_rad_s - w.left_rad_s) / params.wheel_base_m;
  DOUBLES_EQUAL(params.max_turn_rate_rad_s, omega, 1e-9);  // kp alone would ask 3.1 rad/s
  CHECK_TRUE(w.saturated);
}

TEST(PolarController, NearTargetBehindIsReachedBackwards) {
  PolarController c(params);
  const WheelCommand w = c.update({0, 0, 0}, {-0.1, 0.0, {}}, 0.02);
  CHECK(w.left_rad_s < 0);
  DOUBLES_EQUAL(w.left_rad_s, w.right_rad_s, 1e-9);  // straight back, no turn
  Pose2D pose{0, 0, 0};
  for (int i = 0; i < 500 && !c.arrived(pose, {-0.1, 0.0, {}}, 1.0); ++i) {
    drive(pose, c.update(pose, {-0.1, 0.0, {}}, 0.02), params, 0.02);
  }
  DOUBLES_EQUAL(-0.1, pose.x_m, params.arrive_radius_m);
  DOUBLES_EQUAL(0.0, pose.yaw_rad, 0.01);  // it never turned round
}

TEST(PolarController, ReachesAPoseWithinTheWheelLimits) {
  PolarController c(params);
  Pose2D pose{0, 0, 0};
  const PolarTarget target{1.0, 0.8, coopnav::kPi / 2};
  double peak = 0;
  int steps = 0;
  while (!c.arrived(pose, target, 0.03) && steps < 3000) {
    const WheelCommand w = c.update(pose, target, 0.02);
    peak = std::max({peak, std::abs(w.left_rad_s), std::abs(w.right_rad_s)});
    drive(pose, w, params, 0.02);
    ++steps;
  }
  CHECK(steps < 3000);  // arrived within 60 s
  CHECK(peak <= params.max_wheel_rad_s + 1e-9);
  DOUBLES_EQUAL(1.0, pose.x_m, params.arrive_radius_m);
  DOUBLES_EQUAL(0.8, pose.y_m, params.arrive_radius_m);
}

TEST(PolarController, WheelAccelerationIsLimitedFromRest) {
  PolarController c(params);
  const WheelCommand first = c.update({0, 0, 0}, {1.0, 0.0, {}}, 0.02);
  const double max_step = params.max_wheel_accel_rad_s2 * 0.02;
  DOUBLES_EQUAL(max_step, first.left_rad_s, 1e-9);
  DOUBLES_EQUAL(max_step, first.right_rad_s, 1e-9);
  const WheelCommand second = c.update({0, 0, 0}, {1.0, 0.0, {}}, 0.02);
  DOUBLES_EQUAL(2 * max_step, second.left_rad_s, 1e-9);
}

TEST(PolarController, StopZeroesAtOnceAndTheRampStartsAgainFromRest) {
  PolarController c(params);
  for (int i = 0; i < 100; ++i) c.update({0, 0, 0}, {1.0, 0.0, {}}, 0.02);
  c.stop();
  const WheelCommand w = c.update({0, 0, 0}, {1.0, 0.0, {}}, 0.02);
  DOUBLES_EQUAL(params.max_wheel_accel_rad_s2 * 0.02, w.left_rad_s, 1e-9);
}

TEST(PolarController, APlannedStraightBackwardsIsDrivenBackwardsHoweverFar) {
  PolarController c(params);
  Pose2D pose{0, 0, 0};
  const PolarTarget target{-1.0, 0.0, {}, Drive::kBackward};  // far beyond reverse_max_m
  for (int i = 0; i < 1500 && std::abs(pose.x_m + 1.0) > params.arrive_radius_m; ++i) {
    const WheelCommand w = c.update(pose, target, 0.02);
    CHECK(w.left_rad_s <= 1e-12);
    drive(pose, w, params, 0.02);
  }
  DOUBLES_EQUAL(-1.0, pose.x_m, params.arrive_radius_m);
  DOUBLES_EQUAL(0.0, pose.yaw_rad, 0.01);
}

TEST(PolarController, APlannedStraightForwardsTurnsRatherThanReversing) {
  PolarController c(params);
  const WheelCommand w = c.update({0, 0, 0}, {-0.1, 0.0, {}, Drive::kForward}, 0.02);  // behind and near
  CHECK(w.right_rad_s > 0.0);
  CHECK(w.left_rad_s < 0.0);  // turning on the spot, not backing off
}
