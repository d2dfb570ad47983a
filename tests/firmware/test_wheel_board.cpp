// Wheel board core: states, command watchdog at the tick boundary, emergency
// stop latch, latched faults, telemetry cadence. Driven through the fake HAL.
#include <CppUTest/TestHarness.h>

#include "board_test_support.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "coopnav/firmware/fake/fake_can_port.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"

using namespace coopnav::firmware;
using coopnav::proto::NodeMaskBits;
namespace t = coopnav::firmware::test;

TEST_GROUP(WheelBoard) {
  fake::FakeCanPort can;
  fake::FakeMotorDriver motor;
  fake::FakeEncoderCounter encoder;
  fake::FakeWatchdog watchdog;
  WheelBoard board{WheelBoardHal{can, motor, encoder, watchdog}};
  WheelConfig config;

  void setup() override {
    config.node_id = coopnav::proto::kNodeWheelL;
    config.command_timeout_ms = 100;
    CHECK(board.configure(config, false) == WheelConfigStatus::kOk);
    t::drain_sent(can);
  }
  void ticks(int n) {
    for (int i = 0; i < n; ++i) board.tick();
  }
  // A command arrives before the next tick, which processes it.
  void command(float velocity_rad_s) {
    can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, velocity_rad_s));
    board.tick();
  }
};

TEST(WheelBoard, StartsIdleWithTheMotorOff) {
  ticks(5);
  CHECK(board.state() == BoardState::kIdle);
  CHECK(motor.mode() == hal::MotorMode::kCoast);
}

TEST(WheelBoard, SetsFiltersForTheHostToBoardRanges) {
  UNSIGNED_LONGS_EQUAL(kRxFilterCount, can.filter_count());
  coopnav::CanFrame telemetry;  // another board's odometry: outside the filters
  telemetry.id = 0x182;
  telemetry.dlc = 8;
  CHECK_FALSE(can.inject(telemetry));
  CHECK(can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, 0.0F)));
}

TEST(WheelBoard, ValidCommandStartsDriving) {
  command(5.0F);
  CHECK(board.state() == BoardState::kRunning);
  CHECK(motor.mode() == hal::MotorMode::kDrive);
  CHECK(motor.applied_duty() > 0.0F);
}

TEST(WheelBoard, WatchdogExpiresExactlyAtTheTimeoutTick) {
  command(5.0F);  // processed at tick k
  ticks(99);      // k + 99
  CHECK(board.state() == BoardState::kRunning);
  ticks(1);  // k + 100 = k + timeout
  CHECK(board.state() == BoardState::kTimeout);
}

TEST(WheelBoard, CommandJustBeforeTheTimeoutKeepsRunning) {
  command(5.0F);
  ticks(98);
  command(5.0F);  // tick k + 99 feeds the watchdog
  ticks(99);
  CHECK(board.state() == BoardState::kRunning);
  ticks(1);
  CHECK(board.state() == BoardState::kTimeout);
}

TEST(WheelBoard, TimeoutIsReportedInTheSameTick) {
  command(5.0F);
  ticks(99);
  t::drain_sent(can);
  ticks(1);
  const t::SentFrames sent = t::drain_sent(can);
  CHECK(sent.odometry >= 1);
  CHECK(sent.last_odometry.state == BoardState::kTimeout);
}

TEST(WheelBoard, TimeoutRampsTheSetpointToZero) {
  config.max_accel_rad_s2 = 100.0F;
  board.configure(config, false);
  command(5.0F);
  ticks(200);  // the ramp reached 5 rad/s in 50 ms, then the watchdog expired at 100 ms
  CHECK(board.state() == BoardState::kTimeout);
  // 100 ms after the timeout the ramp has taken 100 rad/s² · 0.1 s = 10 rad/s off: at 0.
  DOUBLES_EQUAL(0.0, static_cast<double>(board.setpoint_rad_s()), 1e-6);
}

