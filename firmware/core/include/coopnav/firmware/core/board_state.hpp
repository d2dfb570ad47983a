// coopnav/firmware/core/board_state.hpp — the states and latched error flags
// every board reports. Both come from the generated codec (the DBC's VAL_
// tables); this header only names which flags stop a board. Header only.
#pragma once

#include <cstdint>

#include "coopnav/protocol.hpp"

namespace coopnav::firmware {

// BOOT (not configured), IDLE (no command since boot / clear-errors), RUNNING,
// TIMEOUT (command watchdog expired), ESTOP (latched until CLEAR_ERRORS),
// FAULT (a fault latched until CLEAR_ERRORS).
using BoardState = proto::BoardState;

// ErrorFlags bits (5-bit signal of odometry and heartbeat frames).
namespace error_flag {
inline constexpr std::uint8_t kEncoderStall = proto::BoardErrorFlags::kDriveFault;  // wheel: bit0
inline constexpr std::uint8_t kServoFault =
    proto::BoardErrorFlags::kDriveFault;  // pan-tilt: bit0, no sensor: never set
inline constexpr std::uint8_t kOverCurrent = proto::BoardErrorFlags::kOverCurrent;
inline constexpr std::uint8_t kInvalidConfig = proto::BoardErrorFlags::kInvalidConfig;
inline constexpr std::uint8_t kWatchdogReset = proto::BoardErrorFlags::kWatchdogReset;  // informational
inline constexpr std::uint8_t kCanErrors = proto::BoardErrorFlags::kCanErrors;          // informational
// Flags that stop the board (enter FAULT); the others are only reported.
inline constexpr std::uint8_t kFaultMask = kEncoderStall | kOverCurrent | kInvalidConfig;
}  // namespace error_flag

inline constexpr std::uint8_t kFirmwareVersionMajor = 1;
inline constexpr std::uint8_t kFirmwareVersionMinor = 0;

}  // namespace coopnav::firmware
