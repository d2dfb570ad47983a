// coopnav/bootloader/posix/posix_bootloader.hpp — the POSIX port's "chip":
// reset -> bootloader core (file-backed flash) -> application -> reset ...
// The application is the native board core (coopnav_board_posix) of the type
// the flashed image's identity names, with the configuration page loaded
// (stored, or defaults when the page is empty or corrupt); ENTER_BOOTLOADER
// sets the "RAM flag" (a variable that survives only this emulated reset) and
// RESET clears it. A SIGKILL of the process is a power cut.
//
// Start-up and tool code (allocates, throws std::runtime_error on bad options).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "coopnav/shared/can_port.hpp"

namespace coopnav::bootloader::posix {

struct PosixBootOptions {
  std::string type = "wheel";  // the hardware: wheel | pan_tilt
  std::string can = "vcan0";
  std::uint8_t node = 1;  // used until a stored configuration names another
  std::string flash_path;
  std::string config_path;
  std::uint32_t window_ms = 500;
  std::uint32_t watchdog_ms = 50;  // the application's emulated IWDG
  bool stay = false;               // start as if the application had set the RAM flag
  double duration_s = 0.0;         // 0: until SIGTERM
};

PosixBootOptions parse_posix_boot_options(int argc, char** argv, bool& help);
const char* posix_boot_usage() noexcept;

// Runs until `stop` (or duration). Prints one line per transition on stderr.
int run_posix_bootloader(const PosixBootOptions& options, CanPort& port, std::atomic<bool>& stop);

}  // namespace coopnav::bootloader::posix
