// coopnav/firmware/core/config_access.hpp — a board's configuration as the
// CAN service sees it: numbered parameters (coopnav/shared/board_config_keys.hpp)
// of a pending copy, saved to the ConfigStore as one record (config_record.hpp)
// and used from the next reset on. The running controller is never changed
// under way.
//
// Memory: the pending copy (sizeof(Config)). get/set are O(1) and real-time
// safe; save() writes the store (slow: flash page erase and program).
#pragma once

#include <cmath>
#include <cstdint>

#include "coopnav/firmware/core/config_record.hpp"
#include "coopnav/firmware/core/pantilt_config.hpp"
#include "coopnav/firmware/core/wheel_config.hpp"
#include "coopnav/firmware/hal/config_store.hpp"
#include "coopnav/shared/board_config_keys.hpp"

namespace coopnav::firmware {

enum class ConfigAccessStatus : std::uint8_t { kOk = 0, kUnknownKey, kBadValue, kIoError };

class ConfigAccess {
 public:
  virtual ConfigAccessStatus get(std::uint8_t key, float& value) const noexcept = 0;
  // Refuses (kBadValue) a value that makes the configuration invalid.
  virtual ConfigAccessStatus set(std::uint8_t key, float value) noexcept = 0;
  virtual ConfigAccessStatus save() noexcept = 0;
  virtual void restore_defaults() noexcept = 0;

 protected:
  ConfigAccess() = default;
  ~ConfigAccess() = default;
  ConfigAccess(const ConfigAccess&) = default;
  ConfigAccess& operator=(const ConfigAccess&) = default;
};

// How the configuration page was found at start-up (BOOT_IDENTITY ConfigState).
enum class ConfigPageState : std::uint8_t { kDefaults = 0, kStored = 1, kCorruptDefaults = 2 };

// Start-up: the stored configuration if its record is whole (magic, version,
// size, CRC) and valid; otherwise the defaults, and the state says which.
template <typename Config, typename Validate>
Config load_or_defaults(const hal::ConfigStore& store, std::uint32_t magic, Validate valid,
                        ConfigPageState& state) noexcept {
  Config config{};
  const ConfigLoadStatus status = load_config(store, magic, config);
  if (status == ConfigLoadStatus::kOk && valid(config)) {
    state = ConfigPageState::kStored;
    return config;
  }
  state = status == ConfigLoadStatus::kEmpty ? ConfigPageState::kDefaults : ConfigPageState::kCorruptDefaults;
  return Config{};
}

class WheelConfigAccess final : public ConfigAccess {
 public:
  WheelConfigAccess(hal::ConfigStore& store, const WheelConfig& current) noexcept : store_(store), pending_(current) {}
  ConfigAccessStatus get(std::uint8_t key, float& value) const noexcept override;
  ConfigAccessStatus set(std::uint8_t key, float value) noexcept override;
  ConfigAccessStatus save() noexcept override;
  void restore_defaults() noexcept override { pending_ = WheelConfig{}; }
  const WheelConfig& pending() const noexcept { return pending_; }

 private:
  hal::ConfigStore& store_;
  WheelConfig pending_;
};

class PanTiltConfigAccess final : public ConfigAccess {
 public:
  PanTiltConfigAccess(hal::ConfigStore& store, const PanTiltConfig& current) noexcept
      : store_(store), pending_(current) {}
  ConfigAccessStatus get(std::uint8_t key, float& value) const noexcept override;
  ConfigAccessStatus set(std::uint8_t key, float value) noexcept override;
  ConfigAccessStatus save() noexcept override;
  void restore_defaults() noexcept override { pending_ = PanTiltConfig{}; }
  const PanTiltConfig& pending() const noexcept { return pending_; }

 private:
  hal::ConfigStore& store_;
  PanTiltConfig pending_;
};

}  // namespace coopnav::firmware
