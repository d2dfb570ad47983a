// SocketCanPort on a real kernel CAN stack (vcan), with can-utils as judges.
#include <CppUTest/TestHarness.h>

#include <linux/can.h>
#include <linux/can/raw.h>
#include <sys/socket.h>
#include <time.h>

#include <string>

#include "allocation_counter.hpp"
#include "can_utils.hpp"
#include "coopnav/can/socketcan_port.hpp"
#include "vcan_interface.hpp"

using coopnav::CanBusState;
using coopnav::CanFilter;
using coopnav::CanFrame;
using coopnav::CanStatus;
using coopnav::can::SocketCanConfig;
using coopnav::can::SocketCanPort;
using coopnav::hil::Candump;
using coopnav::hil::cansend;
using coopnav::hil::VcanInterface;
using namespace std::chrono_literals;

namespace {

constexpr std::uint64_t kWait_ns = 2'000'000'000ULL;  // generous: the VM is slow

CanFrame data_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes) {
  CanFrame f;
  f.id = id;
  for (std::uint8_t b : bytes) f.data[f.dlc++] = b;
  return f;
}

std::uint64_t monotonic_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

}  // namespace

TEST_GROUP(SocketCanHil) {
  VcanInterface vcan;
  SocketCanPort port;
  void setup() override { CHECK(port.open(vcan.c_name()) == CanStatus::kOk); }
};

TEST(SocketCanHil, OpenPortIsErrorActive) {
  CHECK(port.bus_state() == CanBusState::kErrorActive);
  CHECK(port.native_handle() >= 0);
}

TEST(SocketCanHil, FramesWeSendAreSeenByCandumpWithTheirIdsAndData) {
  Candump dump(vcan.name());
  CHECK(port.send(data_frame(0x181, {0xDE, 0xAD, 0xBE, 0xEF}), kWait_ns) == CanStatus::kOk);
  CanFrame extended = data_frame(0x1ABCDE01, {0x01});
  extended.flags = CanFrame::kFlagExtended;
  CHECK(port.send(extended, kWait_ns) == CanStatus::kOk);
  CanFrame remote;
  remote.id = 0x602;
  remote.flags = CanFrame::kFlagRemote;
  CHECK(port.send(remote, kWait_ns) == CanStatus::kOk);
  CHECK(dump.wait_for_frames(3, 5s));
  const auto seen = dump.stop();
  LONGS_EQUAL(3, seen.size());
  UNSIGNED_LONGS_EQUAL(0x181, seen[0].id);
  CHECK_FALSE(seen[0].extended);
  LONGS_EQUAL(4, seen[0].data.size());
  UNSIGNED_LONGS_EQUAL(0xDE, seen[0].data[0]);
  UNSIGNED_LONGS_EQUAL(0xEF, seen[0].data[3]);
  UNSIGNED_LONGS_EQUAL(0x1ABCDE01, seen[1].id);
  CHECK(seen[1].extended);
  UNSIGNED_LONGS_EQUAL(0x602, seen[2].id);
  CHECK(seen[2].remote);
  UNSIGNED_LONGS_EQUAL(3, port.counters().tx_frames);
}

TEST(SocketCanHil, FramesFromCansendReachUsWithMonotonicKernelTimestamps) {
  const std::uint64_t before_ns = monotonic_now_ns();
  cansend(vcan.name(), "193#0102030405060708");
  CanFrame f;
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x193, f.id);
  UNSIGNED_LONGS_EQUAL(8, f.dlc);
  UNSIGNED_LONGS_EQUAL(0x01, f.data[0]);
  UNSIGNED_LONGS_EQUAL(0x08, f.data[7]);
  CHECK(f.timestamp_ns >= before_ns);
  CHECK(f.timestamp_ns <= monotonic_now_ns());
  UNSIGNED_LONGS_EQUAL(1, port.counters().rx_frames);
}

TEST(SocketCanHil, KernelFiltersDropWhatTheyShould) {
  const CanFilter only[] = {{0x181, 0x7FF}, {0x600, 0x7F0}};
  CHECK(port.set_filters(only, 2) == CanStatus::kOk);
  cansend(vcan.name(), "182#01");       // dropped
  cansend(vcan.name(), "00000181#02");  // extended with the same bits: dropped
  cansend(vcan.name(), "181#03");       // passes
  cansend(vcan.name(), "7FF#04");       // dropped
  cansend(vcan.name(), "603#05");       // passes (0x600/0x7F0)
  CanFrame f;
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x181, f.id);
  UNSIGNED_LONGS_EQUAL(0x03, f.data[0]);
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x603, f.id);
  CHECK(port.receive(f, 200'000'000) == CanStatus::kTimeout);
  UNSIGNED_LONGS_EQUAL(2, port.counters().rx_frames);
}

