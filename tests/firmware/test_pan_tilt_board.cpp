// Pan-tilt board core: limits, slew-rate limit, timeout hold/park, emergency
// stop, status cadence, bad frames.
#include <CppUTest/TestHarness.h>

#include "board_test_support.hpp"
#include "coopnav/firmware/core/pan_tilt_board.hpp"
#include "coopnav/firmware/fake/fake_can_port.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"

using namespace coopnav::firmware;
using coopnav::CanFrame;
using coopnav::proto::NodeMaskBits;
namespace t = coopnav::firmware::test;

TEST_GROUP(PanTiltBoard) {
  fake::FakeCanPort can;
  fake::FakeServoOutput servos;
  fake::FakeWatchdog watchdog;
  PanTiltBoard board{PanTiltBoardHal{can, servos, watchdog}};
  PanTiltConfig config;

  void setup() override {
    for (ServoCalibration& servo : config.servo) {
      servo.min_angle_rad = -1.0F;
      servo.max_angle_rad = 1.0F;
      servo.max_slew_rad_s = 2.0F;
      servo.park_angle_rad = 0.0F;
    }
    config.command_timeout_ms = 200;
    CHECK(board.configure(config, false) == PanTiltConfigStatus::kOk);
    t::drain_sent(can);
  }
  void ticks(int n) {
    for (int i = 0; i < n; ++i) board.tick();
  }
  void command(float pan_rad, float tilt_rad) {
    can.inject(t::pan_tilt_command(pan_rad, tilt_rad));
    board.tick();
  }
};

TEST(PanTiltBoard, IdleHoldsTheParkAngles) {
  ticks(3);
  CHECK(board.state() == BoardState::kIdle);
  CHECK(servos.enabled(0) && servos.enabled(1));
  UNSIGNED_LONGS_EQUAL(angle_to_pulse_ns(config.servo[0], 0.0F), servos.pulse_ns(0));
}

TEST(PanTiltBoard, MovesAtTheSlewLimit) {
  command(0.5F, -0.2F);
  CHECK(board.state() == BoardState::kRunning);
  ticks(99);  // 100 ticks at 2 rad/s = 0.2 rad
  DOUBLES_EQUAL(0.2, static_cast<double>(board.current_rad(0)), 1e-4);
  DOUBLES_EQUAL(-0.2, static_cast<double>(board.current_rad(1)), 1e-4);
  CHECK((board.flags() & coopnav::proto::PanTiltStatusFlags::kSlewing) != 0);
  command(0.5F, -0.2F);  // the host keeps commanding (timeout is 200 ms)
  ticks(149);            // pan reaches 0.5 after 250 ms
  DOUBLES_EQUAL(0.5, static_cast<double>(board.current_rad(0)), 1e-6);
  CHECK((board.flags() & coopnav::proto::PanTiltStatusFlags::kSlewing) == 0);
  UNSIGNED_LONGS_EQUAL(angle_to_pulse_ns(config.servo[0], 0.5F), servos.pulse_ns(0));
}

TEST(PanTiltBoard, CommandsBeyondTheLimitsAreClampedAndFlagged) {
  command(1.5F, 0.0F);
  DOUBLES_EQUAL(1.0, static_cast<double>(board.commanded_rad(0)), 1e-6);
  CHECK((board.flags() & coopnav::proto::PanTiltStatusFlags::kPanAtLimit) != 0);
  CHECK((board.flags() & coopnav::proto::PanTiltStatusFlags::kTiltAtLimit) == 0);
}

TEST(PanTiltBoard, TimeoutHoldsPositionByDefault) {
  command(0.8F, 0.0F);
  ticks(100);  // halfway: 0.2 rad
  ticks(99);
  CHECK(board.state() == BoardState::kRunning);
  ticks(1);
  CHECK(board.state() == BoardState::kTimeout);
  const float held = board.current_rad(0);
  ticks(300);
  DOUBLES_EQUAL(static_cast<double>(held), static_cast<double>(board.current_rad(0)), 0.0);
  CHECK((board.flags() & coopnav::proto::PanTiltStatusFlags::kHolding) != 0);
  CHECK(servos.enabled(0));
}

