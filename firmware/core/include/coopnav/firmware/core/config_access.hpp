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

// Each board configuration's record magic and validity, in one place for the
// loaders, the savers and the CAN access below.
template <typename Config>
struct ConfigTraits;

template <>
struct ConfigTraits<WheelConfig> {
  static constexpr std::uint32_t kMagic = kWheelConfigMagic;
  static bool valid(const WheelConfig& c) noexcept { return validate(c) == WheelConfigStatus::kOk; }
};

template <>
struct ConfigTraits<PanTiltConfig> {
  static constexpr std::uint32_t kMagic = kPanTiltConfigMagic;
  static bool valid(const PanTiltConfig& c) noexcept { return validate(c) == PanTiltConfigStatus::kOk; }
};

// Start-up: the stored configuration if its record is whole (magic, version,
// size, CRC) and valid; otherwise the defaults, and the state says which.
template <typename Config>
Config load_or_defaults(const hal::ConfigStore& store, ConfigPageState& state) noexcept {
  Config config{};
  const ConfigLoadStatus status = load_config(store, ConfigTraits<Config>::kMagic, config);
  if (status == ConfigLoadStatus::kOk && ConfigTraits<Config>::valid(config)) {
    state = ConfigPageState::kStored;
    return config;
  }
  state = status == ConfigLoadStatus::kEmpty ? ConfigPageState::kDefaults : ConfigPageState::kCorruptDefaults;
  return Config{};
}

// The numbered parameters of one board's configuration: a pending copy that
// set() changes only to another valid configuration, saved as one record.
// The parameter table (read_key/write_key) is the board's, in
// config_access.cpp; the rest is common.
template <typename Config>
class BoardConfigAccess final : public ConfigAccess {
 public:
  BoardConfigAccess(hal::ConfigStore& store, const Config& current) noexcept
      : ConfigAccess(this, kOps), store_(store), pending_(current) {}
  const Config& pending() const noexcept { return pending_; }

 private:
  static ConfigAccessStatus read_key(const Config& config, std::uint8_t key, float& value) noexcept;
  // Changes `next` (a copy) or says why not; validity is checked after.
  static ConfigAccessStatus write_key(Config& next, std::uint8_t key, float value) noexcept;

  static ConfigAccessStatus do_get(const void* self, std::uint8_t key, float& value) noexcept {
    return read_key(static_cast<const BoardConfigAccess*>(self)->pending_, key, value);
  }
  static ConfigAccessStatus do_set(void* self, std::uint8_t key, float value) noexcept {
    Config& pending = static_cast<BoardConfigAccess*>(self)->pending_;
    Config next = pending;
    const ConfigAccessStatus status = write_key(next, key, value);
    if (status != ConfigAccessStatus::kOk) return status;
    if (!ConfigTraits<Config>::valid(next)) return ConfigAccessStatus::kBadValue;
    pending = next;
    return ConfigAccessStatus::kOk;
  }
  static ConfigAccessStatus do_save(void* self) noexcept {
    auto* access = static_cast<BoardConfigAccess*>(self);
    return save_config(access->store_, ConfigTraits<Config>::kMagic, access->pending_) == hal::ConfigStoreStatus::kOk
               ? ConfigAccessStatus::kOk
               : ConfigAccessStatus::kIoError;
  }
  static void do_defaults(void* self) noexcept { static_cast<BoardConfigAccess*>(self)->pending_ = Config{}; }
  static constexpr Ops kOps{&do_get, &do_set, &do_save, &do_defaults};

  hal::ConfigStore& store_;
  Config pending_;
};

template <>
ConfigAccessStatus BoardConfigAccess<WheelConfig>::read_key(const WheelConfig&, std::uint8_t, float&) noexcept;
template <>
ConfigAccessStatus BoardConfigAccess<WheelConfig>::write_key(WheelConfig&, std::uint8_t, float) noexcept;
template <>
ConfigAccessStatus BoardConfigAccess<PanTiltConfig>::read_key(const PanTiltConfig&, std::uint8_t, float&) noexcept;
template <>
ConfigAccessStatus BoardConfigAccess<PanTiltConfig>::write_key(PanTiltConfig&, std::uint8_t, float) noexcept;

using WheelConfigAccess = BoardConfigAccess<WheelConfig>;
using PanTiltConfigAccess = BoardConfigAccess<PanTiltConfig>;

}  // namespace coopnav::firmware
