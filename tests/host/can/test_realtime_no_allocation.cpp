// The real-time paths of coopnav_can do not allocate: in-process bus send,
// receive and deliver, the protocol gate, error-frame decoding, and the
// SocketCAN port's calls while its interface is absent.
#include <CppUTest/TestHarness.h>

#include <memory>

#include "allocation_counter.hpp"
#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/can/protocol_rx_filter.hpp"
#include "coopnav/can/socketcan_frame.hpp"
#include "coopnav/can/socketcan_port.hpp"

using coopnav::CanFrame;
using coopnav::CanStatus;

TEST_GROUP(NoAllocation){};

TEST(NoAllocation, CounterSeesAnAllocation) {
  coopnav::test::CountAllocations counting;
  auto p = std::make_unique<int>(1);
  CHECK(counting.stop().allocations > 0);
}

TEST(NoAllocation, InProcessBusSendReceiveDeliver) {
  auto immediate = std::make_unique<coopnav::can::InProcessBus>();
  auto stepped = std::make_unique<coopnav::can::InProcessBus>(coopnav::can::InProcessDelivery::kStepped);
  coopnav::CanPort& a = *immediate->add_node();
  coopnav::CanPort& b = *immediate->add_node();
  coopnav::CanPort& c = *stepped->add_node();
  coopnav::CanPort& d = *stepped->add_node();
  const coopnav::CanFilter filters[] = {{0x100, 0x700}};
  CHECK(b.set_filters(filters, 1) == CanStatus::kOk);
  CanFrame f;
  f.id = 0x181;
  f.dlc = 8;
  bool all_ok = true;
  coopnav::test::CountAllocations counting;
  for (int i = 0; i < 1000; ++i) {
    all_ok &= a.send(f, 0) == CanStatus::kOk;
    all_ok &= b.receive(f, 1000) == CanStatus::kOk;
    all_ok &= c.send(f, 0) == CanStatus::kOk;
    all_ok &= stepped->deliver() == 1;
    all_ok &= d.receive(f, 0) == CanStatus::kOk;
    all_ok &= d.receive(f, 0) == CanStatus::kTimeout;
    (void)a.counters();
  }
  const coopnav::test::AllocationCounts counted = counting.stop();
  CHECK(all_ok);
  UNSIGNED_LONGLONGS_EQUAL(0, counted.total());
}

TEST(NoAllocation, ProtocolGateAndErrorFrames) {
  coopnav::can::ProtocolRxFilter gate;
  coopnav::CanCounters counters;
  CanFrame good;
  good.id = coopnav::proto::kMessages[0].id;
  good.dlc = coopnav::proto::kMessages[0].dlc;
  CanFrame error;
  error.flags = CanFrame::kFlagError;
  error.id = 0x40;
  coopnav::test::CountAllocations counting;
  for (int i = 0; i < 1000; ++i) {
    (void)gate.classify(good);
    (void)gate.classify(error);
    (void)coopnav::can::apply_error_frame(error, coopnav::CanBusState::kErrorActive, counters);
  }
  UNSIGNED_LONGLONGS_EQUAL(0, counting.stop().total());
  UNSIGNED_LONGS_EQUAL(1000, gate.counters().accepted);
}

TEST(NoAllocation, SocketCanPortWhileItsInterfaceIsAbsent) {
  coopnav::can::SocketCanPort port;
  coopnav::can::SocketCanConfig config;
  config.reopen_interval_ns = 0;  // try to reopen on every call
  (void)port.open("cnvnosuchif1", config);
  CanFrame f;
  f.id = 0x10;
  coopnav::test::CountAllocations counting;
  for (int i = 0; i < 100; ++i) {
    (void)port.send(f, 0);
    (void)port.receive(f, 0);
  }
  UNSIGNED_LONGLONGS_EQUAL(0, counting.stop().total());
}
