#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/telemetry/path_figures.hpp"

using coopnav::deg_to_rad;
using coopnav::Pose2D;
using coopnav::telemetry::PathFigureMeter;

namespace {
constexpr std::int64_t kCycleNs = 20'000'000;
}

TEST_GROUP(PathFigures) { PathFigureMeter meter; };

TEST(PathFigures, RotationIsTheSumOfAbsoluteTurnsTheShortWayAcrossPlusMinus180) {
  // 170° → −170° is 20° to the left, then back: 40° in all, not 680°.
  meter.add(0, {0, 0, deg_to_rad(170)}, false, false);
  meter.add(kCycleNs, {0, 0, deg_to_rad(-170)}, false, false);
  meter.add(2 * kCycleNs, {0, 0, deg_to_rad(170)}, false, false);
  DOUBLES_EQUAL(40.0, meter.figures().robot_rotation_total_deg, 1e-9);
}

TEST(PathFigures, DistanceCountsBackwardsDrivingApart) {
  meter.add(0, {0, 0, 0}, false, false);
  meter.add(kCycleNs, {0.5, 0, 0}, false, false);      // forwards
  meter.add(2 * kCycleNs, {0.2, 0, 0}, false, false);  // backwards, still facing +x
  DOUBLES_EQUAL(0.8, meter.figures().robot_distance_m, 1e-12);
  DOUBLES_EQUAL(0.3, meter.figures().robot_reversing_distance_m, 1e-12);
}

TEST(PathFigures, ManoeuvreAndWaitTimesAddUpTheirCycles) {
  meter.add(0, {0, 0, 0}, false, false);
  meter.add(kCycleNs, {0, 0, 0}, true, false);
  meter.add(2 * kCycleNs, {0, 0, 0}, true, true);
  meter.add(3 * kCycleNs, {0, 0, 0}, false, false);
  DOUBLES_EQUAL(0.04, meter.figures().manoeuvre_time_s, 1e-12);
  DOUBLES_EQUAL(0.02, meter.figures().humanoid_wait_time_s, 1e-12);
}

TEST(PathFigures, ANonFinitePoseIsSkipped) {
  meter.add(0, {0, 0, 0}, false, false);
  meter.add(kCycleNs, {NAN, 0, 0}, false, false);
  meter.add(2 * kCycleNs, {1, 0, 0}, false, false);
  DOUBLES_EQUAL(1.0, meter.figures().robot_distance_m, 1e-12);
}
