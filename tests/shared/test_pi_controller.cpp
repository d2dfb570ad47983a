// PI controller: gains, saturation, clamping anti-windup, configuration checks.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <limits>

#include "coopnav/shared/pi_controller.hpp"

namespace {

coopnav::PiConfig gains(float kp, float ki_per_s) {
  coopnav::PiConfig config;
  config.kp = kp;
  config.ki_per_s = ki_per_s;
  config.output_min = -1.0F;
  config.output_max = 1.0F;
  config.period_s = 0.001F;
  return config;
}

// Holds a large error for `steps` periods, as a stalled or overloaded motor would.
void windUpIntegrator(coopnav::PiController& pi, int steps) {
  for (int i = 0; i < steps; ++i) pi.update(100.0F, 0.0F);
}

}  // namespace

TEST_GROUP(PiController) { coopnav::PiController pi; };

TEST(PiController, ProportionalOnlyOutputIsKpTimesError) {
  CHECK(pi.configure(gains(0.5F, 0.0F)) == coopnav::PiConfigStatus::kOk);
  DOUBLES_EQUAL(0.3, static_cast<double>(pi.update(1.0F, 0.4F)), 1e-6);
  CHECK_FALSE(pi.saturated());
}

TEST(PiController, IntegralGrowsByKiTimesErrorTimesPeriod) {
  CHECK(pi.configure(gains(0.0F, 10.0F)) == coopnav::PiConfigStatus::kOk);
  for (int i = 0; i < 20; ++i) pi.update(1.0F, 0.0F);
  // 20 periods · 1 ms · 10 /s · error 1 = 0.2
  DOUBLES_EQUAL(0.2, static_cast<double>(pi.integral()), 1e-5);
  DOUBLES_EQUAL(0.2, static_cast<double>(pi.output()), 1e-5);
}

TEST(PiController, OutputIsClampedToItsLimits) {
  CHECK(pi.configure(gains(10.0F, 0.0F)) == coopnav::PiConfigStatus::kOk);
  DOUBLES_EQUAL(1.0, static_cast<double>(pi.update(5.0F, 0.0F)), 0.0);
  CHECK(pi.saturated());
  DOUBLES_EQUAL(-1.0, static_cast<double>(pi.update(-5.0F, 0.0F)), 0.0);
  CHECK(pi.saturated());
}

TEST(PiController, IntegralDoesNotWindUpDuringLongSaturation) {
  CHECK(pi.configure(gains(0.1F, 50.0F)) == coopnav::PiConfigStatus::kOk);
  windUpIntegrator(pi, 100000);  // 100 s at the limit
  CHECK(pi.integral() <= 1.0F);
  // Without clamping the integral would be 50 · 100 · 100 = 5e5.
}

TEST(PiController, LeavesSaturationAsSoonAsTheErrorReverses) {
  CHECK(pi.configure(gains(0.1F, 50.0F)) == coopnav::PiConfigStatus::kOk);
  windUpIntegrator(pi, 10000);
  // Setpoint now below the measurement: the output must come off the upper
  // limit within a few periods, not after unwinding a huge integral.
  int periods = 0;
  while (pi.update(0.0F, 1.0F) >= 1.0F && periods < 1000) ++periods;
  CHECK(periods < 5);
}

TEST(PiController, NonFiniteErrorGivesZeroAndKeepsIntegral) {
  CHECK(pi.configure(gains(0.1F, 10.0F)) == coopnav::PiConfigStatus::kOk);
  pi.update(1.0F, 0.0F);
  const float integral = pi.integral();
  DOUBLES_EQUAL(0.0, static_cast<double>(pi.update(std::numeric_limits<float>::quiet_NaN(), 0.0F)), 0.0);
  DOUBLES_EQUAL(static_cast<double>(integral), static_cast<double>(pi.integral()), 0.0);
}

TEST(PiController, ResetClearsIntegralAndOutput) {
  CHECK(pi.configure(gains(0.1F, 10.0F)) == coopnav::PiConfigStatus::kOk);
  windUpIntegrator(pi, 100);
  pi.reset();
  DOUBLES_EQUAL(0.0, static_cast<double>(pi.integral()), 0.0);
  DOUBLES_EQUAL(0.0, static_cast<double>(pi.output()), 0.0);
}

TEST(PiController, RejectsInvalidConfigurationAndKeepsThePreviousOne) {
  CHECK(pi.configure(gains(0.5F, 1.0F)) == coopnav::PiConfigStatus::kOk);
  coopnav::PiConfig bad = gains(-1.0F, 1.0F);
  CHECK(pi.configure(bad) == coopnav::PiConfigStatus::kNegativeGain);
  bad = gains(0.5F, std::numeric_limits<float>::infinity());
  CHECK(pi.configure(bad) == coopnav::PiConfigStatus::kNonFinite);
  bad = gains(0.5F, 1.0F);
  bad.output_min = 1.0F;
  CHECK(pi.configure(bad) == coopnav::PiConfigStatus::kEmptyOutputRange);
  bad = gains(0.5F, 1.0F);
  bad.period_s = 0.0F;
  CHECK(pi.configure(bad) == coopnav::PiConfigStatus::kBadPeriod);
  DOUBLES_EQUAL(0.5, static_cast<double>(pi.config().kp), 0.0);
}
