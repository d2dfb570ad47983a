#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/humanoid_model.hpp"

using coopnav::Pose2D;
using coopnav::ir::HumanoidCommand;
using coopnav::sim::HumanoidModel;
using coopnav::sim::HumanoidParams;

namespace {

constexpr double kDt = 0.02;

HumanoidParams no_slip() {
  HumanoidParams p;
  p.yaw_drift_rad_per_m = 0;
  p.yaw_noise_rad_per_sqrt_m = 0;
  p.lateral_slip_ratio = 0;
  p.turn_rate_noise_ratio = 0;
  p.command_latency_s = 0;
  return p;
}

// Drives for `seconds` of simulated time from t = 0 after one command at t = 0.
void drive(HumanoidModel& h, HumanoidCommand c, double seconds) {
  h.command(c, 0.0);
  for (double t = 0; t < seconds - 1e-9; t += kDt) h.step(t, kDt);
}

}  // namespace

TEST_GROUP(HumanoidModel){};

TEST(HumanoidModel, StandsStillUntilCommanded) {
  HumanoidModel h(HumanoidParams{}, {1, 2, 0.5}, 7);
  for (int i = 0; i < 100; ++i) h.step(i * kDt, kDt);
  DOUBLES_EQUAL(1, h.pose().x_m, 0);
  DOUBLES_EQUAL(2, h.pose().y_m, 0);
}

TEST(HumanoidModel, WalksForwardAlongItsHeadingAtItsSpeed) {
  HumanoidModel h(no_slip(), {0, 0, coopnav::kPi / 2}, 1);
  drive(h, HumanoidCommand::kWalkForward, 10.0);
  DOUBLES_EQUAL(0.0, h.pose().x_m, 1e-9);
  DOUBLES_EQUAL(0.8, h.pose().y_m, 1e-9);
  DOUBLES_EQUAL(0.8, h.walked_m(), 1e-9);
}

TEST(HumanoidModel, TurnsLeftCounterClockwiseOnTheSpot) {
  HumanoidModel h(no_slip(), {0, 0, 0}, 1);
  drive(h, HumanoidCommand::kTurnLeft, 2.0);
  DOUBLES_EQUAL(0.7, h.pose().yaw_rad, 1e-9);
  DOUBLES_EQUAL(0.0, h.pose().x_m, 0);
}

TEST(HumanoidModel, ACommandTakesEffectOnlyAfterTheLatency) {
  HumanoidParams p = no_slip();
  p.command_latency_s = 0.2;
  HumanoidModel h(p, {0, 0, 0}, 1);
  h.command(HumanoidCommand::kWalkForward, 0.0);
  for (int i = 0; i < 9; ++i) h.step(i * kDt, kDt);  // up to t = 0.18
  CHECK(h.active_command() == HumanoidCommand::kStop);
  h.step(9 * kDt, kDt);  // reaches 0.2
  CHECK(h.active_command() == HumanoidCommand::kWalkForward);
}

TEST(HumanoidModel, StopHaltsIt) {
  HumanoidModel h(no_slip(), {0, 0, 0}, 1);
  drive(h, HumanoidCommand::kWalkForward, 1.0);
  const double x = h.pose().x_m;
  drive(h, HumanoidCommand::kStop, 1.0);
  DOUBLES_EQUAL(x, h.pose().x_m, 0);
}

// The reason the wheeled robot is needed (thesis §4.8): with the default foot
// slip, open loop, the humanoid ends at least 0.5 m off a 5 m straight line,
// for every seed.
TEST(HumanoidModel, DefaultFootSlipDriftsAtLeastHalfAMetreOverFiveMetres) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    HumanoidModel h(HumanoidParams{}, {0, 0, 0}, seed);
    h.command(HumanoidCommand::kWalkForward, 0.0);
    double t = 0;
    while (h.pose().x_m < 5.0 && t < 200) {
      h.step(t, kDt);
      t += kDt;
    }
    CHECK(std::abs(h.pose().y_m) >= 0.5);
  }
}

TEST(HumanoidModel, SameSeedSameTrajectory) {
  HumanoidModel a(HumanoidParams{}, {0, 0, 0}, 42), b(HumanoidParams{}, {0, 0, 0}, 42);
  drive(a, HumanoidCommand::kWalkForward, 20.0);
  drive(b, HumanoidCommand::kWalkForward, 20.0);
  DOUBLES_EQUAL(a.pose().x_m, b.pose().x_m, 0);
  DOUBLES_EQUAL(a.pose().y_m, b.pose().y_m, 0);
  DOUBLES_EQUAL(a.pose().yaw_rad, b.pose().yaw_rad, 0);
}
