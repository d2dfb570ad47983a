// In-process bus: filters, echo, queue overflow, deterministic order,
// stepped (lock-step) delivery, fault injection, clock, blocking receive.
#include <CppUTest/TestHarness.h>

#include <memory>
#include <thread>

#include "coopnav/can/inprocess_bus.hpp"

using coopnav::CanBusState;
using coopnav::CanFilter;
using coopnav::CanFrame;
using coopnav::CanStatus;
using coopnav::can::InProcessBus;
using coopnav::can::InProcessDelivery;
using coopnav::can::InProcessNode;
using coopnav::can::InProcessNodeConfig;

namespace {

CanFrame frame_with(std::uint32_t id, std::uint8_t first_byte = 0) {
  CanFrame f;
  f.id = id;
  f.dlc = 1;
  f.data[0] = first_byte;
  return f;
}

// Receives without waiting; fails the test when nothing is there.
CanFrame receive_now(InProcessNode& node) {
  CanFrame f;
  const CanStatus status = node.receive(f, 0);
  CHECK(status == CanStatus::kOk);
  return f;
}

bool nothing_queued(InProcessNode& node) {
  CanFrame f;
  return node.receive(f, 0) == CanStatus::kTimeout;
}

}  // namespace

TEST_GROUP(InProcessBus) {
  // The bus is ~80 KB: on the heap, not the test's stack.
  std::unique_ptr<InProcessBus> bus = std::make_unique<InProcessBus>();
  InProcessNode* a = nullptr;
  InProcessNode* b = nullptr;
  InProcessNode* c = nullptr;
  void setup() override {
    a = bus->add_node();
    b = bus->add_node();
    c = bus->add_node();
  }
};

TEST(InProcessBus, FrameSentByOneNodeReachesEveryOtherNode) {
  CHECK(a->send(frame_with(0x101, 7), 0) == CanStatus::kOk);
  const CanFrame at_b = receive_now(*b);
  const CanFrame at_c = receive_now(*c);
  UNSIGNED_LONGS_EQUAL(0x101, at_b.id);
  UNSIGNED_LONGS_EQUAL(7, at_b.data[0]);
  UNSIGNED_LONGS_EQUAL(0x101, at_c.id);
  UNSIGNED_LONGS_EQUAL(1, a->counters().tx_frames);
  UNSIGNED_LONGS_EQUAL(1, b->counters().rx_frames);
}

TEST(InProcessBus, OwnFramesAreNotEchoedByDefault) {
  CHECK(a->send(frame_with(0x10), 0) == CanStatus::kOk);
  CHECK(nothing_queued(*a));
  UNSIGNED_LONGS_EQUAL(1, b->queued());
}

TEST(InProcessBus, OwnFramesAreEchoedWhenConfigured) {
  InProcessNode* echoing = bus->add_node(InProcessNodeConfig{true});
  CHECK(echoing->send(frame_with(0x20, 3), 0) == CanStatus::kOk);
  const CanFrame echoed = receive_now(*echoing);
  UNSIGNED_LONGS_EQUAL(0x20, echoed.id);
  UNSIGNED_LONGS_EQUAL(3, echoed.data[0]);
}

TEST(InProcessBus, FilterPassesOnlyMatchingIds) {
  const CanFilter only_0x18x[] = {{0x180, 0x7F0}};
  CHECK(b->set_filters(only_0x18x, 1) == CanStatus::kOk);
  a->send(frame_with(0x181), 0);
  a->send(frame_with(0x101), 0);
  a->send(frame_with(0x182), 0);
  UNSIGNED_LONGS_EQUAL(0x181, receive_now(*b).id);
  UNSIGNED_LONGS_EQUAL(0x182, receive_now(*b).id);
  CHECK(nothing_queued(*b));
  UNSIGNED_LONGS_EQUAL(3, c->queued());  // c has no filter: everything
}

