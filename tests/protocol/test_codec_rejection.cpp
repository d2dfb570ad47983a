// What decode() and encode() refuse, for every message of the DBC, and that a
// refused call leaves its output untouched.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "codec_test_support.hpp"

using namespace coopnav;
using namespace coopnav::proto;
using namespace coopnav::proto::test;

namespace {

// A valid frame of the given member (all fields at their defaults).
template <typename Msg>
CanFrame valid_frame(std::size_t member) {
  CanFrame frame{};
  const Msg msg{};
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode_for(msg, member_node<Msg>(member), frame)));
  return frame;
}

// Runs check(frame, member) on one valid frame of every table row.
template <typename Check>
std::size_t for_every_id(Check check) {
  std::size_t ids = 0;
  for_each_type(AllMessageTypes{}, [&]<typename Msg>() {
    for (std::size_t member = 0; member < member_count<Msg>(); ++member) {
      check.template operator()<Msg>(valid_frame<Msg>(member), member);
      ++ids;
    }
  });
  return ids;
}

template <typename Msg>
DecodeStatus decode_any(const CanFrame& frame, Msg& msg) {
  std::uint8_t node = 0;
  return decode_for(frame, msg, node);
}

// A message whose fields are set away from the defaults, to see that decode did not write it.
template <typename Msg>
Msg sentinel() {
  Msg msg{};
  visit_fields(msg, [](const SignalInfo& sig, auto& field) { set_from_raw(sig, field, sig.raw_max); });
  return msg;
}

template <typename Msg>
bool same_fields(const Msg& a, const Msg& b) {
  double va[Msg::kSignalCount] = {};
  double vb[Msg::kSignalCount] = {};
  std::size_t k = 0;
  visit_fields(a, [&](const SignalInfo&, const auto& field) { va[k++] = as_double(field); });
  k = 0;
  visit_fields(b, [&](const SignalInfo&, const auto& field) { vb[k++] = as_double(field); });
  for (std::size_t i = 0; i < Msg::kSignalCount; ++i) {
    if (va[i] != vb[i]) return false;
  }
  return true;
}

bool same_frame(const CanFrame& a, const CanFrame& b) {
  return a.id == b.id && a.dlc == b.dlc && a.flags == b.flags && std::memcmp(a.data, b.data, sizeof a.data) == 0 &&
         a.timestamp_ns == b.timestamp_ns;
}

}  // namespace

TEST_GROUP(ProtocolDecodeRejects){};

TEST(ProtocolDecodeRejects, WrongDlcForEveryMessage) {
  const std::size_t ids = for_every_id([]<typename Msg>(const CanFrame& good, std::size_t) {
    for (std::uint8_t dlc = 0; dlc <= CanFrame::kMaxDlc; ++dlc) {
      if (dlc == Msg::kDlc) continue;
      CanFrame frame = good;
      frame.dlc = dlc;
      Msg msg = sentinel<Msg>();
      LONGS_EQUAL_TEXT(static_cast<int>(DecodeStatus::kWrongDlc), static_cast<int>(decode_any(frame, msg)), Msg::kName);
      CHECK_TEXT(same_fields(msg, sentinel<Msg>()), Msg::kName);
    }
  });
  LONGS_EQUAL(kMessageCount, ids);
}

TEST(ProtocolDecodeRejects, IdsOfOtherMessagesForEveryMessage) {
  for_every_id([]<typename Msg>(const CanFrame& good, std::size_t) {
    for (const MessageInfo& other : kMessages) {
      bool mine = false;
      for (std::size_t m = 0; m < member_count<Msg>(); ++m) mine = mine || member_id<Msg>(m) == other.id;
      if (mine) continue;
      CanFrame frame = good;
      frame.id = other.id;
      Msg msg{};
      LONGS_EQUAL_TEXT(static_cast<int>(DecodeStatus::kWrongId), static_cast<int>(decode_any(frame, msg)), other.name);
    }
  });
}

