// SocketCanPort behaviour that needs no CAN interface (the kernel-side
// behaviour is tested on vcan in tests/hil/).
#include <CppUTest/TestHarness.h>

#include <stdexcept>

#include "coopnav/can/socketcan_open.hpp"
#include "coopnav/can/socketcan_port.hpp"

using coopnav::CanBusState;
using coopnav::CanFrame;
using coopnav::CanStatus;
using coopnav::can::SocketCanPort;

TEST_GROUP(SocketCanPortOffline) { SocketCanPort port; };

TEST(SocketCanPortOffline, UnopenedPortIsDownAndCountsRefusedSends) {
  CHECK(port.bus_state() == CanBusState::kDown);
  CanFrame f;
  f.id = 0x10;
  CHECK(port.send(f, 0) == CanStatus::kInterfaceDown);
  UNSIGNED_LONGS_EQUAL(1, port.counters().tx_dropped);
  CHECK(port.receive(f, 0) == CanStatus::kInterfaceDown);
  LONGS_EQUAL(-1, port.native_handle());
}

TEST(SocketCanPortOffline, BadInterfaceNamesAreRefused) {
  CHECK(port.open("") == CanStatus::kInvalidArgument);
  CHECK(port.open("a_name_longer_than_15") == CanStatus::kInvalidArgument);
  CHECK(port.open(nullptr) == CanStatus::kInvalidArgument);
}

TEST(SocketCanPortOffline, AbsentInterfaceIsDownNotAnError) {
  // No interface has this name, whether or not the kernel has CAN.
  const CanStatus status = port.open("cnvnosuchif0");
  CHECK(status == CanStatus::kInterfaceDown);
  CHECK(port.bus_state() == CanBusState::kDown);
  CanFrame f;
  CHECK(port.receive(f, 1'000'000) == CanStatus::kInterfaceDown);  // waits, retries, gives up
}

TEST(SocketCanPortOffline, InvalidFrameIsRefusedBeforeAnySystemCall) {
  CanFrame f;
  f.dlc = 9;
  CHECK(port.send(f, 0) == CanStatus::kInvalidArgument);
  UNSIGNED_LONGS_EQUAL(0, port.counters().tx_dropped);
}

TEST(SocketCanPortOffline, TooManyFiltersAreRefused) {
  coopnav::CanFilter many[coopnav::CanPort::kMaxFilters + 1] = {};
  CHECK(port.set_filters(many, coopnav::CanPort::kMaxFilters + 1) == CanStatus::kInvalidArgument);
  CHECK(port.set_filters(many, 2) == CanStatus::kOk);  // kept until the interface opens
}

TEST(SocketCanPortOffline, OpenerExplainsAnAbsentInterface) {
  try {
    (void)coopnav::can::open_socketcan("cnvnosuchif0");
    FAIL("open_socketcan did not throw");
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    CHECK(message.find("ip link add dev cnvnosuchif0 type vcan") != std::string::npos);
    CHECK(message.find("bitrate 1000000") != std::string::npos);
  }
}

TEST(SocketCanPortOffline, OpenerCanWaitForTheInterface) {
  const auto waiting = coopnav::can::open_socketcan("cnvnosuchif0", {}, coopnav::can::MissingInterface::kWait);
  CHECK(waiting != nullptr);
  CHECK(waiting->bus_state() == CanBusState::kDown);
}