TEST(InProcessBus, StandardFilterDoesNotPassExtendedFrameWithSameIdBits) {
  const CanFilter exact_0x123[] = {{0x123, 0x7FF}};
  b->set_filters(exact_0x123, 1);
  CanFrame extended = frame_with(0x123);
  extended.flags = CanFrame::kFlagExtended;
  a->send(extended, 0);
  CHECK(nothing_queued(*b));
  const CanFilter extended_0x123[] = {{0x123, 0x1FFFFFFF, true}};
  b->set_filters(extended_0x123, 1);
  a->send(extended, 0);
  CHECK(receive_now(*b).is_extended());
}

TEST(InProcessBus, EmptyFilterListAcceptsEverythingAgain) {
  const CanFilter none_pass[] = {{0x7FF, 0x7FF}};
  b->set_filters(none_pass, 1);
  a->send(frame_with(0x1), 0);
  CHECK(nothing_queued(*b));
  CHECK(b->set_filters(nullptr, 0) == CanStatus::kOk);
  a->send(frame_with(0x1), 0);
  UNSIGNED_LONGS_EQUAL(0x1, receive_now(*b).id);
}

TEST(InProcessBus, TooManyFiltersAreRefused) {
  CanFilter many[coopnav::CanPort::kMaxFilters + 1] = {};
  CHECK(b->set_filters(many, coopnav::CanPort::kMaxFilters + 1) == CanStatus::kInvalidArgument);
}

TEST(InProcessBus, FullReceiveQueueDropsNewFramesAndCountsThem) {
  const std::size_t sent = InProcessNode::kQueueCapacity + 5;
  for (std::size_t i = 0; i < sent; ++i) {
    CHECK(a->send(frame_with(0x100, static_cast<std::uint8_t>(i)), 0) == CanStatus::kOk);
  }
  UNSIGNED_LONGS_EQUAL(InProcessNode::kQueueCapacity, b->queued());
  UNSIGNED_LONGS_EQUAL(5, b->counters().rx_dropped);
  UNSIGNED_LONGS_EQUAL(sent, a->counters().tx_frames);  // the sender is not told
  // The oldest frames were kept: the first one out is the first one sent.
  UNSIGNED_LONGS_EQUAL(0, receive_now(*b).data[0]);
}

TEST(InProcessBus, EveryNodeSeesFramesInSendOrder) {
  a->send(frame_with(0x300, 1), 0);
  b->send(frame_with(0x100, 2), 0);
  a->send(frame_with(0x200, 3), 0);
  UNSIGNED_LONGS_EQUAL(1, receive_now(*c).data[0]);  // a's 0x300 first, although 0x100 has priority
  UNSIGNED_LONGS_EQUAL(2, receive_now(*c).data[0]);
  UNSIGNED_LONGS_EQUAL(3, receive_now(*c).data[0]);
  UNSIGNED_LONGS_EQUAL(1, receive_now(*b).data[0]);
  UNSIGNED_LONGS_EQUAL(3, receive_now(*b).data[0]);
}

TEST(InProcessBus, InvalidFramesAreRefused) {
  CanFrame too_long = frame_with(0x1);
  too_long.dlc = 9;
  CHECK(a->send(too_long, 0) == CanStatus::kInvalidArgument);
  CHECK(a->send(frame_with(0x800), 0) == CanStatus::kInvalidArgument);  // > 11 bit
  CanFrame error = frame_with(0x40);
  error.flags = CanFrame::kFlagError;
  CHECK(a->send(error, 0) == CanStatus::kInvalidArgument);
  UNSIGNED_LONGS_EQUAL(0, b->queued());
}

TEST(InProcessBus, NodeCountIsBounded) {
  for (std::size_t i = 3; i < InProcessBus::kMaxNodes; ++i) CHECK(bus->add_node() != nullptr);
  POINTERS_EQUAL(nullptr, bus->add_node());
}

TEST(InProcessBus, ManualClockStampsFramesAtDelivery) {
  bus->set_time_ns(5'000'000);
  a->send(frame_with(0x1), 0);
  UNSIGNED_LONGS_EQUAL(5'000'000, receive_now(*b).timestamp_ns);
}