TEST(ProtocolDecodeRejects, RemoteErrorAndExtendedFrames) {
  for_every_id([]<typename Msg>(const CanFrame& good, std::size_t) {
    for (const std::uint8_t flag : {CanFrame::kFlagRemote, CanFrame::kFlagError, CanFrame::kFlagExtended}) {
      CanFrame frame = good;
      frame.flags = flag;
      Msg msg{};
      LONGS_EQUAL_TEXT(static_cast<int>(DecodeStatus::kNotDataFrame), static_cast<int>(decode_any(frame, msg)),
                       Msg::kName);
    }
    CanFrame frame = good;
    frame.id = good.id | 0x800u;  // not an 11-bit id
    Msg msg{};
    LONGS_EQUAL_TEXT(static_cast<int>(DecodeStatus::kNotDataFrame), static_cast<int>(decode_any(frame, msg)),
                     Msg::kName);
  });
}

TEST(ProtocolDecodeRejects, RawValuesJustOutsideMinMax) {
  int ranged_signals = 0;
  for_every_id([&]<typename Msg>(const CanFrame& good, std::size_t) {
    for (const SignalInfo& sig : Msg::kSignals) {
      const std::int64_t bit_min = sig.is_signed ? -(std::int64_t{1} << (sig.length - 1)) : 0;
      const std::int64_t bit_max =
          sig.is_signed ? (std::int64_t{1} << (sig.length - 1)) - 1 : (std::int64_t{1} << sig.length) - 1;
      for (const std::int64_t raw : {sig.raw_min - 1, sig.raw_max + 1}) {
        if (raw < bit_min || raw > bit_max) continue;  // the bits cannot hold it
        ++ranged_signals;
        CanFrame frame = good;
        put_wire_raw(frame, sig, raw);
        LONGS_EQUAL_TEXT(raw, wire_raw(frame, sig), sig.name);
        Msg msg = sentinel<Msg>();
        LONGS_EQUAL_TEXT(static_cast<int>(DecodeStatus::kOutOfRange), static_cast<int>(decode_any(frame, msg)),
                         describe(Msg::kName, sig, raw).c_str());
        CHECK_TEXT(same_fields(msg, sentinel<Msg>()), Msg::kName);
      }
    }
  });
  CHECK(ranged_signals > 20);  // the DBC limits most signals below their bit width
}

TEST_GROUP(ProtocolEncodeRejects){};

TEST(ProtocolEncodeRejects, OneLsbAboveMaxAndBelowMin) {
  PanTiltCmd cmd{};
  const double lsb = PanTiltCmd::kSignals[0].factor;
  cmd.pan_angle_rad = static_cast<float>(PanTiltCmd::kSignals[0].maximum + lsb);
  CanFrame frame{};
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(cmd, frame)));
  cmd.pan_angle_rad = static_cast<float>(PanTiltCmd::kSignals[0].minimum - lsb);
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(cmd, frame)));
  cmd.pan_angle_rad = 0.0f;
  cmd.tilt_angle_rad = static_cast<float>(PanTiltCmd::kSignals[1].maximum + lsb);
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(cmd, frame)));
}

TEST(ProtocolEncodeRejects, VelocityCommandOutsideThirtyRadPerSecond) {
  WheelVelocityCmd cmd{};
  CanFrame frame{};
  cmd.velocity_setpoint_rad_s = 30.002f;
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(cmd, kNodeWheelL, frame)));
  cmd.velocity_setpoint_rad_s = -30.002f;
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(cmd, kNodeWheelL, frame)));
  cmd.velocity_setpoint_rad_s = 30.0f;
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(cmd, kNodeWheelL, frame)));
  LONGS_EQUAL(30000, wire_raw(frame, WheelVelocityCmd::kSignals[0]));
}

