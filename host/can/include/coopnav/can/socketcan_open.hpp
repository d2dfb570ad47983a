// coopnav/can/socketcan_open.hpp — start-up helper (not real time): opens a
// SocketCanPort and turns a failure into a std::runtime_error whose message
// says what to do (create vcan0, bring can0 up, load the kernel module).
//
// Allocates (the port object, the message); call before the loop starts.
#pragma once

#include <memory>
#include <string>

#include "coopnav/can/socketcan_port.hpp"

namespace coopnav::can {

enum class MissingInterface : bool {
  kFail,  // absent or down interface: throw
  kWait,  // absent or down interface: return the port, it opens it when it is up
};

// Throws std::runtime_error on failure, e.g.
//   "CAN interface 'can0' is absent or down: bring it up with `ip link set can0
//    up type can bitrate 1000000 restart-ms 100` (or for a virtual bus:
//    `ip link add dev vcan0 type vcan && ip link set up vcan0`); see docs/can.md"
std::unique_ptr<SocketCanPort> open_socketcan(const std::string& interface_name, const SocketCanConfig& config = {},
                                              MissingInterface missing = MissingInterface::kFail);

}  // namespace coopnav::can
