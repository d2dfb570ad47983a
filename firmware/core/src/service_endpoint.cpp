// The application's BOOT_* service; see service_endpoint.hpp.
#include "coopnav/firmware/core/service_endpoint.hpp"

#include <cstring>

#include "coopnav/protocol.hpp"

namespace coopnav::firmware {
namespace {

using proto::BootOpcode;
using proto::BootStatus;

constexpr std::uint8_t st(BootStatus s) noexcept { return static_cast<std::uint8_t>(s); }

std::uint8_t from_access(ConfigAccessStatus status) noexcept {
  switch (status) {
    case ConfigAccessStatus::kOk: return st(BootStatus::kOk);
    case ConfigAccessStatus::kUnknownKey: return st(BootStatus::kUnknownKey);
    case ConfigAccessStatus::kBadValue: return st(BootStatus::kBadValue);
    case ConfigAccessStatus::kIoError: break;
  }
  return st(BootStatus::kFlashError);
}

std::uint32_t bits_of(float value) noexcept {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

float float_of(std::uint32_t bits) noexcept {
  float value = 0.0F;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

}  // namespace

void ServiceEndpoint::handle(const CanFrame& frame, std::uint64_t uptime_ms, std::uint8_t error_flags) noexcept {
  proto::BootDiscover discover;
  if (decode(frame, discover) == proto::DecodeStatus::kOk) {
    send_identity(uptime_ms, error_flags);
    return;
  }
  proto::BootCommand cmd;
  std::uint8_t node = 0;
  if (decode(frame, cmd, node) != proto::DecodeStatus::kOk || node != node_id_) return;
  const auto code = static_cast<std::uint8_t>(cmd.opcode);
  switch (cmd.opcode) {
    case BootOpcode::kIdentify: send_identity(uptime_ms, error_flags); return;
    case BootOpcode::kEnterBootloader:
      respond(code, st(BootStatus::kOk), 0, 0);
      request_ = ServiceRequest::kEnterBootloader;
      return;
    case BootOpcode::kReset:
      respond(code, st(BootStatus::kOk), 0, 0);
      request_ = ServiceRequest::kReset;
      return;
    default: break;
  }
  if (config_ == nullptr) return respond(code, st(BootStatus::kNotSupported), cmd.param, 0);
  switch (cmd.opcode) {
    case BootOpcode::kConfigGet: {
      float value = 0.0F;
      const ConfigAccessStatus status = config_->get(cmd.param, value);
      return respond(code, from_access(status), cmd.param, status == ConfigAccessStatus::kOk ? bits_of(value) : 0);
    }
    case BootOpcode::kConfigSet:
      return respond(code, from_access(config_->set(cmd.param, float_of(cmd.value))), cmd.param, cmd.value);
    case BootOpcode::kConfigSave: return respond(code, from_access(config_->save()), 0, 0);
    case BootOpcode::kConfigDefaults: config_->restore_defaults(); return respond(code, st(BootStatus::kOk), 0, 0);
    default: return respond(code, st(BootStatus::kNotSupported), 0, 0);
  }
}

void ServiceEndpoint::send_identity(std::uint64_t uptime_ms, std::uint8_t error_flags) noexcept {
  proto::BootIdentity identity;
  identity.board_type = static_cast<proto::BootBoardType>(identity_.board_type);
  identity.mode = proto::BootMode::kApplication;
  identity.app_valid = 1;  // it runs
  identity.session_open = 0;
  identity.config_state = static_cast<proto::BootConfigState>(identity_.config_state);
  identity.error_flags = static_cast<std::uint8_t>(error_flags & proto::BoardErrorFlags::kAll);
  identity.firmware_major = identity_.firmware_major;
  identity.firmware_minor = identity_.firmware_minor;
  identity.bootloader_version = identity_.bootloader_version;
  identity.app_length = identity_.app_length;
  CanFrame frame;
  if (encode(identity, node_id_, frame) == proto::EncodeStatus::kOk) can_.send(frame, 0);
  proto::BootIdentityExt ext;
  ext.git_hash = identity_.git_hash;
  ext.uptime_ms = static_cast<std::uint32_t>(uptime_ms);
  if (encode(ext, node_id_, frame) == proto::EncodeStatus::kOk) can_.send(frame, 0);
}

void ServiceEndpoint::respond(std::uint8_t opcode, std::uint8_t status, std::uint16_t param,
                              std::uint32_t value) noexcept {
  proto::BootResponse response;
  response.opcode = static_cast<BootOpcode>(opcode);
  response.status = static_cast<BootStatus>(status);
  response.param = param;
  response.value = value;
  CanFrame frame;
  if (encode(response, node_id_, frame) == proto::EncodeStatus::kOk) can_.send(frame, 0);
}

}  // namespace coopnav::firmware