TEST(InProcessBus, BusOffRefusesSendsAndCountsTransitions) {
  bus->set_state(CanBusState::kBusOff);
  CHECK(b->bus_state() == CanBusState::kBusOff);
  CHECK(a->send(frame_with(0x1), 0) == CanStatus::kBusOff);
  UNSIGNED_LONGS_EQUAL(1, a->counters().tx_dropped);
  UNSIGNED_LONGS_EQUAL(1, a->counters().bus_off_events);
  bus->set_state(CanBusState::kErrorActive);
  UNSIGNED_LONGS_EQUAL(1, a->counters().restarts);
  CHECK(a->send(frame_with(0x1), 0) == CanStatus::kOk);
}

TEST(InProcessBus, DownBusFailsReceiveWithInterfaceDown) {
  bus->set_state(CanBusState::kDown);
  CanFrame f;
  CHECK(b->receive(f, 0) == CanStatus::kInterfaceDown);
  CHECK(a->send(frame_with(0x1), 0) == CanStatus::kInterfaceDown);
  bus->set_state(CanBusState::kErrorActive);
  UNSIGNED_LONGS_EQUAL(1, b->counters().reopens);
}

TEST(InProcessBus, ReceiveWaitsForAFrameFromAnotherThread) {
  std::thread sender([this] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    a->send(frame_with(0x55), 0);
  });
  CanFrame f;
  const CanStatus status = b->receive(f, 5'000'000'000ULL);
  sender.join();
  CHECK(status == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x55, f.id);
}

TEST(InProcessBus, ReceiveTimesOutOnAQuietBus) {
  CanFrame f;
  CHECK(b->receive(f, 1'000'000) == CanStatus::kTimeout);
}

TEST_GROUP(SteppedBus) {
  std::unique_ptr<InProcessBus> bus = std::make_unique<InProcessBus>(InProcessDelivery::kStepped);
  InProcessNode* a = nullptr;
  InProcessNode* b = nullptr;
  void setup() override {
    a = bus->add_node();
    b = bus->add_node();
  }
};

TEST(SteppedBus, FramesArriveOnlyAtTheNextDelivery) {
  a->send(frame_with(0x10, 1), 0);
  b->send(frame_with(0x20, 2), 0);
  UNSIGNED_LONGS_EQUAL(0, b->queued());
  UNSIGNED_LONGS_EQUAL(2, bus->in_flight());
  UNSIGNED_LONGS_EQUAL(2, bus->deliver());
  UNSIGNED_LONGS_EQUAL(1, receive_now(*b).data[0]);
  UNSIGNED_LONGS_EQUAL(2, receive_now(*a).data[0]);
  UNSIGNED_LONGS_EQUAL(0, bus->deliver());
}

TEST(SteppedBus, DeliveryFollowsSendOrderAcrossNodes) {
  InProcessNode* observer = bus->add_node();
  a->send(frame_with(0x7F0, 1), 0);
  b->send(frame_with(0x001, 2), 0);
  a->send(frame_with(0x400, 3), 0);
  bus->deliver();
  UNSIGNED_LONGS_EQUAL(1, receive_now(*observer).data[0]);
  UNSIGNED_LONGS_EQUAL(2, receive_now(*observer).data[0]);
  UNSIGNED_LONGS_EQUAL(3, receive_now(*observer).data[0]);
}

TEST(SteppedBus, FramesAreStampedWithTheClockOfTheDeliveryStep) {
  bus->set_time_ns(1'000);
  a->send(frame_with(0x10), 0);
  bus->set_time_ns(2'000);
  bus->deliver();
  UNSIGNED_LONGS_EQUAL(2'000, receive_now(*b).timestamp_ns);
}

TEST(SteppedBus, FullInFlightListRefusesAndCounts) {
  for (std::size_t i = 0; i < InProcessBus::kMaxInFlight; ++i) {
    CHECK(a->send(frame_with(0x10), 0) == CanStatus::kOk);
  }
  CHECK(a->send(frame_with(0x10), 0) == CanStatus::kQueueFull);
  UNSIGNED_LONGS_EQUAL(1, a->counters().tx_dropped);
  UNSIGNED_LONGS_EQUAL(InProcessBus::kMaxInFlight, a->counters().tx_frames);
}