TEST(WheelBoard, TimeoutBrakesWhenConfiguredTo) {
  config.timeout_action = TimeoutAction::kBrake;
  board.configure(config, false);
  command(5.0F);
  ticks(99);
  t::drain_sent(can);
  ticks(1);
  CHECK(board.state() == BoardState::kTimeout);
  CHECK(motor.mode() == hal::MotorMode::kBrake);
  // The TIMEOUT report of that tick already carries the zero duty.
  const t::SentFrames sent = t::drain_sent(can);
  CHECK(sent.last_odometry.state == BoardState::kTimeout);
  DOUBLES_EQUAL(0.0, static_cast<double>(sent.last_odometry.pwm_duty), 0.0);
}

TEST(WheelBoard, ResumingAfterABrakeStartsTheRampAtTheMeasuredSpeed) {
  config.timeout_action = TimeoutAction::kBrake;
  config.velocity_window_ticks = 1;
  board.configure(config, false);
  command(5.0F);
  ticks(100);
  CHECK(board.state() == BoardState::kTimeout);
  encoder.advance(2);  // the braked wheel still turns: 2 counts in 1 ms = 6.1 rad/s
  board.tick();
  const float measured = board.velocity_rad_s();
  CHECK(measured > 1.0F);
  can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, 20.0F));
  encoder.advance(2);
  board.tick();
  CHECK(board.state() == BoardState::kRunning);
  // The ramp starts from the measured speed, one acceleration step towards 20.
  DOUBLES_EQUAL(static_cast<double>(board.velocity_rad_s()) + 0.2, static_cast<double>(board.setpoint_rad_s()), 1e-3);
}

TEST(WheelBoard, NextValidCommandResumesAfterTimeout) {
  command(5.0F);
  ticks(150);
  CHECK(board.state() == BoardState::kTimeout);
  command(3.0F);
  CHECK(board.state() == BoardState::kRunning);
  DOUBLES_EQUAL(3.0, static_cast<double>(board.target_rad_s()), 1e-3);
}

TEST(WheelBoard, CommandForTheOtherWheelDoesNotFeedTheWatchdog) {
  command(5.0F);
  for (int i = 0; i < 100; ++i) {
    can.inject(t::velocity_command(coopnav::proto::kNodeWheelR, 5.0F));
    board.tick();
  }
  CHECK(board.state() == BoardState::kTimeout);
  CHECK(board.rx_counters().ignored >= 100);
}

TEST(WheelBoard, EmergencyStopZeroesTheOutputInTheSameTick) {
  command(10.0F);
  ticks(20);
  CHECK(motor.applied_duty() > 0.0F);
  can.inject(t::emergency_stop());
  board.tick();
  CHECK(board.state() == BoardState::kEstop);
  DOUBLES_EQUAL(0.0, static_cast<double>(motor.applied_duty()), 0.0);
}

TEST(WheelBoard, EmergencyStopStaysLatchedUntilClearErrors) {
  command(10.0F);
  can.inject(t::emergency_stop());
  board.tick();
  command(10.0F);  // commands do not release the latch
  ticks(10);
  CHECK(board.state() == BoardState::kEstop);
  CHECK(motor.mode() == hal::MotorMode::kCoast);
  can.inject(t::clear_errors(NodeMaskBits::kWheelR));  // another node's bit
  board.tick();
  CHECK(board.state() == BoardState::kEstop);
  can.inject(t::clear_errors(NodeMaskBits::kWheelL));
  board.tick();
  CHECK(board.state() == BoardState::kIdle);
  command(1.0F);
  CHECK(board.state() == BoardState::kRunning);
}

TEST(WheelBoard, OverCurrentLatchesAFault) {
  command(5.0F);
  motor.set_over_current(true);
  board.tick();
  motor.set_over_current(false);
  ticks(5);
  CHECK(board.state() == BoardState::kFault);
  CHECK((board.error_flags() & error_flag::kOverCurrent) != 0);
  CHECK(motor.mode() == hal::MotorMode::kCoast);
  can.inject(t::clear_errors(NodeMaskBits::kAll));
  board.tick();
  CHECK(board.state() == BoardState::kIdle);
  UNSIGNED_LONGS_EQUAL(0, board.error_flags());
}