TEST(PanTiltBoard, TimeoutParksWhenConfiguredTo) {
  config.timeout_action = PanTiltTimeoutAction::kPark;
  config.servo[0].park_angle_rad = -0.5F;
  board.configure(config, false);
  command(0.4F, 0.0F);
  ticks(1000);
  CHECK(board.state() == BoardState::kTimeout);
  DOUBLES_EQUAL(-0.5, static_cast<double>(board.current_rad(0)), 1e-6);
  CHECK((board.flags() & coopnav::proto::PanTiltStatusFlags::kParked) != 0);
}

TEST(PanTiltBoard, NextCommandResumesAfterTimeout) {
  command(0.1F, 0.0F);
  ticks(300);
  CHECK(board.state() == BoardState::kTimeout);
  command(-0.1F, 0.0F);
  CHECK(board.state() == BoardState::kRunning);
}

TEST(PanTiltBoard, EmergencyStopCutsThePulsesUntilCleared) {
  command(0.3F, 0.3F);
  can.inject(t::emergency_stop());
  board.tick();
  CHECK(board.state() == BoardState::kEstop);
  CHECK_FALSE(servos.enabled(0) || servos.enabled(1));
  command(0.0F, 0.0F);
  CHECK(board.state() == BoardState::kEstop);
  can.inject(t::clear_errors(NodeMaskBits::kPanTilt));
  board.tick();
  CHECK(board.state() == BoardState::kIdle);
  CHECK(servos.enabled(0));
}

TEST(PanTiltBoard, StatusAt50HzHeartbeatAt10Hz) {
  ticks(1000);
  const t::SentFrames sent = t::drain_sent(can);
  LONGS_EQUAL(50, sent.pan_tilt_status);
  LONGS_EQUAL(10, sent.heartbeats);
}

TEST(PanTiltBoard, StatusCarriesCommandedAndCurrentAngles) {
  command(0.5F, -0.3F);
  ticks(99);  // 100 ms: current 0.2 / -0.2
  t::drain_sent(can);
  ticks(20);
  const t::SentFrames sent = t::drain_sent(can);
  DOUBLES_EQUAL(0.5, static_cast<double>(sent.last_pan_tilt.pan_commanded_rad), 1e-3);
  DOUBLES_EQUAL(-0.3, static_cast<double>(sent.last_pan_tilt.tilt_commanded_rad), 1e-3);
  CHECK(sent.last_pan_tilt.pan_current_rad > 0.2F && sent.last_pan_tilt.pan_current_rad < 0.25F);
}

TEST(PanTiltBoard, BadFramesAreCountedAndIgnored) {
  CanFrame wrong_dlc = t::pan_tilt_command(0.5F, 0.5F);
  wrong_dlc.dlc = 3;
  CanFrame out_of_range = t::pan_tilt_command(0.5F, 0.5F);
  out_of_range.data[0] = 0xFF;  // raw 0x7FFF = 3.2767 rad > 1.5708
  out_of_range.data[1] = 0x7F;
  CanFrame unknown;
  unknown.id = 0x11A;
  unknown.dlc = 4;
  for (const CanFrame& frame : {wrong_dlc, out_of_range, unknown}) {
    can.inject(frame);
    board.tick();
  }
  CHECK(board.state() == BoardState::kIdle);
  UNSIGNED_LONGS_EQUAL(1, board.rx_counters().bad_dlc);
  UNSIGNED_LONGS_EQUAL(1, board.rx_counters().bad_value);
  UNSIGNED_LONGS_EQUAL(1, board.rx_counters().unknown_id);
}

TEST(PanTiltBoard, InvalidCalibrationLatchesFaultWithServosOff) {
  config.servo[1].min_angle_rad = -1.7F;  // needs a pulse below 1.0 ms
  CHECK(board.configure(config, false) == PanTiltConfigStatus::kBadTiltCalibration);
  CHECK(board.state() == BoardState::kFault);
  CHECK((board.error_flags() & error_flag::kInvalidConfig) != 0);
  CHECK_FALSE(servos.enabled(0) || servos.enabled(1));
}
