// coopnav/boot/boot_client.hpp — the host side of the BOOT_* protocol
// (protocols/coopnav.dbc, docs/firmware.md "Bootloader") on any CanPort:
// discovery, identity, the update (open, erase, blocks with CRC and retries,
// verify, boot), read back, and the application's configuration commands.
//
// Tool code, not the real-time loop: calls block for their timeouts and
// allocate. One client = one session token; a second client (another host)
// on the same node gets BUSY from the board. Filters on the port are set to
// the BOOT_* board-to-host ids, so the boards' normal traffic is dropped by
// the kernel and cannot crowd out the answers.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "coopnav/boot/app_image.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::boot {

struct NodeIdentity {
  std::uint8_t node = 0;
  std::uint8_t board_type = kBoardUnknown;
  bool in_bootloader = false;
  bool app_valid = false;
  bool session_open = false;
  std::uint8_t config_state = 0;  // BootConfigState
  std::uint8_t error_flags = 0;
  std::uint8_t firmware_major = 0;
  std::uint8_t firmware_minor = 0;
  std::uint8_t bootloader_version = 0;
  std::uint32_t app_length = 0;
  std::uint32_t git_hash = 0;
  double uptime_s = 0.0;
  bool has_ext = false;  // BOOT_IDENTITY_EXT received
};

struct Response {
  std::uint8_t opcode = 0;
  std::uint8_t status = 0;  // BootStatus
  std::uint16_t param = 0;
  std::uint32_t value = 0;
};

struct FlashStats {
  std::uint32_t blocks = 0;
  std::uint32_t data_frames = 0;
  std::uint32_t block_retries = 0;
  double erase_s = 0.0;
  double transfer_s = 0.0;
  double total_s = 0.0;
};

// Progress: bytes written so far, total bytes.
using Progress = std::function<void(std::uint32_t, std::uint32_t)>;

class BootClient {
 public:
  // `session`: this host's token (1..65535), e.g. from the process id.
  BootClient(CanPort& port, std::uint16_t session);

  // Every node answering one broadcast BOOT_DISCOVER (sent twice) within
  // `window`, sorted by node. `hold` keeps bootloaders in their start window.
  std::vector<NodeIdentity> discover(std::chrono::milliseconds window, bool hold = false);
  std::optional<NodeIdentity> identify(std::uint8_t node, std::chrono::milliseconds timeout);

  // One command and its answer (nullopt on timeout after `attempts`).
  std::optional<Response> command(std::uint8_t node, std::uint8_t opcode, std::uint8_t param, std::uint32_t value,
                                  std::chrono::milliseconds timeout, int attempts = 3);

  // The whole update of `image` (already checked with check_image()) onto
  // `node`: enters the bootloader if the node runs its application, opens a
  // session, erases, writes every block (retrying a NACKed or unanswered
  // block up to `block_attempts` times), verifies the image CRC and, if
  // `boot`, starts the application. Throws std::runtime_error with the reason.
  FlashStats flash(std::uint8_t node, const AppImage& image, bool boot, const Progress& progress,
                   int block_attempts = 8);
  // Reads block `block` back; throws on a refused or incomplete read.
  std::vector<std::uint8_t> read_block(std::uint8_t node, std::uint32_t block);

  std::uint16_t session() const noexcept { return session_; }

  // How long to wait for answers (tests on a direct link shorten them).
  struct Timeouts {
    std::chrono::milliseconds response{500};
    std::chrono::milliseconds block{1000};
    std::chrono::milliseconds erase{15000};
  } timeouts;

  // Test hook: how many copies of a frame to send (0 drops it, 2 repeats it).
  std::function<int(const CanFrame&)> send_copies;

 private:
  void send(const CanFrame& frame);
  void send_one(const CanFrame& frame);
  bool receive(CanFrame& frame, std::chrono::steady_clock::time_point deadline);
  std::optional<Response> wait_response(std::uint8_t node, std::uint8_t opcode,
                                        std::chrono::steady_clock::time_point deadline);
  void send_block(std::uint8_t node, const AppImage& image, std::uint32_t block);
  void enter_bootloader(std::uint8_t node);

  CanPort& port_;
  std::uint16_t session_;
};

// BootStatus as text ("BUSY", ...).
const char* status_name(std::uint8_t status) noexcept;

}  // namespace coopnav::boot
