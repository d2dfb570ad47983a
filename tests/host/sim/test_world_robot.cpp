// World simulator: the true robot's slip model is a random walk per metre,
// independent of the tick length.
#include <cmath>

#include <CppUTest/TestHarness.h>

#include "coopnav/sim/world_robot.hpp"

namespace sim = coopnav::sim;

namespace {

// Sample variance of the yaw after driving `distance_m` straight in steps of `step_m`, over `runs` seeds.
double yaw_variance(const coopnav::sim::OdometrySpec& odo, double step_m, double distance_m, int runs) {
  double sum = 0.0, sum_sq = 0.0;
  const int steps = static_cast<int>(std::lround(distance_m / step_m));
  for (int seed = 1; seed <= runs; ++seed) {
    sim::TrueDiffDrive robot(odo, 0.03, {0.0, 0.0, 0.0}, static_cast<std::uint32_t>(seed));
    const double wheel_rad = step_m / odo.wheel_radius_m;
    for (int i = 0; i < steps; ++i) robot.advance({wheel_rad, wheel_rad});
    sum += robot.pose().yaw_rad;
    sum_sq += robot.pose().yaw_rad * robot.pose().yaw_rad;
  }
  const double mean = sum / runs;
  return sum_sq / runs - mean * mean;
}

}  // namespace

TEST_GROUP(WorldRobot){};

TEST(WorldRobot, SlipIsARandomWalkPerMetreWhateverTheTick) {
  sim::OdometrySpec odo;
  odo.slip_sigma = 0.05;
  // Each wheel's travel error over D: variance slip² · step_m · D; yaw = (e_R − e_L) / b.
  const double expected = 2.0 * 0.05 * 0.05 * 0.03 * 1.0 / (0.25 * 0.25);
  const double fine = yaw_variance(odo, 0.001, 1.0, 400);   // 1 mm per tick (~1 ms at 1 m/s)
  const double coarse = yaw_variance(odo, 0.03, 1.0, 400);  // one scenario iteration per step
  DOUBLES_EQUAL(expected, fine, 0.2 * expected);
  DOUBLES_EQUAL(expected, coarse, 0.2 * expected);
}

TEST(WorldRobot, WithoutSlipTheMotionIsExactAndSeedFree) {
  sim::OdometrySpec odo;
  odo.wheel_radius_right_error = 0.01;
  sim::TrueDiffDrive a(odo, 0.03, {1.0, 2.0, 0.5}, 1), b(odo, 0.03, {1.0, 2.0, 0.5}, 2);
  for (int i = 0; i < 1000; ++i) {
    a.advance({0.01, 0.008});
    b.advance({0.01, 0.008});
  }
  DOUBLES_EQUAL(a.pose().x_m, b.pose().x_m, 0.0);
  DOUBLES_EQUAL(a.pose().yaw_rad, b.pose().yaw_rad, 0.0);
  // Eq. 3.9 summed: yaw change (r_R Σθ_R − r_L Σθ_L) / b.
  DOUBLES_EQUAL(0.5 + (0.0303 * 10.0 - 0.03 * 8.0) / 0.25, a.pose().yaw_rad, 1e-9);
  DOUBLES_EQUAL((0.0303 * 10.0 + 0.03 * 8.0) / 2.0, a.travelled_m(), 1e-9);
}