TEST(WheelBoard, EncoderNotMovingUnderHighDutyLatchesStall) {
  config.stall_time_ms = 200;
  config.stall_duty = 0.5F;
  board.configure(config, false);
  // Command far above what the wheel does; the encoder never moves (jammed wheel).
  for (int i = 0; i < 300; ++i) {
    can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, 20.0F));
    board.tick();
    if (board.state() == BoardState::kFault) break;
  }
  CHECK(board.state() == BoardState::kFault);
  CHECK((board.error_flags() & error_flag::kEncoderStall) != 0);
  DOUBLES_EQUAL(0.0, static_cast<double>(motor.applied_duty()), 0.0);
}

TEST(WheelBoard, MovingEncoderUnderHighDutyIsNotAStall) {
  config.stall_time_ms = 50;
  board.configure(config, false);
  for (int i = 0; i < 300; ++i) {
    can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, 20.0F));
    encoder.advance(3);
    board.tick();
  }
  CHECK(board.state() == BoardState::kRunning);
}

TEST(WheelBoard, InvalidConfigurationLatchesFaultAndNeverDrives) {
  config.duty_limit = 2.0F;
  CHECK(board.configure(config, false) == WheelConfigStatus::kBadDutyLimit);
  CHECK(board.state() == BoardState::kFault);
  CHECK((board.error_flags() & error_flag::kInvalidConfig) != 0);
  command(5.0F);
  can.inject(t::clear_errors(NodeMaskBits::kAll));
  ticks(3);
  CHECK(board.state() == BoardState::kFault);
  CHECK(motor.mode() == hal::MotorMode::kCoast);
}

TEST(WheelBoard, WatchdogResetIsReportedButDoesNotStopTheBoard) {
  board.configure(config, true);
  CHECK((board.error_flags() & error_flag::kWatchdogReset) != 0);
  command(2.0F);
  CHECK(board.state() == BoardState::kRunning);
}

TEST(WheelBoard, KicksTheHardwareWatchdogEveryTick) {
  const auto before = watchdog.kicks();
  ticks(25);
  UNSIGNED_LONGS_EQUAL(25, watchdog.kicks() - before);
}

TEST(WheelBoard, SendsOdometryAt100HzAndHeartbeatAt10Hz) {
  ticks(1000);
  const t::SentFrames sent = t::drain_sent(can);
  LONGS_EQUAL(100, sent.odometry);
  LONGS_EQUAL(10, sent.heartbeats);
  CHECK(sent.last_heartbeat.firmware_major == kFirmwareVersionMajor);
  DOUBLES_EQUAL(1.0, sent.last_heartbeat.uptime_s, 1e-9);
}

TEST(WheelBoard, OdometrySequenceIncrementsByOne) {
  ticks(10);
  std::uint8_t previous = t::drain_sent(can).last_odometry.sequence;
  for (int i = 0; i < 300; ++i) {  // across the 8-bit wrap
    ticks(10);
    const t::SentFrames sent = t::drain_sent(can);
    LONGS_EQUAL(1, sent.odometry);
    UNSIGNED_LONGS_EQUAL(static_cast<std::uint8_t>(previous + 1), sent.last_odometry.sequence);
    previous = sent.last_odometry.sequence;
  }
}

TEST(WheelBoard, OdometryCarriesTheEncoderCountModulo24Bits) {
  for (int i = 0; i < 600; ++i) {  // 600 · 30000 = 1.8e7 counts > 2^24 (1.68e7)
    encoder.advance(30000);
    board.tick();
  }
  ticks(10 - 600 % 10);
  const t::SentFrames sent = t::drain_sent(can);
  const std::int64_t counts = board.position_counts();
  LONGLONGS_EQUAL(18000000, counts);
  const std::int64_t wrapped = ((counts + 0x800000) & 0xFFFFFF) - 0x800000;
  LONGLONGS_EQUAL(wrapped, sent.last_odometry.encoder_count);
}

TEST(WheelBoard, BusOffIsReportedAsCanErrors) {
  can.count_bus_off();
  ticks(100);
  CHECK((board.error_flags() & error_flag::kCanErrors) != 0);
  CHECK(board.state() == BoardState::kIdle);
}
