// `coopnav boards --can IFACE`: every node on the bus and what it runs
// (BOOT_DISCOVER; docs/firmware.md, "Bootloader").
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "command.hpp"
#include "coopnav/boot/boot_client.hpp"
#include "coopnav/can/socketcan_open.hpp"

namespace {

using namespace coopnav;

const char* config_state_name(std::uint8_t state) {
  switch (state) {
    case 1: return "stored";
    case 2: return "CORRUPT (defaults)";
    default: return "defaults";
  }
}

int boards_main(int argc, char** argv) {
  std::string iface;
  int window_ms = 800;
  bool hold = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--can" && i + 1 < argc) {
      iface = argv[++i];
    } else if (arg == "--window-ms" && i + 1 < argc) {
      window_ms = std::atoi(argv[++i]);
    } else if (arg == "--hold") {
      hold = true;
    } else if (arg == "--help" || arg == "-h") {
      std::puts(
          "usage: coopnav boards --can IFACE [--window-ms MS] [--hold]\n"
          "Lists every node answering BOOT_DISCOVER within MS (default 800): board type, node id,\n"
          "mode, firmware version and git hash, bootloader version, application valid, uptime,\n"
          "configuration page, error flags. --hold keeps bootloaders in their start-up window.");
      return app::kExitDone;
    } else {
      throw app::UsageError("coopnav boards: unknown argument '" + arg + "' (see --help)");
    }
  }
  if (iface.empty()) throw app::UsageError("coopnav boards: --can IFACE is required");
  std::unique_ptr<can::SocketCanPort> port;
  try {
    port = can::open_socketcan(iface);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopnav boards: error: %s\n", e.what());
    return app::kExitCannotStart;
  }
  boot::BootClient client(*port, static_cast<std::uint16_t>(::getpid()));
  const auto nodes = client.discover(std::chrono::milliseconds(window_ms), hold);
  std::printf("%-4s %-8s %-11s %-9s %-8s %-4s %-9s %-10s %-20s %s\n", "node", "board", "mode", "firmware", "git",
              "boot", "app", "uptime", "config", "errors");
  for (const boot::NodeIdentity& n : nodes) {
    char version[16], git[16], uptime[24];
    std::snprintf(version, sizeof(version), "%u.%u", n.firmware_major, n.firmware_minor);
    std::snprintf(git, sizeof(git), "%08x", n.git_hash);
    std::snprintf(uptime, sizeof(uptime), "%.1f s", n.uptime_s);
    std::printf("%-4u %-8s %-11s %-9s %-8s %-4u %-9s %-10s %-20s 0x%02x\n", n.node, boot::board_type_name(n.board_type),
                n.in_bootloader ? "bootloader" : "app", n.app_valid ? version : "-", n.app_valid ? git : "-",
                n.bootloader_version, n.app_valid ? "valid" : "INVALID", n.has_ext ? uptime : "?",
                config_state_name(n.config_state), n.error_flags);
  }
  std::printf("%zu node(s)\n", nodes.size());
  return nodes.empty() ? app::kExitFailed : app::kExitDone;
}

const app::CommandRegistration kRegistration{
    {"boards", "list the boards on the CAN bus (identity, firmware, bootloader, configuration)", &boards_main}};

}  // namespace
