// The POSIX port's reset loop; see posix_bootloader.hpp.
#include "coopnav/bootloader/posix/posix_bootloader.hpp"

#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <thread>

#include "coopnav/bootloader/bootloader.hpp"
#include "coopnav/bootloader/posix/file_config_store.hpp"
#include "coopnav/bootloader/posix/file_flash.hpp"
#include "coopnav/firmware/core/config_access.hpp"
#include "coopnav/firmware/core/service_endpoint.hpp"
#include "coopnav/firmware/posix/board_runner.hpp"

namespace coopnav::bootloader::posix {
namespace {

using firmware::ConfigPageState;

std::uint64_t monotonic_ms() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000u + static_cast<std::uint64_t>(ts.tv_nsec) / 1'000'000u;
}

const char* page_state_name(ConfigPageState state) {
  switch (state) {
    case ConfigPageState::kStored: return "stored";
    case ConfigPageState::kCorruptDefaults: return "corrupt, defaults used";
    default: return "empty, defaults used";
  }
}

}  // namespace

const char* posix_boot_usage() noexcept {
  return "usage: coopnav-bootloader --type wheel|pan_tilt --can IFACE --flash FILE --config FILE\n"
         "                          [--node N] [--window-ms MS] [--watchdog-ms MS] [--stay] [--duration S]\n"
         "The board's bootloader on SocketCAN with a file-backed flash (created erased when missing)\n"
         "and configuration page. With a valid application and no host talking to it within\n"
         "--window-ms (default 500) of a reset it runs the native board core the image names\n"
         "(its emulated IWDG: --watchdog-ms, default 50).\n";
}

PosixBootOptions parse_posix_boot_options(int argc, char** argv, bool& help) {
  PosixBootOptions options;
  help = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      help = true;
    } else if (arg == "--type") {
      options.type = value();
      if (options.type != "wheel" && options.type != "pan_tilt") throw std::runtime_error("--type: wheel or pan_tilt");
    } else if (arg == "--can") {
      options.can = value();
    } else if (arg == "--node") {
      const int node = std::atoi(value().c_str());
      if (node < 1 || node > 3) throw std::runtime_error("--node: 1, 2 or 3");
      options.node = static_cast<std::uint8_t>(node);
    } else if (arg == "--flash") {
      options.flash_path = value();
    } else if (arg == "--config") {
      options.config_path = value();
    } else if (arg == "--window-ms") {
      options.window_ms = static_cast<std::uint32_t>(std::atol(value().c_str()));
    } else if (arg == "--watchdog-ms") {
      options.watchdog_ms = static_cast<std::uint32_t>(std::atol(value().c_str()));
    } else if (arg == "--stay") {
      options.stay = true;
    } else if (arg == "--duration") {
      options.duration_s = std::atof(value().c_str());
    } else {
      throw std::runtime_error("unknown option " + arg + " (see --help)");
    }
  }
  if (!help && (options.flash_path.empty() || options.config_path.empty())) {
    throw std::runtime_error("--flash FILE and --config FILE are required");
  }
  return options;
}

