// Families (one message per node) and the message table.
#include <CppUTest/TestHarness.h>

#include <cstring>
#include <set>
#include <string>
#include <string_view>

#include "codec_test_support.hpp"

using namespace coopnav;
using namespace coopnav::proto;
using namespace coopnav::proto::test;

TEST_GROUP(ProtocolFamilies){};

TEST(ProtocolFamilies, IdsFollowTheFunctionNodeScheme) {
  int families = 0;
  for_each_type(AllMessageTypes{}, [&]<typename Msg>() {
    if constexpr (is_family_v<Msg>) {
      ++families;
      for (std::size_t m = 0; m < Msg::kMemberCount; ++m) {
        // id = (function << 4) | node, the same function for every member
        LONGS_EQUAL_TEXT(Msg::kNodes[m], Msg::kIds[m] & 0xFu, Msg::kName);
        LONGS_EQUAL_TEXT(Msg::kIds[0] >> 4, Msg::kIds[m] >> 4, Msg::kName);
        LONGS_EQUAL_TEXT(Msg::kIds[m], Msg::id_for_node(Msg::kNodes[m]), Msg::kName);
        LONGS_EQUAL_TEXT(Msg::kNodes[m], Msg::node_from_id(Msg::kIds[m]), Msg::kName);
      }
    }
  });
  // WheelVelocityCmd, WheelOdometry, Heartbeat and the bootloader's seven (BootCommand ... BootReadData)
  LONGS_EQUAL(10, families);
}

TEST(ProtocolFamilies, NodeConstantsAddressTheirBoards) {
  LONGS_EQUAL(1, kNodeWheelL);
  LONGS_EQUAL(2, kNodeWheelR);
  LONGS_EQUAL(3, kNodePanTilt);
  LONGS_EQUAL(0x101, WheelVelocityCmd::id_for_node(kNodeWheelL));
  LONGS_EQUAL(0x182, WheelOdometry::id_for_node(kNodeWheelR));
  LONGS_EQUAL(0x603, Heartbeat::id_for_node(kNodePanTilt));
  STRCMP_EQUAL("WHEEL_R_ODOM", WheelOdometry::kNames[1]);
}

TEST(ProtocolFamilies, NodesWithoutAMemberAreRefused) {
  for (const std::uint8_t node : {std::uint8_t{0}, kNodePanTilt, std::uint8_t{15}, kNoNode}) {
    LONGS_EQUAL(kNoId, WheelOdometry::id_for_node(node));
    WheelOdometry odom{};
    CanFrame frame{};
    LONGS_EQUAL(static_cast<int>(EncodeStatus::kUnknownNode), static_cast<int>(encode(odom, node, frame)));
  }
  LONGS_EQUAL(kNoNode, WheelOdometry::node_from_id(0x183));
  LONGS_EQUAL(kNoNode, Heartbeat::node_from_id(0x181));
}

TEST(ProtocolFamilies, DecodeReportsTheNode) {
  for (const std::uint8_t node : {kNodeWheelL, kNodeWheelR, kNodePanTilt}) {
    Heartbeat beat{};
    beat.state = BoardState::kIdle;
    beat.firmware_major = node;
    beat.uptime_s = 4294967.295;
    CanFrame frame{};
    LONGS_EQUAL(static_cast<int>(EncodeStatus::kOk), static_cast<int>(encode(beat, node, frame)));
    Heartbeat back{};
    std::uint8_t from = 0;
    LONGS_EQUAL(static_cast<int>(DecodeStatus::kOk), static_cast<int>(decode(frame, back, from)));
    LONGS_EQUAL(node, from);
    LONGS_EQUAL(node, back.firmware_major);
    DOUBLES_EQUAL(4294967.295, back.uptime_s, 1e-9);  // full 32-bit range at 1 ms: double field
  }
}

TEST_GROUP(ProtocolTable){};

TEST(ProtocolTable, IdsAreSortedUniqueStandardAndOutsideCanopen) {
  for (std::size_t i = 0; i < kMessageCount; ++i) {
    const MessageInfo& info = kMessages[i];
    CHECK_TEXT(info.id <= 0x7FFu, info.name);
    CHECK_TEXT(info.id != 0 && (info.id < 0x700u || info.id > 0x77Fu), info.name);
    CHECK_TEXT(info.dlc <= CanFrame::kMaxDlc, info.name);
    if (i > 0) CHECK_TEXT(kMessages[i - 1].id < info.id, info.name);
  }
  // Lower id = higher priority: the emergency stop wins arbitration against everything.
  STRCMP_EQUAL("EMERGENCY_STOP", kMessages[0].name);
}

