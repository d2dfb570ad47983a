// Every class of bad frame is counted and never acted on: wrong DLC, out-of-
// range values, unknown ids, non-classic frames; and a flood does not starve
// the control loop.
#include <CppUTest/TestHarness.h>

#include "board_test_support.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "coopnav/firmware/fake/fake_can_port.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"

using namespace coopnav::firmware;
using coopnav::CanFrame;
namespace t = coopnav::firmware::test;

TEST_GROUP(WheelBadFrames) {
  fake::FakeCanPort can;
  fake::FakeMotorDriver motor;
  fake::FakeEncoderCounter encoder;
  fake::FakeWatchdog watchdog;
  WheelBoard board{WheelBoardHal{can, motor, encoder, watchdog}};

  void setup() override {
    WheelConfig config;
    config.node_id = coopnav::proto::kNodeWheelL;
    CHECK(board.configure(config, false) == WheelConfigStatus::kOk);
  }
  // Delivers one frame and checks it changed nothing but the counters.
  void expectRejected(const CanFrame& frame) {
    const BoardState before = board.state();
    const float target_before = board.target_rad_s();
    CHECK(can.inject(frame));
    board.tick();
    CHECK(board.state() == before);
    DOUBLES_EQUAL(static_cast<double>(target_before), static_cast<double>(board.target_rad_s()), 0.0);
  }
};

TEST(WheelBadFrames, VelocityCommandWithWrongDlcIsCountedAndIgnored) {
  CanFrame frame = t::velocity_command(coopnav::proto::kNodeWheelL, 5.0F);
  frame.dlc = 2;
  expectRejected(frame);
  frame.dlc = 8;
  expectRejected(frame);
  UNSIGNED_LONGS_EQUAL(2, board.rx_counters().bad_dlc);
  CHECK(motor.mode() == hal::MotorMode::kCoast);
}

TEST(WheelBadFrames, VelocityOutOfTheDbcRangeIsCountedAndIgnored) {
  CanFrame frame = t::velocity_command(coopnav::proto::kNodeWheelL, 1.0F);
  frame.data[0] = 0x40;  // raw 0x7D40 = 32064 → 32.064 rad/s > 30
  frame.data[1] = 0x7D;
  expectRejected(frame);
  frame.data[0] = 0x00;  // raw -32768 → -32.768 rad/s < -30
  frame.data[1] = 0x80;
  expectRejected(frame);
  UNSIGNED_LONGS_EQUAL(2, board.rx_counters().bad_value);
}

TEST(WheelBadFrames, OutOfRangeCommandDoesNotFeedTheWatchdog) {
  can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, 2.0F));
  board.tick();
  CanFrame bad = t::velocity_command(coopnav::proto::kNodeWheelL, 1.0F);
  bad.data[1] = 0x80;
  for (int i = 0; i < 100; ++i) {
    can.inject(bad);
    board.tick();
  }
  CHECK(board.state() == BoardState::kTimeout);
}

TEST(WheelBadFrames, EmergencyStopWithUnknownReasonIsNotActedOn) {
  CanFrame frame = t::emergency_stop();
  frame.data[0] = 9;  // Reason has no value 9
  expectRejected(frame);
  UNSIGNED_LONGS_EQUAL(1, board.rx_counters().bad_value);
}

TEST(WheelBadFrames, UnknownIdIsCounted) {
  CanFrame frame;
  frame.id = 0x105;  // inside the command range, not defined by the DBC
  frame.dlc = 3;
  expectRejected(frame);
  frame.id = 0x01F;
  expectRejected(frame);
  UNSIGNED_LONGS_EQUAL(2, board.rx_counters().unknown_id);
}

TEST(WheelBadFrames, ExtendedAndRemoteFramesAreCounted) {
  CanFrame frame = t::velocity_command(coopnav::proto::kNodeWheelL, 5.0F);
  frame.flags = CanFrame::kFlagExtended;
  expectRejected(frame);
  frame.flags = CanFrame::kFlagRemote;
  expectRejected(frame);
  UNSIGNED_LONGS_EQUAL(2, board.rx_counters().not_classic);
}

TEST(WheelBadFrames, ErrorFramesAreBusStatusNotBadFrames) {
  CanFrame error;
  error.id = 0x040;  // CAN_ERR_BUSOFF class, as SocketCAN reports it
  error.dlc = 8;
  error.flags = CanFrame::kFlagError;
  expectRejected(error);
  UNSIGNED_LONGS_EQUAL(1, board.rx_counters().bus_errors);
  UNSIGNED_LONGS_EQUAL(0, board.rx_counters().bad_total());
}

TEST(WheelBadFrames, HeartbeatReportsTheBadFrameCount) {
  CanFrame frame;
  frame.id = 0x107;
  frame.dlc = 1;
  for (int i = 0; i < 7; ++i) {
    can.inject(frame);
    board.tick();
  }
  t::drain_sent(can);
  for (int i = 0; i < 100; ++i) board.tick();
  UNSIGNED_LONGS_EQUAL(7, t::drain_sent(can).last_heartbeat.bad_frames);
}

TEST(WheelBadFrames, FloodDoesNotStopControlOrTelemetry) {
  CanFrame junk;
  junk.id = 0x10F;
  junk.dlc = 8;
  can.inject(t::velocity_command(coopnav::proto::kNodeWheelL, 4.0F));
  board.tick();
  t::drain_sent(can);
  int odometry = 0;
  for (int i = 0; i < 50; ++i) {
    for (std::size_t j = 0; j < WheelBoard::kMaxRxFramesPerTick * 2; ++j) can.inject(junk);
    board.tick();
    odometry += t::drain_sent(can).odometry;
  }
  CHECK(board.state() == BoardState::kRunning);
  CHECK(motor.applied_duty() > 0.0F);
  LONGS_EQUAL(5, odometry);
  CHECK(board.rx_counters().unknown_id >= 50 * WheelBoard::kMaxRxFramesPerTick);
}
