// coopnav/bootloader/bootloader.hpp — the platform-independent bootloader:
// the start-up decision and the CAN update protocol (protocols/coopnav.dbc,
// BOOT_* messages, docs/firmware.md "Bootloader").
//
// A port constructs it with its CAN port and flash, calls start() once after
// reset, then poll() in its main loop until action() asks to boot the
// application or to reset. The core never erases or programs outside the
// Flash region (which excludes the bootloader's own pages), erases the
// metadata page before anything else and writes the metadata record only
// after every block was written and read back and the whole image's CRC-32
// matched, so a cut at any byte leaves no valid application.
//
// Memory: one 224-byte block buffer and a few dozen bytes of state, inline;
// no heap. poll() handles at most kMaxFramesPerPoll frames, each O(1) except
// ERASE (the erased pages), BOOT_BLOCK (224 bytes programmed and read back),
// VERIFY and READ_BLOCK (O(image) flash reads). Not real-time code.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/bootloader/app_check.hpp"
#include "coopnav/bootloader/flash.hpp"
#include "coopnav/shared/boot_image.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::bootloader {

struct BootloaderConfig {
  std::uint8_t node_id = 1;                     // 1..3, the BOOT_* family member
  std::uint8_t board_type = boot::kBoardWheel;  // the hardware's board type
  std::uint8_t config_state = 0;                // BootConfigState of the configuration page
  std::uint32_t window_ms = 500;                // stay this long after reset for a host
  std::uint32_t session_timeout_ms = 3000;      // a silent session expires after this
};

enum class BootAction : std::uint8_t {
  kStay = 0,  // keep polling
  kBoot,      // start the application (valid, no host asked to stay)
  kReset,     // the host asked for a reset
};

class Bootloader {
 public:
  static constexpr std::size_t kMaxFramesPerPoll = 64;

  Bootloader(CanPort& can, Flash& flash, const BootloaderConfig& config) noexcept;

  // After reset: `stay_requested` is the application's RAM flag (it asked to
  // enter the bootloader). Checks the application; sets the CAN filters.
  void start(bool stay_requested, std::uint32_t now_ms) noexcept;
  // Handles received frames and the start-up window.
  void poll(std::uint32_t now_ms) noexcept;
  // Handles one frame (poll() calls it; tests may call it directly).
  void handle(const CanFrame& frame, std::uint32_t now_ms) noexcept;

  BootAction action() const noexcept { return action_; }
  bool app_valid() const noexcept { return app_.valid; }
  const boot::MetadataRecord& metadata() const noexcept { return app_.metadata; }
  bool staying() const noexcept { return stay_; }
  bool session_open(std::uint32_t now_ms) const noexcept;
  std::uint32_t blocks_written() const noexcept { return next_block_; }
  std::uint32_t frames_handled() const noexcept { return frames_; }

 private:
  void on_discover(const CanFrame& frame, std::uint32_t now_ms) noexcept;
  void on_command(const CanFrame& frame, std::uint32_t now_ms) noexcept;
  void on_data(const CanFrame& frame, std::uint32_t now_ms) noexcept;
  void on_block(const CanFrame& frame, std::uint32_t now_ms) noexcept;
  void send_identity(std::uint32_t now_ms) noexcept;
  void respond(std::uint8_t opcode, std::uint8_t status, std::uint16_t param, std::uint32_t value) noexcept;
  void send_frame(const CanFrame& frame) noexcept;
  std::uint8_t do_erase(std::uint32_t& erased) noexcept;
  std::uint8_t do_verify(std::uint32_t image_crc) noexcept;
  void do_read_block(std::uint32_t block) noexcept;
  std::uint8_t write_block(std::uint32_t block, std::uint32_t length, std::uint32_t crc) noexcept;
  std::uint32_t block_length(std::uint32_t block) const noexcept;
  void reset_block() noexcept;

  CanPort& can_;
  Flash& flash_;
  BootloaderConfig config_;
  AppCheck app_{};
  BootAction action_ = BootAction::kStay;
  bool stay_ = false;
  std::uint32_t start_ms_ = 0;
  // Session.
  std::uint16_t session_ = 0;  // 0: none
  std::uint32_t session_seen_ms_ = 0;
  std::uint32_t image_length_ = 0;
  bool erased_ = false;
  std::uint32_t next_block_ = 0;
  // Block being received.
  std::uint8_t block_[boot::kBlockSize] = {};
  std::uint32_t block_frames_ = 0;
  bool block_broken_ = false;
  std::uint32_t frames_ = 0;
};

}  // namespace coopnav::bootloader
