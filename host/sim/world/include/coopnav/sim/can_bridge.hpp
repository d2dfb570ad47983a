// coopnav/sim/can_bridge.hpp — puts the simulated boards on a real SocketCAN
// interface (`coopnav sim --can vcan0`): a SocketCAN socket on the interface
// and the world's host node of its in-process bus, frames copied both ways.
// The host loop opens its own socket on the interface; the kernel delivers
// the bridge's frames to it and its frames to the bridge (CAN_RAW loopback),
// so every frame between host and boards crosses SocketCAN, and candump on
// the interface sees the whole conversation.
//
// Memory: the socket, no heap after construction. pump_*() are noexcept,
// allocation free, bounded (kMaxFramesPerPump), non-blocking except for the
// short settle wait of pump_to_bus (settle_ns, for the kernel's softirq
// delivery of frames the host has just sent). World thread only.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "coopnav/can/socketcan_port.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::sim {

inline constexpr int kMaxFramesPerPump = 256;

class CanBridge {
 public:
  // Throws std::runtime_error (clear message) when the interface is missing.
  CanBridge(const std::string& interface_name, CanPort& bus_node, std::uint64_t settle_ns = 300'000);

  // Host -> boards: frames received on the interface sent on the bus.
  int pump_to_bus() noexcept;
  // Boards -> host: frames the bus delivered to the host node sent on the interface.
  int pump_from_bus() noexcept;
  std::uint64_t send_failures() const noexcept { return send_failures_; }

 private:
  std::unique_ptr<can::SocketCanPort> socket_;
  CanPort& bus_node_;
  std::uint64_t settle_ns_;
  std::uint64_t send_failures_ = 0;
};

}  // namespace coopnav::sim