TEST(SocketCanHil, OwnFramesAreNotReceivedBackButOtherSocketsSeeThem) {
  SocketCanPort other;
  CHECK(other.open(vcan.c_name()) == CanStatus::kOk);
  CHECK(port.send(data_frame(0x101, {1, 2, 3}), kWait_ns) == CanStatus::kOk);
  CanFrame f;
  CHECK(other.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x101, f.id);
  CHECK(port.receive(f, 200'000'000) == CanStatus::kTimeout);
}

TEST(SocketCanHil, OwnFramesAreReceivedWhenConfigured) {
  SocketCanPort echoing;
  SocketCanConfig config;
  config.receive_own_frames = true;
  CHECK(echoing.open(vcan.c_name(), config) == CanStatus::kOk);
  CHECK(echoing.send(data_frame(0x102, {9}), kWait_ns) == CanStatus::kOk);
  CanFrame f;
  CHECK(echoing.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x102, f.id);
}

TEST(SocketCanHil, ErrorFrameReceptionIsEnabledOnTheSocket) {
  can_err_mask_t mask = 0;
  socklen_t len = sizeof(mask);
  CHECK(getsockopt(port.native_handle(), SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &mask, &len) == 0);
  UNSIGNED_LONGS_EQUAL(CAN_ERR_MASK, mask);
}

