// Closed loop: the real wheel board core against the DC-motor plant model.
// Step response settling, anti-windup after a long saturation, setpoint
// acceleration limit.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "board_test_support.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "coopnav/firmware/fake/fake_can_port.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"
#include "coopnav/firmware/plant/plant_hal.hpp"

using namespace coopnav::firmware;
namespace t = coopnav::firmware::test;

namespace {

constexpr double kPeriodS = 0.001;
constexpr double kSettleBand = 0.02;  // ±2 % of the step
// Velocity estimator window (8 ticks: delay 4 ms) plus the one-tick compute delay.
constexpr double kMeasurementDelayS = 8 * kPeriodS / 2 + kPeriodS;

// PI gains by pole-zero cancellation for a first-order plant K/(τs+1):
// Ki/Kp = 1/τ cancels the plant pole and leaves a closed loop of time
// constant τc = τ / (K·Kp).
struct Design {
  double tau_c_s;
  float kp;
  float ki;
};

Design design_for(const plant::DcMotor& motor, double tau_c_s) {
  const double tau = motor.params().time_constant_s;
  const double kp = tau / (motor.gain_rad_s_per_duty() * tau_c_s);
  return Design{tau_c_s, static_cast<float>(kp), static_cast<float>(kp / tau)};
}

struct ClosedLoop {
  plant::WheelPlant wheel{plant::DcMotorParams{}, plant::QuadratureEncoderParams{}};
  fake::FakeCanPort can;
  fake::FakeWatchdog watchdog;
  WheelBoard board{WheelBoardHal{can, wheel, wheel, watchdog}};
  int tick_count = 0;

  void configure(const Design& design, float max_accel_rad_s2 = 1e5F) {
    WheelConfig config;
    config.node_id = coopnav::proto::kNodeWheelL;
    config.kp_duty_per_rad_s = design.kp;
    config.ki_duty_per_rad = design.ki;
    config.max_accel_rad_s2 = max_accel_rad_s2;
    CHECK(board.configure(config, false) == WheelConfigStatus::kOk);
  }
  // One millisecond: the host's 100 Hz command stream, the board tick, the physics.
  void step(float command_rad_s) {
    if (tick_count % 10 == 0) can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, command_rad_s));
    board.tick();
    wheel.step(kPeriodS);
    ++tick_count;
    t::drain_sent(can);
  }
  double velocity() const { return wheel.motor().velocity_rad_s(); }
};

struct StepResult {
  double settling_time_s;  // last time the speed was outside the band
  double peak_rad_s;
};

// Runs `duration_s` at `target` and reports when the true wheel speed
// entered ±2 % of the step for good, and the peak speed.
StepResult run_step(ClosedLoop& loop, float target, double start_rad_s, double duration_s) {
  const double band = kSettleBand * std::fabs(static_cast<double>(target) - start_rad_s);
  StepResult result{0.0, loop.velocity()};
  const int steps = static_cast<int>(duration_s / kPeriodS);
  for (int i = 1; i <= steps; ++i) {
    loop.step(target);
    const double v = loop.velocity();
    if (std::fabs(v - static_cast<double>(target)) > band) result.settling_time_s = i * kPeriodS;
    if (std::fabs(v) > std::fabs(result.peak_rad_s)) result.peak_rad_s = v;
  }
  return result;
}

}  // namespace

TEST_GROUP(WheelControl) { ClosedLoop loop; };

TEST(WheelControl, StepResponseSettlesWithinTheBoundFromThePlantTimeConstant) {
  // PI by pole-zero cancellation for τc = τ/2.5. The Coulomb friction is a
  // load disturbance the integral rejects on the plant's own time scale, so
  // the bound is the open-loop plant's 2 % settling time 4·τ plus four
  // measurement delays (velocity window N·T/2 and one tick): the loop must be
  // at least as fast as the bare plant while removing the friction error.
  const double tau = loop.wheel.motor().params().time_constant_s;
  const Design design = design_for(loop.wheel.motor(), tau / 2.5);
  loop.configure(design);
  const double bound_s = 4 * tau + 4 * kMeasurementDelayS;
  const StepResult result = run_step(loop, 10.0F, 0.0, 1.0);
  CHECK_TEXT(result.settling_time_s <= bound_s,
             StringFromFormat("settled after %.3f s, bound %.3f s", result.settling_time_s, bound_s).asCharString());
  // Overshoot stays small (the cancelled design is nearly first order).
  CHECK(result.peak_rad_s < 10.0 * 1.05);
}

TEST(WheelControl, SteadyStateErrorIsZeroDespiteFriction) {
  loop.configure(design_for(loop.wheel.motor(), 0.02));
  run_step(loop, 5.0F, 0.0, 1.0);
  DOUBLES_EQUAL(5.0, loop.velocity(), 0.05);
}

TEST(WheelControl, RecoversWithoutOvershootAfterALongSaturation) {
  loop.configure(design_for(loop.wheel.motor(), 0.02));
  // 3 s asking for 30 rad/s from a wheel that does 21 at full duty: saturated.
  run_step(loop, 30.0F, 0.0, 3.0);
  CHECK(loop.board.loop().pi().saturated());
  const double saturated_speed = loop.velocity();
  // Then 10 rad/s: the drop must settle as fast as a fresh step of that size,
  // without undershoot beyond the band (no wound-up integral to unwind).
  const StepResult result = run_step(loop, 10.0F, saturated_speed, 1.0);
  const double bound_s = 4 * loop.wheel.motor().params().time_constant_s + 4 * kMeasurementDelayS;
  CHECK_TEXT(result.settling_time_s <= bound_s,
             StringFromFormat("recovered after %.3f s, bound %.3f s", result.settling_time_s, bound_s).asCharString());
  double minimum = loop.velocity();
  for (int i = 0; i < 300; ++i) {
    loop.step(10.0F);
    if (loop.velocity() < minimum) minimum = loop.velocity();
  }
  CHECK(minimum > 10.0 * (1.0 - kSettleBand));
}

TEST(WheelControl, SetpointRisesAtTheAccelerationLimit) {
  loop.configure(design_for(loop.wheel.motor(), 0.02), 50.0F);
  for (int i = 0; i < 101; ++i) loop.step(20.0F);  // first tick leaves IDLE
  // 100 ticks at 50 rad/s² · 1 ms = 5 rad/s.
  DOUBLES_EQUAL(5.0, static_cast<double>(loop.board.setpoint_rad_s()), 0.06);
}

TEST(WheelControl, TimeoutStopsTheWheel) {
  loop.configure(design_for(loop.wheel.motor(), 0.02), 200.0F);
  run_step(loop, 8.0F, 0.0, 0.5);
  // Commands stop: 100 ms watchdog, then a 200 rad/s² ramp to 0 (40 ms) and settling.
  for (int i = 0; i < 400; ++i) {
    loop.board.tick();
    loop.wheel.step(kPeriodS);
  }
  CHECK(loop.board.state() == BoardState::kTimeout);
  DOUBLES_EQUAL(0.0, loop.velocity(), 0.2);
}
