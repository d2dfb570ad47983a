#include "coopnav/sim/can_bridge.hpp"

#include "coopnav/can/socketcan_open.hpp"

namespace coopnav::sim {

CanBridge::CanBridge(const std::string& interface_name, CanPort& bus_node, std::uint64_t settle_ns)
    : socket_(can::open_socketcan(interface_name)), bus_node_(bus_node), settle_ns_(settle_ns) {}

int CanBridge::pump_to_bus() noexcept {
  CanFrame f;
  int n = 0;
  // The first receive may wait briefly: frames the host sent a moment ago.
  std::uint64_t wait_ns = settle_ns_;
  while (n < kMaxFramesPerPump && socket_->receive(f, wait_ns) == CanStatus::kOk) {
    wait_ns = 0;
    if (f.is_error()) continue;
    if (bus_node_.send(f, 0) != CanStatus::kOk) ++send_failures_;
    ++n;
  }
  return n;
}

int CanBridge::pump_from_bus() noexcept {
  CanFrame f;
  int n = 0;
  while (n < kMaxFramesPerPump && bus_node_.receive(f, 0) == CanStatus::kOk) {
    if (socket_->send(f, 1'000'000) != CanStatus::kOk) ++send_failures_;
    ++n;
  }
  return n;
}

}  // namespace coopnav::sim
