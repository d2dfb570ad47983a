// Start-up helper: open a SocketCAN port or explain why not.
#include "coopnav/can/socketcan_open.hpp"

#include <cstring>
#include <stdexcept>

namespace coopnav::can {

std::unique_ptr<SocketCanPort> open_socketcan(const std::string& interface_name, const SocketCanConfig& config,
                                              MissingInterface missing) {
  auto port = std::make_unique<SocketCanPort>();
  const CanStatus status = port->open(interface_name.c_str(), config);
  switch (status) {
    case CanStatus::kOk: return port;
    case CanStatus::kInvalidArgument:
      throw std::runtime_error("CAN interface name '" + interface_name + "' is empty or longer than " +
                               std::to_string(SocketCanPort::kMaxInterfaceName) + " characters");
    case CanStatus::kInterfaceDown:
      if (missing == MissingInterface::kWait) return port;
      throw std::runtime_error("CAN interface '" + interface_name +
                               "' is absent or down: bring a real adapter up with `ip link set " + interface_name +
                               " up type can bitrate 1000000 restart-ms 100`, or make a virtual bus with "
                               "`ip link add dev " +
                               interface_name + " type vcan && ip link set up " + interface_name +
                               "`; see docs/can.md");
    default: break;
  }
  const int err = port->last_errno();
  throw std::runtime_error("cannot open a CAN_RAW socket on '" + interface_name + "': " + std::strerror(err) +
                           (err == EAFNOSUPPORT || err == EPROTONOSUPPORT
                                ? " (this kernel has no SocketCAN: `modprobe can-raw`, or run the HIL tests "
                                  "through tools/vcan-vm; see docs/can.md)"
                                : ""));
}

}  // namespace coopnav::can
