// coopnav/firmware/core/pan_tilt_config.hpp — the pan-tilt board's
// configuration and its validation. Trivially copyable, 72 bytes.
// validate() is O(1), noexcept, real-time safe.
#pragma once

#include <cstdint>

#include "coopnav/firmware/core/servo_mapping.hpp"

namespace coopnav::firmware {

enum class PanTiltTimeoutAction : std::uint8_t {
  kHold = 0,  // stay where the last command left the servos
  kPark = 1,  // slew to each servo's park angle
};

struct PanTiltConfig {
  static constexpr std::uint8_t kPan = 0;
  static constexpr std::uint8_t kTilt = 1;

  std::uint8_t node_id = 3;
  PanTiltTimeoutAction timeout_action = PanTiltTimeoutAction::kHold;
  std::uint16_t command_timeout_ms = 500;
  ServoCalibration servo[2] = {};  // [kPan], [kTilt]
};

enum class PanTiltConfigStatus : std::uint8_t {
  kOk = 0,
  kBadNodeId,
  kBadTimeout,
  kBadTimeoutAction,
  kBadPanCalibration,
  kBadTiltCalibration,
};

PanTiltConfigStatus validate(const PanTiltConfig& config) noexcept;

}  // namespace coopnav::firmware
