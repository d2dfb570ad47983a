// loop::OdometryHistory and transport_line: the robot's motion since a frame's
// exposure from the last cycles' wheel increments, and a floor line carried
// from the robot frame at the exposure into the current one.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "allocation_counter.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/loop/odometry_history.hpp"

using namespace coopnav;
using namespace coopnav::loop;

namespace {

constexpr double kR = 0.03, kB = 0.25;
constexpr std::int64_t kPeriodNs = 20'000'000;

estimation::WheelIncrement forward(double metres) { return {metres / kR, metres / kR}; }
estimation::WheelIncrement spin(double rad) { return {rad * kB / (2 * kR), -rad * kB / (2 * kR)}; }

}  // namespace

TEST_GROUP(OdometryHistory){};

TEST(OdometryHistory, MotionSinceAStampIsWhatTheWheelsDidAfterIt) {
  OdometryHistory h({kR, kR, kB});
  Pose2D m;
  CHECK_FALSE(h.motion_since(0, m));                                   // nothing yet
  for (int k = 0; k <= 10; ++k) h.add(k * kPeriodNs, forward(0.002));  // 2 mm per cycle, 11 cycles
  CHECK_TRUE(h.motion_since(7 * kPeriodNs, m));                        // three cycles ago
  DOUBLES_EQUAL(0.006, m.x_m, 1e-12);
  DOUBLES_EQUAL(0.0, m.y_m, 1e-12);
  CHECK_TRUE(h.motion_since(7 * kPeriodNs + kPeriodNs / 2, m));  // interpolated between two cycles
  DOUBLES_EQUAL(0.005, m.x_m, 1e-12);
  CHECK_TRUE(h.motion_since(11 * kPeriodNs, m));  // after the newest: no motion
  DOUBLES_EQUAL(0.0, m.x_m, 0.0);
  // A 90-degree turn on the spot, then 10 cm forward: seen from before the
  // turn, the robot is 10 cm to the left, facing +90 degrees.
  OdometryHistory t({kR, kR, kB});
  t.add(0, {});
  t.add(kPeriodNs, spin(kPi / 2));
  t.add(2 * kPeriodNs, forward(0.1));
  CHECK_TRUE(t.motion_since(0, m));
  DOUBLES_EQUAL(0.0, m.x_m, 1e-9);
  DOUBLES_EQUAL(0.1, m.y_m, 1e-9);
  DOUBLES_EQUAL(kPi / 2, m.yaw_rad, 1e-9);
}

TEST(OdometryHistory, AStampOlderThanTheHistoryIsRefused) {
  OdometryHistory h({kR, kR, kB});
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(kOdometryHistoryLength) + 10; ++k) {
    h.add(k * kPeriodNs, forward(0.001));
  }
  Pose2D m;
  CHECK_FALSE(h.motion_since(5 * kPeriodNs, m));  // overwritten
  CHECK_TRUE(h.motion_since(20 * kPeriodNs, m));
  DOUBLES_EQUAL(0.001 * (static_cast<double>(kOdometryHistoryLength) + 9 - 20), m.x_m, 1e-12);
}

TEST(OdometryHistory, TransportLineMovesTheLineIntoTheCurrentRobotFrame) {
  Eigen::Matrix2d Q;
  Q << 4e-6, 1e-7, 1e-7, 1e-4;
  // Zero motion: unchanged, bit for bit.
  Eigen::Matrix2d q = Q;
  const estimation::Line2D same = transport_line({0.7, 0.3}, {}, q);
  DOUBLES_EQUAL(0.7, same.rho_m, 0.0);
  DOUBLES_EQUAL(0.3, same.alpha_rad, 0.0);
  CHECK(q == Q);
  // The line x = 1 after driving 0.2 m forward: x = 0.8.
  const estimation::Line2D ahead = transport_line({1.0, 0.0}, {0.2, 0.0, 0.0}, q);
  DOUBLES_EQUAL(0.8, ahead.rho_m, 1e-12);
  DOUBLES_EQUAL(0.0, ahead.alpha_rad, 1e-12);
  // After turning 90 degrees left on the spot the line x = 1 is y = -1 (alpha -90 degrees).
  const estimation::Line2D turned = transport_line({1.0, 0.0}, {0.0, 0.0, kPi / 2}, q);
  DOUBLES_EQUAL(1.0, turned.rho_m, 1e-12);
  DOUBLES_EQUAL(-kPi / 2, turned.alpha_rad, 1e-12);
  // Driving past it (1.5 m): the line is behind, 0.5 m, facing back.
  const estimation::Line2D behind = transport_line({1.0, 0.0}, {1.5, 0.0, 0.0}, q);
  DOUBLES_EQUAL(0.5, behind.rho_m, 1e-12);
  DOUBLES_EQUAL(kPi, std::abs(behind.alpha_rad), 1e-12);
  // The covariance follows the map's Jacobian (finite differences in alpha).
  const Pose2D sideways{0.05, 0.2, 0.1};
  q = Q;
  const estimation::Line2D z = transport_line({0.9, 0.4}, sideways, q);
  Eigen::Matrix2d dummy = Q;
  const double h = 1e-6;
  const estimation::Line2D zp = transport_line({0.9, 0.4 + h}, sideways, dummy);
  const double drho_dalpha = (zp.rho_m - z.rho_m) / h;
  const double var_rho = Q(0, 0) + 2 * drho_dalpha * Q(0, 1) + drho_dalpha * drho_dalpha * Q(1, 1);
  DOUBLES_EQUAL(var_rho, q(0, 0), 1e-9);
  DOUBLES_EQUAL(Q(1, 1), q(1, 1), 1e-15);
}

TEST(OdometryHistory, AddAndMotionSinceDoNotAllocate) {
  OdometryHistory h({kR, kR, kB});
  Pose2D m;
  coopnav::test::CountAllocations count;
  for (int k = 0; k < 200; ++k) {
    h.add(k * kPeriodNs, forward(0.001));
    h.motion_since((k - 3) * kPeriodNs, m);
  }
  LONGS_EQUAL(0, count.stop().total());
}
