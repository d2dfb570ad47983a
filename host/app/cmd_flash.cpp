// `coopnav flash --can IFACE --node N FILE`: update a board's application
// over CAN through its bootloader (docs/firmware.md, "Bootloader").
#include <unistd.h>

#include <cstdio>
#include <string>

#include "command.hpp"
#include "coopnav/boot/app_image.hpp"
#include "coopnav/boot/boot_client.hpp"
#include "coopnav/can/socketcan_open.hpp"

namespace {

using namespace coopnav;

void draw_progress(std::uint32_t done, std::uint32_t total) {
  const int width = 40;
  const int filled = total == 0 ? width : static_cast<int>(static_cast<std::uint64_t>(done) * width / total);
  std::fprintf(stderr, "\r[%.*s%*s] %5u / %u bytes", filled, "########################################", width - filled,
               "", done, total);
  if (done == total) std::fputc('\n', stderr);
}

int flash_main(int argc, char** argv) {
  std::string iface, file;
  int node = 0;
  bool boot_after = true, read_back = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--can" && i + 1 < argc) {
      iface = argv[++i];
    } else if (arg == "--node" && i + 1 < argc) {
      node = std::atoi(argv[++i]);
    } else if (arg == "--no-boot") {
      boot_after = false;
    } else if (arg == "--read-back") {
      read_back = true;
    } else if (arg == "--help" || arg == "-h") {
      std::puts(
          "usage: coopnav flash --can IFACE --node N [--no-boot] [--read-back] FILE\n"
          "Writes FILE (ELF or binary linked at 0x08002000) into node N's application area through\n"
          "its bootloader: checks the image against the board first (board type, size, link\n"
          "address), then erase, blocks with CRC and retries, verify, boot. --read-back reads every\n"
          "block back and compares it before booting.");
      return app::kExitDone;
    } else if (!arg.empty() && arg[0] == '-') {
      throw app::UsageError("coopnav flash: unknown option '" + arg + "' (see --help)");
    } else {
      file = arg;
    }
  }
  if (iface.empty() || file.empty() || node < 1 || node > 3) {
    throw app::UsageError("coopnav flash: --can IFACE, --node 1..3 and FILE are required");
  }
  boot::AppImage image;
  try {
    image = boot::load_image(file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopnav flash: error: %s\n", e.what());
    return app::kExitCannotStart;
  }
  std::unique_ptr<can::SocketCanPort> port;
  try {
    port = can::open_socketcan(iface);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopnav flash: error: %s\n", e.what());
    return app::kExitCannotStart;
  }
  boot::BootClient client(*port, static_cast<std::uint16_t>(::getpid()));
  const auto n = static_cast<std::uint8_t>(node);
  const auto identity = client.identify(n, std::chrono::milliseconds(900));
  if (!identity) {
    std::fprintf(stderr, "coopnav flash: error: node %d does not answer on %s\n", node, iface.c_str());
    return app::kExitFailed;
  }
  // Every check before anything on the board is touched.
  const std::string refusal = boot::check_image(image, identity->board_type);
  if (!refusal.empty()) {
    std::fprintf(stderr, "coopnav flash: refused, nothing erased: %s: %s\n", file.c_str(), refusal.c_str());
    return app::kExitCannotStart;
  }
  std::fprintf(stderr, "coopnav flash: node %d (%s, %s), image %s %u.%u, %zu bytes\n", node,
               boot::board_type_name(identity->board_type), identity->in_bootloader ? "bootloader" : "application",
               boot::board_type_name(image.identity.board_type), image.identity.firmware_major,
               image.identity.firmware_minor, image.bytes.size());
  try {
    const boot::FlashStats stats = client.flash(n, image, false, draw_progress);
    if (read_back) {
      const std::uint32_t blocks =
          (static_cast<std::uint32_t>(image.bytes.size()) + boot::kBlockSize - 1) / boot::kBlockSize;
      for (std::uint32_t b = 0; b < blocks; ++b) {
        const auto bytes = client.read_block(n, b);
        if (!std::equal(bytes.begin(), bytes.end(), image.bytes.begin() + b * boot::kBlockSize)) {
          throw std::runtime_error("read back: block " + std::to_string(b) + " differs");
        }
      }
      std::fprintf(stderr, "coopnav flash: read back %u blocks: equal\n", blocks);
    }
    if (boot_after) {
      const auto booted = client.command(n, 5 /* BOOT */, 0, 0, std::chrono::milliseconds(500));
      if (!booted || booted->status != 0) throw std::runtime_error("boot refused");
    }
    const double fps = stats.transfer_s > 0 ? (stats.data_frames + stats.blocks * 2.0) / stats.transfer_s : 0.0;
    std::printf(
        "flashed %zu bytes in %u blocks (%u data frames, %u block retries): erase %.2f s, transfer %.2f s "
        "(%.0f frames/s), total %.2f s; verified%s\n",
        image.bytes.size(), stats.blocks, stats.data_frames, stats.block_retries, stats.erase_s, stats.transfer_s, fps,
        stats.total_s, boot_after ? ", booted" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\ncoopnav flash: error: %s\n", e.what());
    return app::kExitFailed;
  }
  return app::kExitDone;
}

const app::CommandRegistration kRegistration{
    {"flash", "update a board's firmware over CAN (ELF or binary; checked, erased, written, verified, booted)",
     &flash_main}};

}  // namespace
