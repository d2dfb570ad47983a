// Sequence counters: 8-bit counters wrap 255 -> 0 and survive the round trip.
#include <CppUTest/TestHarness.h>

#include "coopnav/protocol.hpp"

using namespace coopnav;
using namespace coopnav::proto;

TEST_GROUP(ProtocolSequenceCounter){};

TEST(ProtocolSequenceCounter, OdometrySequenceWrapsFrom255To0) {
  WheelOdometry odom{};
  odom.sequence = 255;
  CanFrame frame{};
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(odom, kNodeWheelL, frame)));
  WheelOdometry back{};
  std::uint8_t node = 0;
  LONGS_EQUAL(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode(frame, back, node)));
  LONGS_EQUAL(255, back.sequence);
  LONGS_EQUAL(0xFF, frame.data[7]);

  odom.sequence = static_cast<std::uint8_t>(back.sequence + 1u);  // the sender's wrap
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(odom, kNodeWheelL, frame)));
  LONGS_EQUAL(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode(frame, back, node)));
  LONGS_EQUAL(0, back.sequence);
  LONGS_EQUAL(0x00, frame.data[7]);
  // The receiver's modular difference across the wrap is one frame.
  LONGS_EQUAL(1, static_cast<std::uint8_t>(back.sequence - std::uint8_t{255}));
}

TEST(ProtocolSequenceCounter, EveryCounterOfTheDbcWraps) {
  // Every 8-bit unsigned signal named Sequence or Counter, in every message.
  int counters = 0;
  for (const MessageInfo& info : kMessages) {
    for (std::size_t s = 0; s < info.signal_count; ++s) {
      const SignalInfo& sig = info.signals[s];
      const std::string name = sig.name;
      if (name != "Sequence" && name != "Counter") continue;
      ++counters;
      LONGS_EQUAL_TEXT(8, sig.length, info.name);
      CHECK_TEXT(!sig.is_signed, info.name);
      LONGS_EQUAL_TEXT(0, sig.raw_min, info.name);
      LONGS_EQUAL_TEXT(255, sig.raw_max, info.name);
    }
  }
  // At least HOST_HEARTBEAT, two velocity commands, two odometry, pan-tilt status.
  CHECK(counters >= 6);
}

TEST(ProtocolSequenceCounter, VelocityCommandCounterWraps) {
  WheelVelocityCmd cmd{};
  cmd.velocity_setpoint_rad_s = -1.5f;
  std::uint8_t expected = 254;
  cmd.counter = expected;
  for (int i = 0; i < 3; ++i) {
    CanFrame frame{};
    LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(cmd, kNodeWheelR, frame)));
    WheelVelocityCmd back{};
    std::uint8_t node = 0;
    LONGS_EQUAL(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode(frame, back, node)));
    LONGS_EQUAL(expected, back.counter);
    LONGS_EQUAL(expected, frame.data[2]);
    cmd.counter = static_cast<std::uint8_t>(cmd.counter + 1u);
    expected = static_cast<std::uint8_t>(expected + 1u);
  }
  LONGS_EQUAL(1, expected);  // 254, 255, 0 sent; next is 1
}

TEST(ProtocolSequenceCounter, HostHeartbeatCounterWraps) {
  HostHeartbeat beat{};
  beat.host_state = HostState::kRunning;
  beat.counter = 255;
  CanFrame frame{};
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(beat, frame)));
  HostHeartbeat back{};
  LONGS_EQUAL(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode(frame, back)));
  LONGS_EQUAL(255, back.counter);
  beat.counter = static_cast<std::uint8_t>(back.counter + 1u);
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(beat, frame)));
  LONGS_EQUAL(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode(frame, back)));
  LONGS_EQUAL(0, back.counter);
  CHECK(back.host_state == HostState::kRunning);
}
