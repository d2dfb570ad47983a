// CanFrame <-> struct can_frame, and what an error frame does to the bus state.
#include <CppUTest/TestHarness.h>

#include <linux/can.h>
#include <linux/can/error.h>

#include "coopnav/can/socketcan_frame.hpp"

using coopnav::CanBusState;
using coopnav::CanCounters;
using coopnav::CanFrame;
using coopnav::can::apply_error_frame;
using coopnav::can::from_kernel;
using coopnav::can::to_kernel;

namespace {

CanFrame error_frame(std::uint32_t error_class, std::uint8_t controller_status = 0) {
  CanFrame f;
  f.flags = CanFrame::kFlagError;
  f.id = error_class;
  f.dlc = 8;
  f.data[1] = controller_status;
  return f;
}

}  // namespace

TEST_GROUP(SocketCanFrame){};

TEST(SocketCanFrame, StandardDataFrameRoundTrips) {
  CanFrame f;
  f.id = 0x181;
  f.dlc = 3;
  f.data[0] = 0xDE;
  f.data[1] = 0xAD;
  f.data[2] = 0xBE;
  can_frame k{};
  CHECK(to_kernel(f, k));
  UNSIGNED_LONGS_EQUAL(0x181, k.can_id);
  UNSIGNED_LONGS_EQUAL(3, k.len);
  const CanFrame back = from_kernel(k);
  UNSIGNED_LONGS_EQUAL(0x181, back.id);
  UNSIGNED_LONGS_EQUAL(0, back.flags);
  UNSIGNED_LONGS_EQUAL(3, back.dlc);
  UNSIGNED_LONGS_EQUAL(0xBE, back.data[2]);
}

TEST(SocketCanFrame, ExtendedAndRemoteFlagsMapToKernelFlagBits) {
  CanFrame f;
  f.id = 0x1ABCDEF0;
  f.flags = CanFrame::kFlagExtended | CanFrame::kFlagRemote;
  f.dlc = 2;
  can_frame k{};
  CHECK(to_kernel(f, k));
  UNSIGNED_LONGS_EQUAL(0x1ABCDEF0u | CAN_EFF_FLAG | CAN_RTR_FLAG, k.can_id);
  const CanFrame back = from_kernel(k);
  CHECK(back.is_extended());
  CHECK(back.is_remote());
  UNSIGNED_LONGS_EQUAL(0x1ABCDEF0u, back.id);
}

TEST(SocketCanFrame, UnsendableFramesAreRefused) {
  can_frame k{};
  CanFrame too_long;
  too_long.dlc = 9;
  CHECK_FALSE(to_kernel(too_long, k));
  CanFrame id_too_big;
  id_too_big.id = 0x800;
  CHECK_FALSE(to_kernel(id_too_big, k));
  CanFrame error;
  error.flags = CanFrame::kFlagError;
  CHECK_FALSE(to_kernel(error, k));
}

TEST(SocketCanFrame, KernelErrorFrameBecomesFlaggedFrameWithErrorClass) {
  can_frame k{};
  k.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  k.len = CAN_ERR_DLC;
  const CanFrame f = from_kernel(k);
  CHECK(f.is_error());
  CHECK_FALSE(f.is_standard_data());
  UNSIGNED_LONGS_EQUAL(CAN_ERR_BUSOFF, f.id);
}

TEST(SocketCanFrame, OverlongKernelLengthIsClamped) {
  can_frame k{};
  k.can_id = 0x10;
  k.len = 15;
  UNSIGNED_LONGS_EQUAL(8, from_kernel(k).dlc);
}

TEST_GROUP(ErrorFrameState) { CanCounters counters; };

TEST(ErrorFrameState, BusOffIsEnteredAndCountedOnce) {
  CanBusState s = apply_error_frame(error_frame(CAN_ERR_BUSOFF), CanBusState::kErrorActive, counters);
  CHECK(s == CanBusState::kBusOff);
  s = apply_error_frame(error_frame(CAN_ERR_BUSOFF), s, counters);
  UNSIGNED_LONGS_EQUAL(1, counters.bus_off_events);
  UNSIGNED_LONGS_EQUAL(2, counters.error_frames);
}

TEST(ErrorFrameState, RestartReturnsToErrorActive) {
  const CanBusState s = apply_error_frame(error_frame(CAN_ERR_RESTARTED), CanBusState::kBusOff, counters);
  CHECK(s == CanBusState::kErrorActive);
  UNSIGNED_LONGS_EQUAL(1, counters.restarts);
}

TEST(ErrorFrameState, ControllerPassiveEntersErrorPassive) {
  const CanBusState s =
      apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE), CanBusState::kErrorWarning, counters);
  CHECK(s == CanBusState::kErrorPassive);
  UNSIGNED_LONGS_EQUAL(1, counters.error_passive_events);
}

TEST(ErrorFrameState, ControllerWarningEntersErrorWarning) {
  CHECK(apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_WARNING), CanBusState::kErrorActive, counters) ==
        CanBusState::kErrorWarning);
}

TEST(ErrorFrameState, ControllerActiveRecoversFromPassive) {
  CHECK(apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), CanBusState::kErrorPassive, counters) ==
        CanBusState::kErrorActive);
}

TEST(ErrorFrameState, ControllerOverflowCountsADroppedFrame) {
  apply_error_frame(error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW), CanBusState::kErrorActive, counters);
  UNSIGNED_LONGS_EQUAL(1, counters.rx_dropped);
}

TEST(ErrorFrameState, ProtocolErrorCountsButKeepsState) {
  CHECK(apply_error_frame(error_frame(CAN_ERR_PROT), CanBusState::kErrorWarning, counters) ==
        CanBusState::kErrorWarning);
  UNSIGNED_LONGS_EQUAL(1, counters.error_frames);
}

TEST(ErrorFrameState, DataFrameChangesNothing) {
  CanFrame data;
  data.id = CAN_ERR_BUSOFF;  // same bits as an error class, but a data frame
  CHECK(apply_error_frame(data, CanBusState::kErrorActive, counters) == CanBusState::kErrorActive);
  UNSIGNED_LONGS_EQUAL(0, counters.error_frames);
}
