// coopnav/firmware/core/protocol_io.hpp — what the board cores read from and
// write to the bus, in physical units, on top of the generated codec
// (coopnav/protocol.hpp from protocols/coopnav.dbc). This file holds no
// message layout: ids, scaling and ranges come from the codec.
//
// Every function is noexcept, O(1), allocation free and real-time safe.
#pragma once

#include <cstdint>

#include "coopnav/firmware/core/board_state.hpp"
#include "coopnav/shared/can_frame.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::firmware {

// How one received frame is classified by a board.
enum class RxKind : std::uint8_t {
  kIgnored = 0,     // a valid protocol frame not addressed to this board (or reserved range)
  kEmergencyStop,   // EMERGENCY_STOP (broadcast)
  kClearErrors,     // CLEAR_ERRORS with this node's bit set
  kHostHeartbeat,   // HOST_HEARTBEAT
  kWheelVelocity,   // the velocity command for this wheel node
  kPanTiltCommand,  // PAN_TILT_CMD (pan-tilt node)
  kService,         // BOOT_DISCOVER or this node's BOOT_CMD: for the ServiceEndpoint
  kBusError,        // an error frame of the port (SocketCAN CAN_ERR_FLAG): bus status, not a bad frame
  // Bad frames: counted, never acted on.
  kBadNotClassic,  // extended id or remote frame
  kBadUnknownId,   // id not defined by the protocol
  kBadDlc,         // known id, wrong data length
  kBadValue,       // a signal out of its DBC range (or not finite)
};

constexpr bool is_bad(RxKind kind) noexcept { return kind >= RxKind::kBadNotClassic; }

struct RxMessage {
  RxKind kind = RxKind::kIgnored;
  float velocity_rad_s = 0.0F;  // kWheelVelocity
  float pan_rad = 0.0F;         // kPanTiltCommand
  float tilt_rad = 0.0F;        // kPanTiltCommand
  std::uint8_t counter = 0;     // kWheelVelocity, kHostHeartbeat
  std::uint8_t reason = 0;      // kEmergencyStop
};

// Classifies and decodes `frame` for the board with node id `node_id`
// (1, 2: wheel; 3: pan-tilt). CLEAR_ERRORS without this node's bit, another
// node's command and other boards' telemetry are kIgnored.
RxMessage classify_frame(const CanFrame& frame, std::uint8_t node_id) noexcept;

// Acceptance filters that pass every frame a board may act on, and the rest
// of the host-to-board id ranges (so unknown ids there are seen and counted),
// and BOOT_DISCOVER plus the BOOT_CMD family (0x680-0x683).
// Writes at most kRxFilterCount filters. Ids outside never reach the core.
inline constexpr std::uint8_t kRxFilterCount = 3;
void rx_filters(CanFilter (&filters)[kRxFilterCount]) noexcept;

struct WheelOdometry {
  std::int64_t encoder_counts = 0;  // sent modulo 2^24 (two's complement), per the DBC
  float velocity_rad_s = 0.0F;
  float duty = 0.0F;
  BoardState state = BoardState::kBoot;
  std::uint8_t error_flags = 0;
  std::uint8_t sequence = 0;
};

struct BoardHeartbeat {
  BoardState state = BoardState::kBoot;
  std::uint8_t error_flags = 0;
  std::uint32_t bad_frames = 0;  // saturates at the signal's maximum when sent
  std::uint32_t uptime_ms = 0;
};

// Encoders return false when node_id has no such message.
bool encode_wheel_odometry(std::uint8_t node_id, const WheelOdometry& odometry, CanFrame& out) noexcept;
bool encode_heartbeat(std::uint8_t node_id, const BoardHeartbeat& heartbeat, CanFrame& out) noexcept;
// Clamps the angles into the DBC range and masks the flags, so it cannot fail.
void encode_pan_tilt_status(const proto::PanTiltStatus& status, CanFrame& out) noexcept;

// Cycle times from the DBC's GenMsgCycleTime, in ticks of 1 ms.
std::uint32_t odometry_period_ticks() noexcept;
std::uint32_t heartbeat_period_ticks() noexcept;
std::uint32_t pan_tilt_status_period_ticks() noexcept;

}  // namespace coopnav::firmware
