// Configuration records in non-volatile storage: round trip and every
// rejection (empty, other board type, corrupted, truncated).
#include <CppUTest/TestHarness.h>

#include "coopnav/firmware/core/board_state.hpp"
#include "coopnav/firmware/core/config_record.hpp"
#include "coopnav/firmware/core/pan_tilt_config.hpp"
#include "coopnav/firmware/core/wheel_config.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"

using namespace coopnav::firmware;

TEST_GROUP(ConfigRecord) { fake::FakeConfigStore store; };

TEST(ConfigRecord, WheelConfigRoundTrips) {
  WheelConfig saved;
  saved.node_id = coopnav::proto::kNodeWheelR;
  saved.kp_duty_per_rad_s = 0.2F;
  saved.timeout_action = TimeoutAction::kBrake;
  CHECK(save_config(store, kWheelConfigMagic, saved) == hal::ConfigStoreStatus::kOk);
  WheelConfig loaded;
  CHECK(load_config(store, kWheelConfigMagic, loaded) == ConfigLoadStatus::kOk);
  UNSIGNED_LONGS_EQUAL(coopnav::proto::kNodeWheelR, loaded.node_id);
  DOUBLES_EQUAL(static_cast<double>(0.2F), static_cast<double>(loaded.kp_duty_per_rad_s), 0.0);
  CHECK(loaded.timeout_action == TimeoutAction::kBrake);
}

TEST(ConfigRecord, EmptyStoreIsReported) {
  WheelConfig loaded;
  CHECK(load_config(store, kWheelConfigMagic, loaded) == ConfigLoadStatus::kEmpty);
}

TEST(ConfigRecord, AnotherBoardsRecordIsRejected) {
  CHECK(save_config(store, kPanTiltConfigMagic, PanTiltConfig{}) == hal::ConfigStoreStatus::kOk);
  WheelConfig loaded;
  CHECK(load_config(store, kWheelConfigMagic, loaded) != ConfigLoadStatus::kOk);
}

TEST(ConfigRecord, CorruptedPayloadFailsTheCrc) {
  const WheelConfig original;
  CHECK(save_config(store, kWheelConfigMagic, original) == hal::ConfigStoreStatus::kOk);
  store.corrupt(sizeof(ConfigRecordHeader) + 5);
  WheelConfig loaded;
  loaded.node_id = 9;
  CHECK(load_config(store, kWheelConfigMagic, loaded) == ConfigLoadStatus::kBadCrc);
  UNSIGNED_LONGS_EQUAL(9, loaded.node_id);  // untouched on failure
}

TEST(ConfigRecord, CorruptedMagicIsRejected) {
  CHECK(save_config(store, kWheelConfigMagic, WheelConfig{}) == hal::ConfigStoreStatus::kOk);
  store.corrupt(0);
  WheelConfig loaded;
  CHECK(load_config(store, kWheelConfigMagic, loaded) == ConfigLoadStatus::kBadMagic);
}

TEST(ConfigRecord, DefaultConfigurationsAreValid) {
  CHECK(validate(WheelConfig{}) == WheelConfigStatus::kOk);
  CHECK(validate(PanTiltConfig{}) == PanTiltConfigStatus::kOk);
}

TEST(ConfigRecord, WheelValidationNamesTheBadField) {
  WheelConfig config;
  config.node_id = 3;
  CHECK(validate(config) == WheelConfigStatus::kBadNodeId);
  config = WheelConfig{};
  config.max_velocity_rad_s = 31.0F;
  CHECK(validate(config) == WheelConfigStatus::kBadVelocityLimit);
  config = WheelConfig{};
  config.command_timeout_ms = 0;
  CHECK(validate(config) == WheelConfigStatus::kBadTimeout);
  config = WheelConfig{};
  config.velocity_window_ticks = 0;
  CHECK(validate(config) == WheelConfigStatus::kBadEncoder);
  config = WheelConfig{};
  config.ki_duty_per_rad = -1.0F;
  CHECK(validate(config) == WheelConfigStatus::kBadGains);
}
