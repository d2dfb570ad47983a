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
#include "coopnav/firmware/core/pan_tilt_config.hpp"
#include "coopnav/firmware/core/wheel_config.hpp"
#include "coopnav/firmware/hal/config_store.hpp"
#include "coopnav/shared/board_config_keys.hpp"

namespace coopnav::firmware {

enum class ConfigAccessStatus : std::uint8_t { kOk = 0, kUnknownKey, kBadValue, kIoError };

// Dispatch through a table of plain functions, not virtual calls: the core
// is built without RTTI and the classes are also used from code built with
// it (the POSIX port, sanitizer builds), which a vtable would not survive.
class ConfigAccess {
 public:
  ConfigAccessStatus get(std::uint8_t key, float& value) const noexcept { return ops_.get(self_, key, value); }
  // Refuses (kBadValue) a value that makes the configuration invalid.
  ConfigAccessStatus set(std::uint8_t key, float value) noexcept { return ops_.set(self_, key, value); }
  ConfigAccessStatus save() noexcept { return ops_.save(self_); }
  void restore_defaults() noexcept { ops_.restore_defaults(self_); }

 protected:
  struct Ops {
    ConfigAccessStatus (*get)(const void* self, std::uint8_t key, float& value) noexcept;
    ConfigAccessStatus (*set)(void* self, std::uint8_t key, float value) noexcept;
    ConfigAccessStatus (*save)(void* self) noexcept;
    void (*restore_defaults)(void* self) noexcept;
  };
  ConfigAccess(void* self, const Ops& ops) noexcept : self_(self), ops_(ops) {}
  ~ConfigAccess() = default;
  ConfigAccess(const ConfigAccess&) = delete;
  ConfigAccess& operator=(const ConfigAccess&) = delete;

 private:
  void* self_;
  Ops ops_;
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
  WheelConfigAccess(hal::ConfigStore& store, const WheelConfig& current) noexcept
      : ConfigAccess(this, kOps), store_(store), pending_(current) {}
  const WheelConfig& pending() const noexcept { return pending_; }

 private:
  static ConfigAccessStatus do_get(const void* self, std::uint8_t key, float& value) noexcept;
  static ConfigAccessStatus do_set(void* self, std::uint8_t key, float value) noexcept;
  static ConfigAccessStatus do_save(void* self) noexcept;
  static void do_defaults(void* self) noexcept;
  static constexpr Ops kOps{&do_get, &do_set, &do_save, &do_defaults};

  hal::ConfigStore& store_;
  WheelConfig pending_;
};

class PanTiltConfigAccess final : public ConfigAccess {
 public:
  PanTiltConfigAccess(hal::ConfigStore& store, const PanTiltConfig& current) noexcept
      : ConfigAccess(this, kOps), store_(store), pending_(current) {}
  const PanTiltConfig& pending() const noexcept { return pending_; }

 private:
  static ConfigAccessStatus do_get(const void* self, std::uint8_t key, float& value) noexcept;
  static ConfigAccessStatus do_set(void* self, std::uint8_t key, float value) noexcept;
  static ConfigAccessStatus do_save(void* self) noexcept;
  static void do_defaults(void* self) noexcept;
  static constexpr Ops kOps{&do_get, &do_set, &do_save, &do_defaults};

  hal::ConfigStore& store_;
  PanTiltConfig pending_;
};

}  // namespace coopnav::firmware
