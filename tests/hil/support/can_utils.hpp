// tests/hil/support/can_utils.hpp — can-utils (candump, cansend) as the
// judges of HIL tests: run cansend, run candump in log format (-L) and parse
// what it printed. Test support code: allocates, throws on set-up failures.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace coopnav::hil {

// One line of `candump -L`: "(1700000000.123456) vcan0 123#DEADBEEF".
struct LoggedFrame {
  double t_s = 0.0;  // candump's timestamp: the kernel's receive time, CLOCK_REALTIME seconds
  std::string interface;
  std::uint32_t id = 0;   // without flag bits
  bool extended = false;  // 8 hex digits
  bool remote = false;    // "#R"
  bool error = false;     // CAN_ERR_FLAG in the 8-digit id
  std::vector<std::uint8_t> data;
};

// Parses every well-formed candump -L line of `text` (others are skipped).
std::vector<LoggedFrame> parse_candump_log(const std::string& text);

// `cansend <iface> <frame>`, e.g. cansend(iface, "123#DEADBEEF"); throws
// when cansend fails.
void cansend(const std::string& interface, const std::string& frame);

// Number of CAN receivers the kernel has registered on `interface`
// (/proc/net/can/rcvlist_*), to know when a started candump is listening.
int can_receiver_count(const std::string& interface);

// A running `candump -L <iface>[,filters]`; ready once its socket is open.
class Candump {
 public:
  // `filters`: candump filter syntax after the interface ("123:7FF,#FFFFFFFF"), or "".
  // Waits until candump's socket is registered (throws after `ready_timeout`).
  explicit Candump(const std::string& interface, const std::string& filters = "",
                   std::chrono::milliseconds ready_timeout = std::chrono::seconds(10));
  // Waits until at least `count` frames were printed (false on timeout).
  bool wait_for_frames(std::size_t count, std::chrono::milliseconds timeout);
  // Frames printed so far.
  std::vector<LoggedFrame> frames();
  // Stops candump (SIGINT) and returns everything it printed.
  std::vector<LoggedFrame> stop();

 private:
  std::unique_ptr<ChildProcess> child_;
};

}  // namespace coopnav::hil
