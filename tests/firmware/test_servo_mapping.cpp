// Servo calibration: linear map through two points, limits, 1.0–2.0 ms range.
#include <CppUTest/TestHarness.h>

#include <limits>

#include "coopnav/firmware/core/servo_mapping.hpp"

using namespace coopnav::firmware;

TEST_GROUP(ServoMapping) {
  ServoCalibration calibration;
  void setup() override {
    calibration.angle_a_rad = -1.0F;
    calibration.pulse_a_ns = 1'100'000.0F;
    calibration.angle_b_rad = 1.0F;
    calibration.pulse_b_ns = 1'900'000.0F;
    calibration.min_angle_rad = -1.2F;
    calibration.max_angle_rad = 0.8F;
    calibration.park_angle_rad = 0.0F;
  }
};

TEST(ServoMapping, CalibrationPointsMapToTheirPulses) {
  CHECK(validate(calibration) == ServoCalibrationStatus::kOk);
  UNSIGNED_LONGS_EQUAL(1'100'000, angle_to_pulse_ns(calibration, -1.0F));
  UNSIGNED_LONGS_EQUAL(1'500'000, angle_to_pulse_ns(calibration, 0.0F));
}

TEST(ServoMapping, MapIsLinearBetweenThePoints) {
  // 400 µs per rad: 0.5 rad → 1.5 ms + 0.2 ms.
  UNSIGNED_LONGS_EQUAL(1'700'000, angle_to_pulse_ns(calibration, 0.5F));
}

TEST(ServoMapping, AnglesBeyondTheLimitsAreClamped) {
  DOUBLES_EQUAL(0.8, static_cast<double>(clamp_angle(calibration, 1.5F)), 1e-7);
  DOUBLES_EQUAL(-1.2, static_cast<double>(clamp_angle(calibration, -3.0F)), 1e-7);
  UNSIGNED_LONGS_EQUAL(angle_to_pulse_ns(calibration, 0.8F), angle_to_pulse_ns(calibration, 1.5F));
}

TEST(ServoMapping, NanGoesToTheParkAngle) {
  UNSIGNED_LONGS_EQUAL(1'500'000, angle_to_pulse_ns(calibration, std::numeric_limits<float>::quiet_NaN()));
}

TEST(ServoMapping, InvertedServoIsSupported) {
  calibration.pulse_a_ns = 1'900'000.0F;
  calibration.pulse_b_ns = 1'100'000.0F;
  CHECK(validate(calibration) == ServoCalibrationStatus::kOk);
  UNSIGNED_LONGS_EQUAL(1'300'000, angle_to_pulse_ns(calibration, 0.5F));
}

TEST(ServoMapping, LimitsThatNeedPulsesOutsideOneToTwoMsAreRejected) {
  calibration.min_angle_rad = -1.6F;  // pulse(-1.6) = 0.86 ms
  CHECK(validate(calibration) == ServoCalibrationStatus::kPulseOutOfRange);
}

TEST(ServoMapping, DegenerateAndEmptyCalibrationsAreRejected) {
  ServoCalibration bad = calibration;
  bad.angle_b_rad = bad.angle_a_rad;
  CHECK(validate(bad) == ServoCalibrationStatus::kDegenerate);
  bad = calibration;
  bad.max_angle_rad = bad.min_angle_rad;
  CHECK(validate(bad) == ServoCalibrationStatus::kEmptyLimits);
  bad = calibration;
  bad.max_slew_rad_s = 0.0F;
  CHECK(validate(bad) == ServoCalibrationStatus::kBadSlew);
  bad = calibration;
  bad.park_angle_rad = 1.0F;
  CHECK(validate(bad) == ServoCalibrationStatus::kParkOutsideLimits);
  bad = calibration;
  bad.pulse_a_ns = std::numeric_limits<float>::infinity();
  CHECK(validate(bad) == ServoCalibrationStatus::kNonFinite);
}
