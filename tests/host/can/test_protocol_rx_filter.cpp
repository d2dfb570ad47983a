// The protocol receive gate: only frames the DBC defines reach the protocol
// layer; every other frame is a counted reject.
#include <CppUTest/TestHarness.h>

#include <memory>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/can/protocol_rx_filter.hpp"

using coopnav::CanFilter;
using coopnav::CanFrame;
using coopnav::CanStatus;
using coopnav::can::ProtocolRxFilter;
using coopnav::can::RxVerdict;
namespace proto = coopnav::proto;

namespace {

// A frame with a protocol id and its DBC length (taken from the generated table).
CanFrame protocol_frame(std::size_t message_index) {
  CanFrame f;
  f.id = proto::kMessages[message_index].id;
  f.dlc = proto::kMessages[message_index].dlc;
  return f;
}

// An 11-bit id the DBC does not define.
std::uint32_t undefined_id() {
  for (std::uint32_t id = 0x7FF; id > 0; --id) {
    if (proto::find_message(id) == nullptr) return id;
  }
  return 0;
}

}  // namespace

TEST_GROUP(ProtocolRxFilter) { ProtocolRxFilter filter; };

TEST(ProtocolRxFilter, EveryDbcMessageWithItsLengthIsAccepted) {
  CHECK(filter.is_valid());
  for (std::size_t i = 0; i < proto::kMessageCount; ++i) {
    CHECK(filter.classify(protocol_frame(i)) == RxVerdict::kAccepted);
  }
  UNSIGNED_LONGS_EQUAL(proto::kMessageCount, filter.counters().accepted);
  UNSIGNED_LONGS_EQUAL(0, filter.counters().rejected());
}

TEST(ProtocolRxFilter, UnknownIdIsRejectedAndCounted) {
  CanFrame f;
  f.id = undefined_id();
  f.dlc = 8;
  CHECK(filter.classify(f) == RxVerdict::kUnknownId);
  UNSIGNED_LONGS_EQUAL(1, filter.counters().unknown_id);
  UNSIGNED_LONGS_EQUAL(0, filter.counters().accepted);
}

TEST(ProtocolRxFilter, WrongLengthIsRejectedAndCounted) {
  CanFrame f = protocol_frame(0);
  f.dlc = static_cast<std::uint8_t>(f.dlc == 8 ? 7 : f.dlc + 1);
  CHECK(filter.classify(f) == RxVerdict::kWrongDlc);
  UNSIGNED_LONGS_EQUAL(1, filter.counters().wrong_dlc);
}

TEST(ProtocolRxFilter, RemoteFrameOfAKnownIdIsRejected) {
  CanFrame f = protocol_frame(0);
  f.flags = CanFrame::kFlagRemote;
  CHECK(filter.classify(f) == RxVerdict::kRemoteFrame);
  UNSIGNED_LONGS_EQUAL(1, filter.counters().remote_frames);
}

TEST(ProtocolRxFilter, ErrorFrameIsRejected) {
  CanFrame f;
  f.flags = CanFrame::kFlagError;
  f.id = 0x40;  // CAN_ERR_BUSOFF
  f.dlc = 8;
  CHECK(filter.classify(f) == RxVerdict::kErrorFrame);
  UNSIGNED_LONGS_EQUAL(1, filter.counters().error_frames);
}

TEST(ProtocolRxFilter, ExtendedFrameWithAKnownIdValueIsRejected) {
  CanFrame f = protocol_frame(0);
  f.flags = CanFrame::kFlagExtended;
  CHECK(filter.classify(f) == RxVerdict::kExtendedId);
  UNSIGNED_LONGS_EQUAL(1, filter.counters().extended_ids);
}

// The bootloader's messages are the top of the table, so the operating ones
// are a prefix of it: everything below proto::kBootloaderIdMin.
TEST(ProtocolRxFilter, TheOperatingMessagesAreTheTableBelowTheBootloaderRange) {
  const auto ops = coopnav::can::operating_messages();
  CHECK(ops.size() > 0 && ops.size() < proto::kMessageCount);
  for (const proto::MessageInfo& m : ops) CHECK(m.id < proto::kBootloaderIdMin);
  for (std::size_t i = ops.size(); i < proto::kMessageCount; ++i) {
    CHECK(proto::kMessages[i].id >= proto::kBootloaderIdMin && proto::kMessages[i].id <= proto::kBootloaderIdMax);
  }
}

// The loop's gate (the operating messages) fits the ports' kernel filters:
// one exact filter per message.
TEST(ProtocolRxFilter, KernelFiltersAreOneExactFilterPerMessage) {
  const coopnav::can::ProtocolRxFilter operating(coopnav::can::operating_messages());
  CanFilter filters[coopnav::CanPort::kMaxFilters] = {};
  const std::size_t n = operating.kernel_filters(filters, coopnav::CanPort::kMaxFilters);
  UNSIGNED_LONGS_EQUAL(coopnav::can::operating_messages().size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    UNSIGNED_LONGS_EQUAL(proto::kMessages[i].id, filters[i].id);
    UNSIGNED_LONGS_EQUAL(0x7FF, filters[i].mask);
    CHECK_FALSE(filters[i].extended);
  }
}

TEST(ProtocolRxFilter, KernelFiltersThatDoNotFitAreNotWritten) {
  CanFilter filters[2] = {};
  UNSIGNED_LONGS_EQUAL(0, filter.kernel_filters(filters, 2));
}

TEST(ProtocolRxFilter, UnsortedTableIsInvalidAndRejectsEverything) {
  const proto::MessageInfo unsorted[] = {
      {0x200u, 1, 0, "B", "", proto::kNoNode, nullptr, 0},
      {0x100u, 1, 0, "A", "", proto::kNoNode, nullptr, 0},
  };
  ProtocolRxFilter bad{std::span<const proto::MessageInfo>(unsorted)};
  CHECK_FALSE(bad.is_valid());
  CanFrame f;
  f.id = 0x100;
  f.dlc = 1;
  CHECK(bad.classify(f) == RxVerdict::kUnknownId);
}

TEST(ProtocolRxFilter, ReceiveHandsOnOnlyAcceptedFrames) {
  auto bus = std::make_unique<coopnav::can::InProcessBus>();
  coopnav::CanPort& tx = *bus->add_node();
  coopnav::CanPort& rx = *bus->add_node();
  CanFrame unknown;
  unknown.id = undefined_id();
  CanFrame wrong_dlc = protocol_frame(1);
  wrong_dlc.dlc = 0;
  CanFrame remote = protocol_frame(1);
  remote.flags = CanFrame::kFlagRemote;
  const CanFrame good = protocol_frame(2);
  tx.send(unknown, 0);
  tx.send(wrong_dlc, 0);
  tx.send(remote, 0);
  tx.send(good, 0);
  CanFrame out;
  CHECK(coopnav::can::receive_protocol_frame(rx, filter, out, 0) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(good.id, out.id);
  UNSIGNED_LONGS_EQUAL(3, filter.counters().rejected());
  CHECK(coopnav::can::receive_protocol_frame(rx, filter, out, 1'000'000) == CanStatus::kTimeout);
}