TEST(ProtocolEncodeRejects, ValuesRoundToTheNearestLsb) {
  WheelVelocityCmd cmd{};
  CanFrame frame{};
  cmd.velocity_setpoint_rad_s = 30.0004f;  // 0.4 LSB above max: rounds to max, accepted
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(cmd, kNodeWheelL, frame)));
  LONGS_EQUAL(30000, wire_raw(frame, WheelVelocityCmd::kSignals[0]));
  cmd.velocity_setpoint_rad_s = -1.2346f;  // rounds half away from zero to -1.235
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(cmd, kNodeWheelL, frame)));
  LONGS_EQUAL(-1235, wire_raw(frame, WheelVelocityCmd::kSignals[0]));
  cmd.velocity_setpoint_rad_s = 1.2344f;
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(cmd, kNodeWheelL, frame)));
  LONGS_EQUAL(1234, wire_raw(frame, WheelVelocityCmd::kSignals[0]));
}

TEST(ProtocolEncodeRejects, NanAndInfinityInEveryScaledField) {
  int scaled_fields = 0;
  for_every_id([&]<typename Msg>(const CanFrame&, std::size_t member) {
    for (std::size_t target = 0; target < Msg::kSignalCount; ++target) {
      for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                               -std::numeric_limits<double>::infinity()}) {
        Msg msg{};
        bool scaled = false;
        std::size_t k = 0;
        visit_fields(msg, [&]<typename T>(const SignalInfo&, T& field) {
          if constexpr (std::is_floating_point_v<T>) {
            if (k == target) {
              field = static_cast<T>(bad);
              scaled = true;
            }
          }
          ++k;
        });
        if (!scaled) continue;
        ++scaled_fields;
        CanFrame frame{};
        LONGS_EQUAL_TEXT(static_cast<int>(EncodeStatus::kNotFinite),
                         static_cast<int>(encode_for(msg, member_node<Msg>(member), frame)), Msg::kName);
      }
    }
  });
  CHECK(scaled_fields >= 3 * 10);
}

TEST(ProtocolEncodeRejects, IntegerAndEnumOutsideTheirRange) {
  WheelOdometry odom{};
  CanFrame frame{};
  odom.encoder_count = 8388608;  // 2^23: one past the 24-bit signed range
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(odom, kNodeWheelL, frame)));
  odom.encoder_count = -8388609;
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(odom, kNodeWheelL, frame)));
  odom.encoder_count = 0;
  odom.error_flags = 32;  // 5-bit field, [0|31]
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(odom, kNodeWheelL, frame)));
  odom.error_flags = BoardErrorFlags::kAll;
  odom.state = static_cast<BoardState>(6);  // no such VAL_ entry
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(odom, kNodeWheelL, frame)));
  odom.state = BoardState::kFault;
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(odom, kNodeWheelL, frame)));
}

TEST(ProtocolEncodeRejects, FrameUntouchedOnError) {
  CanFrame frame{};
  frame.id = 0x123;
  frame.dlc = 5;
  frame.flags = CanFrame::kFlagExtended;
  std::memset(frame.data, 0xA5, sizeof frame.data);
  frame.timestamp_ns = 42;
  const CanFrame before = frame;
  PanTiltStatus status{};
  status.tilt_current_rad = 2.0f;  // beyond [-1.571|1.571]
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOutOfRange), static_cast<int>(encode(status, frame)));
  CHECK(same_frame(before, frame));
  Heartbeat beat{};
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kUnknownNode), static_cast<int>(encode(beat, std::uint8_t{9}, frame)));
  CHECK(same_frame(before, frame));
}

TEST(ProtocolEncodeRejects, EncodeKeepsTheTimestamp) {
  CanFrame frame{};
  frame.timestamp_ns = 1234;
  ClearErrors clear{};
  clear.node_mask = NodeMaskBits::kWheelL | NodeMaskBits::kPanTilt;
  LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(clear, frame)));
  LONGS_EQUAL(1234, frame.timestamp_ns);
  LONGS_EQUAL(0x0A, frame.data[0]);
}