int run_posix_bootloader(const PosixBootOptions& options, CanPort& port, std::atomic<bool>& stop) {
  const std::uint8_t board_type = options.type == "wheel" ? boot::kBoardWheel : boot::kBoardPanTilt;
  const std::uint64_t t0 = monotonic_ms();
  auto expired = [&] {
    return options.duration_s > 0.0 && static_cast<double>(monotonic_ms() - t0) >= options.duration_s * 1000.0;
  };
  bool ram_flag = options.stay;
  FileConfigStore store(options.config_path);
  while (!stop.load() && !expired()) {
    // Reset.
    FileFlash flash;
    if (!flash.open(options.flash_path)) throw std::runtime_error("cannot open the flash file " + options.flash_path);
    ConfigPageState page = ConfigPageState::kDefaults;
    const firmware::WheelConfig wheel_config = firmware::load_or_defaults<firmware::WheelConfig>(store, page);
    ConfigPageState pan_tilt_page = ConfigPageState::kDefaults;
    const firmware::PanTiltConfig pan_tilt_config =
        firmware::load_or_defaults<firmware::PanTiltConfig>(store, pan_tilt_page);
    if (board_type == boot::kBoardPanTilt) page = pan_tilt_page;
    std::uint8_t node = options.node;
    if (page == ConfigPageState::kStored && board_type == boot::kBoardWheel) node = wheel_config.node_id;
    BootloaderConfig config;
    config.node_id = node;
    config.board_type = board_type;
    config.config_state = static_cast<std::uint8_t>(page);
    config.window_ms = options.window_ms;
    Bootloader bootloader(port, flash, config);
    bootloader.start(ram_flag, static_cast<std::uint32_t>(monotonic_ms()));
    std::fprintf(stderr, "coopnav-bootloader: node %u, application %s%s; configuration page %s\n",
                 static_cast<unsigned>(node), bootloader.app_valid() ? "valid" : "absent or invalid",
                 ram_flag ? ", asked to stay" : "", page_state_name(page));
    ram_flag = false;
    while (bootloader.action() == BootAction::kStay && !stop.load() && !expired()) {
      CanFrame frame;
      if (port.receive(frame, 5'000'000) == CanStatus::kOk) {
        bootloader.handle(frame, static_cast<std::uint32_t>(monotonic_ms()));
      }
      bootloader.poll(static_cast<std::uint32_t>(monotonic_ms()));
    }
    if (stop.load() || expired()) break;
    if (bootloader.action() == BootAction::kReset) continue;
    // Boot: the native board core the image's identity names.
    const boot::MetadataRecord meta = bootloader.metadata();
    if (meta.identity.board_type != board_type) {
      std::fprintf(stderr, "coopnav-bootloader: the image is for another board type; staying\n");
      ram_flag = true;
      continue;
    }
    firmware::posix::BoardOptions board;
    board.type =
        board_type == boot::kBoardWheel ? firmware::posix::BoardType::kWheel : firmware::posix::BoardType::kPanTilt;
    board.can = options.can;
    board.watchdog_ms = options.watchdog_ms;
    board.wheel = wheel_config;
    board.pan_tilt = pan_tilt_config;
    if (page != ConfigPageState::kStored) {
      board.wheel.node_id = node;
      board.pan_tilt.node_id = node;
    }
    firmware::WheelConfigAccess wheel_access(store, wheel_config);
    firmware::PanTiltConfigAccess pan_tilt_access(store, pan_tilt_config);
    firmware::ConfigAccess* access = board_type == boot::kBoardWheel
                                         ? static_cast<firmware::ConfigAccess*>(&wheel_access)
                                         : static_cast<firmware::ConfigAccess*>(&pan_tilt_access);
    firmware::ServiceIdentity identity;
    identity.board_type = board_type;
    identity.firmware_major = meta.identity.firmware_major;
    identity.firmware_minor = meta.identity.firmware_minor;
    identity.git_hash = meta.identity.git_hash;
    identity.app_length = meta.length;
    identity.config_state = page;
    firmware::ServiceEndpoint service(port, node, identity, access);
    std::fprintf(stderr, "coopnav-bootloader: booting the %s application %u.%u (%08x)\n",
                 board_type == boot::kBoardWheel ? "wheel" : "pan-tilt",
                 static_cast<unsigned>(meta.identity.firmware_major),
                 static_cast<unsigned>(meta.identity.firmware_minor), static_cast<unsigned>(meta.identity.git_hash));
    {
      firmware::posix::BoardRunner runner(board, port);
      runner.attach_service(&service);
      // run() returns on a service request; SIGTERM and --duration stop it from here.
      std::atomic<bool> finished{false};
      std::thread watcher([&] {
        while (!finished.load()) {
          if (stop.load() || expired()) runner.request_stop();
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
      });
      runner.run(0.0);
      finished.store(true);
      watcher.join();
    }
    if (service.request() == firmware::ServiceRequest::kNone) break;  // stopped
    ram_flag = service.request() == firmware::ServiceRequest::kEnterBootloader;
    std::fprintf(stderr, "coopnav-bootloader: application reset (%s)\n", ram_flag ? "enter bootloader" : "reset");
  }
  return 0;
}

}  // namespace coopnav::bootloader::posix