// vcan has no controller, so it never reports errors itself. An error-class
// frame written to vcan is routed by the kernel exactly like a controller's
// report (to the sockets whose CAN_RAW_ERR_FILTER matches), which lets us
// test the receive path and the bus-state machine end to end.
TEST(SocketCanHil, InjectedBusOffAndRestartDriveTheBusState) {
  cansend(vcan.name(), "20000040#0000000000000000");  // CAN_ERR_FLAG | CAN_ERR_BUSOFF
  CanFrame f;
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  CHECK(f.is_error());
  UNSIGNED_LONGS_EQUAL(0x40, f.id);
  CHECK(port.bus_state() == CanBusState::kBusOff);
  UNSIGNED_LONGS_EQUAL(1, port.counters().bus_off_events);
  CHECK(port.send(data_frame(0x101, {1}), 0) == CanStatus::kBusOff);  // no stale frames queued
  UNSIGNED_LONGS_EQUAL(1, port.counters().tx_dropped);
  cansend(vcan.name(), "20000004#0020000000000000");  // CAN_ERR_CRTL, TX_PASSIVE
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  CHECK(port.bus_state() == CanBusState::kErrorPassive);
  cansend(vcan.name(), "20000100#0000000000000000");  // CAN_ERR_RESTARTED
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  CHECK(port.bus_state() == CanBusState::kErrorActive);
  UNSIGNED_LONGS_EQUAL(1, port.counters().restarts);
  CHECK(port.send(data_frame(0x101, {2}), kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(1, port.counters().error_passive_events);
  UNSIGNED_LONGS_EQUAL(3, port.counters().error_frames);
  UNSIGNED_LONGS_EQUAL(0, port.counters().rx_frames);
}

TEST(SocketCanHil, ErrorFramesOutsideTheErrorMaskAreNotReceived) {
  SocketCanPort deaf;
  SocketCanConfig config;
  config.error_mask = 0;
  CHECK(deaf.open(vcan.c_name(), config) == CanStatus::kOk);
  cansend(vcan.name(), "20000040#0000000000000000");
  CanFrame f;
  CHECK(deaf.receive(f, 300'000'000) == CanStatus::kTimeout);
  CHECK(deaf.bus_state() == CanBusState::kErrorActive);
}

// SO_RXQ_OVFL reports the socket's drop count with the next frame queued
// after the drops, so a marker frame follows the burst.
TEST(SocketCanHil, KernelQueueOverflowIsCountedAsDropped) {
  SocketCanPort small;
  SocketCanConfig config;
  config.receive_buffer_bytes = 4096;  // a handful of frames
  CHECK(small.open(vcan.c_name(), config) == CanStatus::kOk);
  constexpr int kBurst = 2000;
  for (int i = 0; i < kBurst; ++i) {
    CHECK(port.send(data_frame(0x181, {static_cast<std::uint8_t>(i)}), kWait_ns) == CanStatus::kOk);
  }
  CanFrame f;
  std::uint64_t received = 0;
  while (small.receive(f, 100'000'000) == CanStatus::kOk) ++received;
  CHECK(port.send(data_frame(0x7FF, {0xEE}), kWait_ns) == CanStatus::kOk);  // marker
  CHECK(small.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x7FF, f.id);
  ++received;
  CHECK(received < kBurst);
  UNSIGNED_LONGS_EQUAL(kBurst + 1, received + small.counters().rx_dropped);
}

TEST(SocketCanHil, InterfaceThatVanishesGivesDownAndIsReopenedWhenBack) {
  vcan.remove();
  CanFrame f;
  CHECK(port.receive(f, 300'000'000) == CanStatus::kInterfaceDown);
  CHECK(port.bus_state() == CanBusState::kDown);
  CHECK(port.send(data_frame(0x10, {1}), 0) == CanStatus::kInterfaceDown);
  vcan.recreate();
  // Reopened within the retry interval, then traffic flows again.
  CHECK(port.receive(f, 300'000'000) == CanStatus::kTimeout);
  CHECK(port.bus_state() == CanBusState::kErrorActive);
  UNSIGNED_LONGS_EQUAL(1, port.counters().reopens);
  cansend(vcan.name(), "181#AA");
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0xAA, f.data[0]);
}

TEST(SocketCanHil, InterfaceSetDownAndUpIsReopened) {
  vcan.set_up(false);
  CanFrame f;
  CHECK(port.send(data_frame(0x10, {1}), 0) == CanStatus::kInterfaceDown);
  CHECK(port.bus_state() == CanBusState::kDown);
  vcan.set_up(true);
  CHECK(port.receive(f, 300'000'000) == CanStatus::kTimeout);
  CHECK(port.bus_state() == CanBusState::kErrorActive);
  CHECK(port.send(data_frame(0x10, {2}), kWait_ns) == CanStatus::kOk);
}

TEST(SocketCanHil, FiltersSurviveAReopen) {
  const CanFilter only[] = {{0x181, 0x7FF}};
  CHECK(port.set_filters(only, 1) == CanStatus::kOk);
  vcan.remove();
  vcan.recreate();
  CanFrame f;
  CHECK(port.receive(f, 300'000'000) == CanStatus::kTimeout);  // reopens
  cansend(vcan.name(), "182#01");
  cansend(vcan.name(), "181#02");
  CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
  UNSIGNED_LONGS_EQUAL(0x181, f.id);
}

TEST(SocketCanHil, SendReceiveAndErrorFramesDoNotAllocate) {
  SocketCanPort other;
  CHECK(other.open(vcan.c_name()) == CanStatus::kOk);
  cansend(vcan.name(), "20000040#0000000000000000");  // waits in the queue (starting cansend allocates)
  CanFrame f = data_frame(0x181, {1, 2, 3, 4, 5, 6, 7, 8});
  bool all_ok = true;
  coopnav::test::CountAllocations counting;
  all_ok &= other.receive(f, kWait_ns) == CanStatus::kOk && f.is_error();
  for (int i = 0; i < 100; ++i) {
    all_ok &= port.send(f.is_error() ? data_frame(0x181, {1}) : f, kWait_ns) == CanStatus::kOk;
    all_ok &= other.receive(f, kWait_ns) == CanStatus::kOk;
  }
  all_ok &= other.receive(f, 1'000'000) == CanStatus::kTimeout;
  (void)other.counters();
  const coopnav::test::AllocationCounts counted = counting.stop();
  CHECK(all_ok);
  UNSIGNED_LONGLONGS_EQUAL(0, counted.total());
}

TEST_GROUP(SocketCanHilOpen){};

TEST(SocketCanHilOpen, PortOpenedBeforeTheInterfaceExistsStartsWorkingWhenItAppears) {
  std::string name;
  SocketCanPort port;
  {
    VcanInterface probe;  // to learn a free name, then remove it
    name = probe.name();
    probe.remove();
    CHECK(port.open(name.c_str()) == CanStatus::kInterfaceDown);
    probe.recreate();
    CanFrame f;
    CHECK(port.receive(f, 300'000'000) == CanStatus::kTimeout);
    CHECK(port.bus_state() == CanBusState::kErrorActive);
    cansend(name, "101#0102");
    CHECK(port.receive(f, kWait_ns) == CanStatus::kOk);
    UNSIGNED_LONGS_EQUAL(0x101, f.id);
  }
}
