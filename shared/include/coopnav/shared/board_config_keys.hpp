// coopnav/shared/board_config_keys.hpp — the configuration parameters a
// board exposes over CAN (BOOT_CMD CONFIG_GET/CONFIG_SET Param = key), the one
// table the boards and `coopnav board-config` share. Values travel as IEEE-754
// single precision; integer parameters are whole numbers in that float.
//
// constexpr data; find_config_key() is O(table), noexcept.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "coopnav/shared/boot_image.hpp"

namespace coopnav::boot {

struct ConfigKey {
  std::uint8_t board_type;
  std::uint8_t key;
  std::string_view name;
  std::string_view unit;
};

// Wheel keys.
inline constexpr std::uint8_t kKeyWheelKp = 0;
inline constexpr std::uint8_t kKeyWheelKi = 1;
inline constexpr std::uint8_t kKeyWheelMaxAccel = 2;
inline constexpr std::uint8_t kKeyWheelDutyLimit = 3;
inline constexpr std::uint8_t kKeyWheelMaxVelocity = 4;
inline constexpr std::uint8_t kKeyWheelCommandTimeout = 5;
inline constexpr std::uint8_t kKeyWheelNodeId = 6;
// Pan-tilt keys.
inline constexpr std::uint8_t kKeyPanMin = 0;
inline constexpr std::uint8_t kKeyPanMax = 1;
inline constexpr std::uint8_t kKeyTiltMin = 2;
inline constexpr std::uint8_t kKeyTiltMax = 3;
inline constexpr std::uint8_t kKeyPanSlew = 4;
inline constexpr std::uint8_t kKeyTiltSlew = 5;
inline constexpr std::uint8_t kKeyPanTiltCommandTimeout = 6;

inline constexpr ConfigKey kConfigKeys[] = {
    {kBoardWheel, kKeyWheelKp, "kp", "duty per rad/s"},
    {kBoardWheel, kKeyWheelKi, "ki", "duty per rad"},
    {kBoardWheel, kKeyWheelMaxAccel, "max_accel", "rad/s^2"},
    {kBoardWheel, kKeyWheelDutyLimit, "duty_limit", ""},
    {kBoardWheel, kKeyWheelMaxVelocity, "max_velocity", "rad/s"},
    {kBoardWheel, kKeyWheelCommandTimeout, "watchdog_timeout_ms", "ms"},
    {kBoardWheel, kKeyWheelNodeId, "node_id", ""},
    {kBoardPanTilt, kKeyPanMin, "pan_min", "rad"},
    {kBoardPanTilt, kKeyPanMax, "pan_max", "rad"},
    {kBoardPanTilt, kKeyTiltMin, "tilt_min", "rad"},
    {kBoardPanTilt, kKeyTiltMax, "tilt_max", "rad"},
    {kBoardPanTilt, kKeyPanSlew, "pan_slew", "rad/s"},
    {kBoardPanTilt, kKeyTiltSlew, "tilt_slew", "rad/s"},
    {kBoardPanTilt, kKeyPanTiltCommandTimeout, "watchdog_timeout_ms", "ms"},
};

constexpr const ConfigKey* find_config_key(std::uint8_t board_type, std::string_view name) noexcept {
  for (const ConfigKey& k : kConfigKeys) {
    if (k.board_type == board_type && k.name == name) return &k;
  }
  return nullptr;
}

}  // namespace coopnav::boot