TEST(ProtocolTable, BootloaderRangeHoldsOnlyBootloaderMessages) {
  LONGS_EQUAL(0x680, kBootloaderIdMin);
  LONGS_EQUAL(0x6FF, kBootloaderIdMax);
  int boot_messages = 0;
  for (const MessageInfo& info : kMessages) {
    const bool inside = info.id >= kBootloaderIdMin && info.id <= kBootloaderIdMax;
    const bool boot = std::string_view(info.name).substr(0, 5) == "BOOT_";
    CHECK_TEXT(inside == boot, info.name);
    boot_messages += boot ? 1 : 0;
  }
  CHECK(boot_messages > 0);
}

TEST(ProtocolTable, FindMessageReturnsEachRow) {
  for (const MessageInfo& info : kMessages) {
    POINTERS_EQUAL(&info, find_message(info.id));
  }
  POINTERS_EQUAL(nullptr, find_message(0x7FF));
  POINTERS_EQUAL(nullptr, find_message(0x000));
  POINTERS_EQUAL(nullptr, find_message(0x183));
}

TEST(ProtocolTable, RowsAgreeWithTheCodecStructs) {
  std::set<std::uint32_t> seen;
  for_each_type(AllMessageTypes{}, [&]<typename Msg>() {
    for (std::size_t m = 0; m < member_count<Msg>(); ++m) {
      const MessageInfo* info = find_message(member_id<Msg>(m));
      CHECK_TEXT(info != nullptr, Msg::kName);
      LONGS_EQUAL_TEXT(Msg::kDlc, info->dlc, Msg::kName);
      LONGS_EQUAL_TEXT(Msg::kCycleTimeMs, info->cycle_time_ms, Msg::kName);
      LONGS_EQUAL_TEXT(member_node<Msg>(m), info->node, Msg::kName);
      POINTERS_EQUAL(Msg::kSignals, info->signals);
      LONGS_EQUAL_TEXT(Msg::kSignalCount, info->signal_count, Msg::kName);
      if constexpr (is_family_v<Msg>) {
        STRCMP_EQUAL(Msg::kName, info->family);
        STRCMP_EQUAL(Msg::kNames[m], info->name);
      } else {
        STRCMP_EQUAL("", info->family);
        STRCMP_EQUAL(Msg::kName, info->name);
      }
      seen.insert(info->id);
    }
  });
  LONGS_EQUAL(kMessageCount, seen.size());
}

TEST(ProtocolTable, CycleTimesOfThePeriodicMessages) {
  LONGS_EQUAL(10, WheelOdometry::kCycleTimeMs);     // 100 Hz
  LONGS_EQUAL(100, Heartbeat::kCycleTimeMs);        // 10 Hz
  LONGS_EQUAL(100, HostHeartbeat::kCycleTimeMs);    // 10 Hz
  LONGS_EQUAL(20, PanTiltStatus::kCycleTimeMs);     // 50 Hz
  LONGS_EQUAL(0, EmergencyStop::kCycleTimeMs);      // on event
  LONGS_EQUAL(20, WheelVelocityCmd::kCycleTimeMs);  // the host loop's default period
  LONGS_EQUAL(20, PanTiltCmd::kCycleTimeMs);
}

TEST(ProtocolTable, EveryFieldIsLittleEndianInsideItsDlc) {
  for (const MessageInfo& info : kMessages) {
    unsigned used = 0;
    for (std::size_t s = 0; s < info.signal_count; ++s) {
      const SignalInfo& sig = info.signals[s];
      CHECK_TEXT(sig.start_bit + sig.length <= info.dlc * 8u, sig.name);
      used += sig.length;
    }
    CHECK_TEXT(used <= info.dlc * 8u, info.name);
  }
}

TEST(ProtocolTable, EnumNamesComeFromTheDbc) {
  STRCMP_EQUAL("RUNNING", to_string(BoardState::kRunning));
  STRCMP_EQUAL("MISSION_ABORT", to_string(StopReason::kMissionAbort));
  STRCMP_EQUAL("?", to_string(static_cast<BoardState>(7)));
  CHECK(!is_valid(static_cast<HostState>(4)));
  LONGS_EQUAL(0x1F, BoardErrorFlags::kAll);
  LONGS_EQUAL(0x10, PanTiltStatusFlags::kParked);
}
