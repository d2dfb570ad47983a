// coopnav-bootloader: the board's bootloader on SocketCAN (see --help).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>

#include "coopnav/bootloader/posix/posix_bootloader.hpp"
#include "coopnav/can/socketcan_port.hpp"

namespace {

std::atomic<bool> g_stop{false};

void on_stop_signal(int) { g_stop.store(true); }

}  // namespace

int main(int argc, char** argv) {
  using namespace coopnav;
  try {
    bool help = false;
    const auto options = bootloader::posix::parse_posix_boot_options(argc, argv, help);
    if (help) {
      std::fputs(bootloader::posix::posix_boot_usage(), stdout);
      return 0;
    }
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    auto port = std::make_unique<can::SocketCanPort>();
    if (port->open(options.can.c_str()) != CanStatus::kOk) {
      std::fprintf(stderr, "coopnav-bootloader: cannot open CAN interface '%s'\n", options.can.c_str());
      return 1;
    }
    return bootloader::posix::run_posix_bootloader(options, *port, g_stop);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "coopnav-bootloader: %s\n", error.what());
    return 1;
  }
}
