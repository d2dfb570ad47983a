// Board-side protocol I/O on the generated codec; see protocol_io.hpp.
#include "coopnav/firmware/core/protocol_io.hpp"

#include <cmath>

#include "coopnav/protocol.hpp"

namespace coopnav::firmware {
namespace {

// Ids 0x680-0x6FF are reserved for the bootloader (DBC comment): valid on the
// bus, not for the application.
constexpr std::uint32_t kBootloaderFirstId = 0x680u;
constexpr std::uint32_t kBootloaderLastId = 0x6FFu;
// Host-to-board id ranges the filters pass: functions 0x00-0x01 (system,
// host heartbeat) and 0x10-0x11 (commands), 32 ids each.
constexpr std::uint32_t kSystemRangeId = 0x000u;
constexpr std::uint32_t kCommandRangeId = 0x100u;
constexpr std::uint32_t kRangeMask = 0x7E0u;
// BOOT_DISCOVER (0x680) and BOOT_CMD for nodes 1-3 (0x681-0x683).
constexpr std::uint32_t kServiceMask = 0x7FCu;
static_assert((proto::BootCommand::kIds[2] & kServiceMask) == proto::BootDiscover::kId);

RxKind from_status(proto::DecodeStatus status) noexcept {
  switch (status) {
    case proto::DecodeStatus::kNotDataFrame: return RxKind::kBadNotClassic;
    case proto::DecodeStatus::kWrongDlc: return RxKind::kBadDlc;
    case proto::DecodeStatus::kOutOfRange: return RxKind::kBadValue;
    case proto::DecodeStatus::kWrongId: return RxKind::kBadUnknownId;
    case proto::DecodeStatus::kOk: break;
  }
  return RxKind::kIgnored;
}

std::uint8_t node_bit(std::uint8_t node_id) noexcept { return static_cast<std::uint8_t>(1u << node_id); }

float clamp(float value, float lo, float hi) noexcept {
  if (!(value >= lo)) return std::isnan(value) ? 0.0F : lo;
  return value > hi ? hi : value;
}

// Classifies a frame of a known id that this board does not consume: other
// nodes' commands and every board's telemetry. Only the DLC is checked.
RxKind classify_foreign(const CanFrame& frame, const proto::MessageInfo& info) noexcept {
  return frame.dlc == info.dlc ? RxKind::kIgnored : RxKind::kBadDlc;
}

}  // namespace

RxMessage classify_frame(const CanFrame& frame, std::uint8_t node_id) noexcept {
  RxMessage message;
  if (frame.is_error()) {
    message.kind = RxKind::kBusError;  // bus state reaches the board through CanPort::bus_state()
    return message;
  }
  if (!frame.is_standard_data() || frame.is_remote() || frame.is_error() || frame.is_extended()) {
    message.kind = RxKind::kBadNotClassic;
    return message;
  }
  if (frame.id == proto::BootDiscover::kId || frame.id == proto::BootCommand::id_for_node(node_id)) {
    message.kind = frame.dlc == proto::find_message(frame.id)->dlc ? RxKind::kService : RxKind::kBadDlc;
    return message;
  }
  switch (frame.id) {
    case proto::EmergencyStop::kId: {
      proto::EmergencyStop stop;
      const proto::DecodeStatus status = decode(frame, stop);
      message.kind = status == proto::DecodeStatus::kOk ? RxKind::kEmergencyStop : from_status(status);
      message.reason = static_cast<std::uint8_t>(stop.reason);
      return message;
    }
    case proto::ClearErrors::kId: {
      proto::ClearErrors clear;
      const proto::DecodeStatus status = decode(frame, clear);
      if (status != proto::DecodeStatus::kOk) {
        message.kind = from_status(status);
      } else {
        message.kind = (clear.node_mask & node_bit(node_id)) != 0 ? RxKind::kClearErrors : RxKind::kIgnored;
      }
      return message;
    }
    case proto::HostHeartbeat::kId: {
      proto::HostHeartbeat heartbeat;
      const proto::DecodeStatus status = decode(frame, heartbeat);
      message.kind = status == proto::DecodeStatus::kOk ? RxKind::kHostHeartbeat : from_status(status);
      message.counter = heartbeat.counter;
      return message;
    }
    case proto::PanTiltCmd::kId: {
      if (node_id != proto::kNodePanTilt) break;
      proto::PanTiltCmd command;
      const proto::DecodeStatus status = decode(frame, command);
      if (status != proto::DecodeStatus::kOk) {
        message.kind = from_status(status);
      } else if (!std::isfinite(command.pan_angle_rad) || !std::isfinite(command.tilt_angle_rad)) {
        message.kind = RxKind::kBadValue;
      } else {
        message.kind = RxKind::kPanTiltCommand;
        message.pan_rad = command.pan_angle_rad;
        message.tilt_rad = command.tilt_angle_rad;
      }
      return message;
    }
    default: break;
  }
  if (proto::WheelVelocityCmd::node_from_id(frame.id) == node_id) {
    proto::WheelVelocityCmd command;
    std::uint8_t node = proto::kNoNode;
    const proto::DecodeStatus status = decode(frame, command, node);
    if (status != proto::DecodeStatus::kOk) {
      message.kind = from_status(status);
    } else if (!std::isfinite(command.velocity_setpoint_rad_s)) {
      message.kind = RxKind::kBadValue;
    } else {
      message.kind = RxKind::kWheelVelocity;
      message.velocity_rad_s = command.velocity_setpoint_rad_s;
      message.counter = command.counter;
    }
    return message;
  }
  if (const proto::MessageInfo* info = proto::find_message(frame.id)) {
    message.kind = classify_foreign(frame, *info);
    return message;
  }
  message.kind =
      (frame.id >= kBootloaderFirstId && frame.id <= kBootloaderLastId) ? RxKind::kIgnored : RxKind::kBadUnknownId;
  return message;
}

void rx_filters(CanFilter (&filters)[kRxFilterCount]) noexcept {
  filters[0] = CanFilter{kSystemRangeId, kRangeMask};
  filters[1] = CanFilter{kCommandRangeId, kRangeMask};
  filters[2] = CanFilter{proto::BootDiscover::kId, kServiceMask};
}

bool encode_wheel_odometry(std::uint8_t node_id, const WheelOdometry& odometry, CanFrame& out) noexcept {
  constexpr std::uint32_t kCountMask = 0xFF'FFFFu;  // 24-bit signal: wraps modulo 2^24
  constexpr std::uint32_t kCountSign = 0x80'0000u;
  const auto low = static_cast<std::uint32_t>(static_cast<std::uint64_t>(odometry.encoder_counts) & kCountMask);
  proto::WheelOdometry message;
  message.encoder_count = static_cast<std::int32_t>(low ^ kCountSign) - static_cast<std::int32_t>(kCountSign);
  const auto& velocity_info = proto::WheelOdometry::kSignals[1];
  message.measured_velocity_rad_s = clamp(odometry.velocity_rad_s, static_cast<float>(velocity_info.minimum),
                                          static_cast<float>(velocity_info.maximum));
  message.pwm_duty = clamp(odometry.duty, -1.0F, 1.0F);
  message.state = odometry.state;
  message.error_flags = static_cast<std::uint8_t>(odometry.error_flags & proto::BoardErrorFlags::kAll);
  message.sequence = odometry.sequence;
  return encode(message, node_id, out) == proto::EncodeStatus::kOk;
}

bool encode_heartbeat(std::uint8_t node_id, const BoardHeartbeat& heartbeat, CanFrame& out) noexcept {
  constexpr std::uint32_t kBadFramesMax = 255;  // 8-bit signal, saturating (DBC comment)
  proto::Heartbeat message;
  message.state = heartbeat.state;
  message.error_flags = static_cast<std::uint8_t>(heartbeat.error_flags & proto::BoardErrorFlags::kAll);
  message.firmware_major = kFirmwareVersionMajor;
  message.firmware_minor = kFirmwareVersionMinor;
  message.bad_frames =
      static_cast<std::uint8_t>(heartbeat.bad_frames > kBadFramesMax ? kBadFramesMax : heartbeat.bad_frames);
  message.uptime_s = static_cast<double>(heartbeat.uptime_ms) * 0.001;
  return encode(message, node_id, out) == proto::EncodeStatus::kOk;
}

void encode_pan_tilt_status(const proto::PanTiltStatus& status, CanFrame& out) noexcept {
  const auto& angle_info = proto::PanTiltStatus::kSignals[0];
  const auto lo = static_cast<float>(angle_info.minimum);
  const auto hi = static_cast<float>(angle_info.maximum);
  proto::PanTiltStatus message;
  message.pan_commanded_rad = clamp(status.pan_commanded_rad, lo, hi);
  message.tilt_commanded_rad = clamp(status.tilt_commanded_rad, lo, hi);
  message.pan_current_rad = clamp(status.pan_current_rad, lo, hi);
  message.tilt_current_rad = clamp(status.tilt_current_rad, lo, hi);
  message.state = status.state;
  message.flags = static_cast<std::uint8_t>(status.flags & proto::PanTiltStatusFlags::kAll);
  message.sequence = status.sequence;
  encode(message, out);  // every field is clamped into its range above: cannot fail
}

std::uint32_t odometry_period_ticks() noexcept { return proto::WheelOdometry::kCycleTimeMs; }
std::uint32_t heartbeat_period_ticks() noexcept { return proto::Heartbeat::kCycleTimeMs; }
std::uint32_t pan_tilt_status_period_ticks() noexcept { return proto::PanTiltStatus::kCycleTimeMs; }

}  // namespace coopnav::firmware
