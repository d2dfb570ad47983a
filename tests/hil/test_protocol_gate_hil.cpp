// Bad input from the wire (cansend) reaches the protocol layer only as
// counted rejects: unknown id, wrong DLC, RTR, error frames.
#include <CppUTest/TestHarness.h>

#include "can_utils.hpp"
#include "coopnav/can/protocol_rx_filter.hpp"
#include "coopnav/can/socketcan_port.hpp"
#include "vcan_interface.hpp"

using coopnav::CanFilter;
using coopnav::CanFrame;
using coopnav::CanStatus;
using coopnav::can::ProtocolRxFilter;
using coopnav::can::receive_protocol_frame;
using coopnav::can::SocketCanPort;
using coopnav::hil::cansend;
using coopnav::hil::VcanInterface;

namespace {

constexpr std::uint64_t kWait_ns = 2'000'000'000ULL;

// "181#0102030405060708"-style text for a DBC message with `dlc` bytes.
std::string frame_text(std::uint32_t id, std::size_t dlc) {
  char buf[40];
  int n = std::snprintf(buf, sizeof(buf), "%03X#", static_cast<unsigned>(id));
  for (std::size_t i = 0; i < dlc; ++i)
    n += std::snprintf(buf + n, sizeof(buf) - static_cast<std::size_t>(n), "%02X", static_cast<unsigned>(i + 1));
  return buf;
}

}  // namespace

TEST_GROUP(ProtocolGateHil) {
  VcanInterface vcan;
  SocketCanPort port;
  ProtocolRxFilter gate{coopnav::can::operating_messages()};  // the loop's gate: fits the kernel filters
  const coopnav::proto::MessageInfo& odom = *coopnav::proto::find_message(0x181);
  void setup() override { CHECK(port.open(vcan.c_name()) == CanStatus::kOk); }
};

TEST(ProtocolGateHil, BadFramesAreCountedAndOnlyTheGoodOneIsHandedOn) {
  cansend(vcan.name(), "7FE#00");                           // unknown id
  cansend(vcan.name(), frame_text(odom.id, odom.dlc - 1));  // wrong DLC
  cansend(vcan.name(), "181#R");                            // remote frame
  cansend(vcan.name(), "20000004#0004000000000000");        // error frame (controller warning)
  cansend(vcan.name(), "00000181#0102030405060708");        // 29-bit id
  cansend(vcan.name(), frame_text(odom.id, odom.dlc));      // good
  CanFrame out;
  CHECK(receive_protocol_frame(port, gate, out, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(odom.id, out.id);
  UNSIGNED_LONGS_EQUAL(odom.dlc, out.dlc);
  const auto& c = gate.counters();
  UNSIGNED_LONGS_EQUAL(1, c.unknown_id);
  UNSIGNED_LONGS_EQUAL(1, c.wrong_dlc);
  UNSIGNED_LONGS_EQUAL(1, c.remote_frames);
  UNSIGNED_LONGS_EQUAL(1, c.error_frames);
  UNSIGNED_LONGS_EQUAL(1, c.extended_ids);
  UNSIGNED_LONGS_EQUAL(1, c.accepted);
  CHECK(receive_protocol_frame(port, gate, out, 200'000'000) == CanStatus::kTimeout);
}

TEST(ProtocolGateHil, KernelFiltersFromTheProtocolKeepUnknownIdsOffTheSocket) {
  CanFilter filters[coopnav::CanPort::kMaxFilters];
  const std::size_t n = gate.kernel_filters(filters, coopnav::CanPort::kMaxFilters);
  CHECK(n > 0);
  CHECK(port.set_filters(filters, n) == CanStatus::kOk);
  cansend(vcan.name(), "7FE#00");                       // unknown: dropped by the kernel
  cansend(vcan.name(), frame_text(odom.id, odom.dlc));  // passes
  CanFrame out;
  CHECK(receive_protocol_frame(port, gate, out, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(odom.id, out.id);
  UNSIGNED_LONGS_EQUAL(0, gate.counters().unknown_id);  // never reached user space
  UNSIGNED_LONGS_EQUAL(1, port.counters().rx_frames);
}
