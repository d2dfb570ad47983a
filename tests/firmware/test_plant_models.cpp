// Plant models the POSIX port and the closed-loop tests rely on.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <numbers>

#include "coopnav/firmware/plant/dc_motor.hpp"
#include "coopnav/firmware/plant/quadrature_encoder.hpp"
#include "coopnav/firmware/plant/servo_model.hpp"

using namespace coopnav::firmware;

TEST_GROUP(PlantModels){};

TEST(PlantModels, MotorReachesGainTimesVoltageMinusFriction) {
  plant::DcMotor motor;
  for (int i = 0; i < 2000; ++i) motor.step(0.5, hal::MotorMode::kDrive, 0.001);
  const auto& p = motor.params();
  const double expected = motor.gain_rad_s_per_v() * (0.5 * p.supply_voltage_v - p.friction_v);
  DOUBLES_EQUAL(expected, motor.velocity_rad_s(), 1e-6);
}

TEST(PlantModels, MotorIsAtSixtyThreePercentAfterOneTimeConstant) {
  plant::DcMotor motor;
  const double tau = motor.params().time_constant_s;
  for (int i = 0; i < 5000; ++i) motor.step(1.0, hal::MotorMode::kDrive, 0.00001);  // 50 ms
  const auto& p = motor.params();
  const double final_speed = motor.gain_rad_s_per_v() * (p.supply_voltage_v - p.friction_v);
  DOUBLES_EQUAL((1.0 - std::exp(-0.05 / tau)) * final_speed, motor.velocity_rad_s(), 1e-3);
}

TEST(PlantModels, MotorDoesNotStartBelowTheFrictionVoltage) {
  plant::DcMotor motor;
  const double duty = 0.9 * motor.params().friction_v / motor.params().supply_voltage_v;
  for (int i = 0; i < 100; ++i) motor.step(duty, hal::MotorMode::kDrive, 0.001);
  DOUBLES_EQUAL(0.0, motor.velocity_rad_s(), 0.0);
}

TEST(PlantModels, BrakeStopsFasterThanCoast) {
  plant::DcMotor braked;
  plant::DcMotor coasting;
  braked.set_velocity(10.0);
  coasting.set_velocity(10.0);
  for (int i = 0; i < 50; ++i) {
    braked.step(0.0, hal::MotorMode::kBrake, 0.001);
    coasting.step(0.0, hal::MotorMode::kCoast, 0.001);
  }
  CHECK(braked.velocity_rad_s() < coasting.velocity_rad_s());
  CHECK(braked.velocity_rad_s() >= 0.0);
}

TEST(PlantModels, EncoderCountsPerRevolutionAndWraps) {
  plant::QuadratureEncoder encoder(plant::QuadratureEncoderParams{2048.0, 0.0, 1});
  LONGLONGS_EQUAL(2048, encoder.true_counts(2.0 * std::numbers::pi + 1e-9));
  // 40 revolutions = 81920 counts = 16384 modulo 65536
  UNSIGNED_LONGS_EQUAL(16384, encoder.read(40.0 * 2.0 * std::numbers::pi + 1e-9));
  UNSIGNED_LONGS_EQUAL(65536 - 2048, encoder.read(-2.0 * std::numbers::pi + 1e-9));
}

TEST(PlantModels, EncoderNoiseHasTheConfiguredSpread) {
  plant::QuadratureEncoder encoder(plant::QuadratureEncoderParams{2048.0, 2.0, 7});
  double sum_sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const auto raw = static_cast<std::int16_t>(encoder.read(1.0));
    const double error = static_cast<double>(raw) - static_cast<double>(encoder.true_counts(1.0));
    sum_sq += error * error;
  }
  // Rounded N(0, 2²): variance 4 + 1/12.
  DOUBLES_EQUAL(std::sqrt(4.0 + 1.0 / 12.0), std::sqrt(sum_sq / n), 0.1);
}

TEST(PlantModels, ServoTurnsAtItsMaximumSpeed) {
  plant::ServoModel servo;
  servo.set_pulse_ns(2'000'000);  // +π/2
  for (int i = 0; i < 100; ++i) servo.step(0.001);
  DOUBLES_EQUAL(0.5, servo.angle_rad(), 1e-9);  // 5 rad/s · 0.1 s
  for (int i = 0; i < 1000; ++i) servo.step(0.001);
  DOUBLES_EQUAL(std::numbers::pi / 2.0, servo.angle_rad(), 1e-6);
}

TEST(PlantModels, DisabledServoStaysWhereItIs) {
  plant::ServoModel servo;
  servo.set_pulse_ns(1'800'000);
  for (int i = 0; i < 50; ++i) servo.step(0.001);
  const double angle = servo.angle_rad();
  servo.disable();
  servo.set_pulse_ns(1'800'000);
  servo.disable();
  for (int i = 0; i < 50; ++i) servo.step(0.001);
  DOUBLES_EQUAL(angle, servo.angle_rad(), 0.0);
}
