// coopnav/firmware/core/service_endpoint.hpp — the application's side of the
// BOOT_* protocol (protocols/coopnav.dbc): it answers BOOT_DISCOVER and
// IDENTIFY with the board's identity, takes ENTER_BOOTLOADER and RESET as
// requests for the port (which sets the bootloader's RAM flag and resets),
// and serves CONFIG_GET/SET/SAVE/DEFAULTS through a ConfigAccess. Everything
// else (OPEN, ERASE, ...) is answered NOT_SUPPORTED: updates are the
// bootloader's.
//
// BoardBase hands it the frames classify_frame() marks RxKind::kService.
// Memory: a few bytes of state; handle() is O(1) except CONFIG_SAVE (a
// ConfigStore write, which blocks: provisioning only, never while driving).
#pragma once

#include <cstdint>

#include "coopnav/firmware/core/config_access.hpp"
#include "coopnav/shared/boot_image.hpp"
#include "coopnav/shared/can_frame.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::firmware {

struct ServiceIdentity {
  std::uint8_t board_type = boot::kBoardUnknown;
  std::uint8_t firmware_major = 0;
  std::uint8_t firmware_minor = 0;
  std::uint8_t bootloader_version = boot::kBootloaderVersion;
  std::uint32_t git_hash = 0;
  std::uint32_t app_length = 0;
  ConfigPageState config_state = ConfigPageState::kDefaults;
};

enum class ServiceRequest : std::uint8_t { kNone = 0, kEnterBootloader, kReset };

class ServiceEndpoint {
 public:
  // `config` may be null (no configuration over CAN: CONFIG_* -> NOT_SUPPORTED).
  ServiceEndpoint(CanPort& can, std::uint8_t node_id, const ServiceIdentity& identity, ConfigAccess* config) noexcept
      : can_(can), node_id_(node_id), identity_(identity), config_(config) {}

  void handle(const CanFrame& frame, std::uint64_t uptime_ms, std::uint8_t error_flags) noexcept;
  ServiceRequest request() const noexcept { return request_; }

 private:
  void send_identity(std::uint64_t uptime_ms, std::uint8_t error_flags) noexcept;
  void respond(std::uint8_t opcode, std::uint8_t status, std::uint16_t param, std::uint32_t value) noexcept;

  CanPort& can_;
  std::uint8_t node_id_;
  ServiceIdentity identity_;
  ConfigAccess* config_;
  ServiceRequest request_ = ServiceRequest::kNone;
};

}  // namespace coopnav::firmware
