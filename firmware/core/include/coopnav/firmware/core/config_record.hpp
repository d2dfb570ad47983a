// coopnav/firmware/core/config_record.hpp — a configuration struct stored in
// a hal::ConfigStore as one record: header (magic, version, payload size,
// CRC-32 of the payload) followed by the struct's bytes.
//
// The buffer lives on the caller's stack (sizeof(Config) + 12 bytes); no heap.
// Start-up only (the store is slow); O(sizeof(Config)).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "coopnav/firmware/hal/config_store.hpp"
#include "coopnav/shared/crc32.hpp"

namespace coopnav::firmware {

enum class ConfigLoadStatus : std::uint8_t {
  kOk = 0,
  kEmpty,       // the store holds nothing: the caller may use its defaults
  kBadMagic,    // a record of another board type or garbage
  kBadVersion,  // written by an incompatible firmware
  kBadSize,
  kBadCrc,
  kIoError,
};

struct ConfigRecordHeader {
  std::uint32_t magic = 0;
  std::uint16_t version = 0;
  std::uint16_t payload_size = 0;
  std::uint32_t crc = 0;
};

inline constexpr std::uint32_t kWheelConfigMagic = 0x4C57'4E43u;    // "CNWL"
inline constexpr std::uint32_t kPanTiltConfigMagic = 0x5450'4E43u;  // "CNPT"
inline constexpr std::uint16_t kConfigVersion = 1;

template <typename Config>
hal::ConfigStoreStatus save_config(hal::ConfigStore& store, std::uint32_t magic, const Config& config) noexcept {
  static_assert(std::is_trivially_copyable_v<Config>);
  std::uint8_t buffer[sizeof(ConfigRecordHeader) + sizeof(Config)];
  ConfigRecordHeader header;
  header.magic = magic;
  header.version = kConfigVersion;
  header.payload_size = static_cast<std::uint16_t>(sizeof(Config));
  std::memcpy(buffer + sizeof(header), &config, sizeof(Config));
  header.crc = crc32(buffer + sizeof(header), sizeof(Config));
  std::memcpy(buffer, &header, sizeof(header));
  return store.write(buffer, sizeof(buffer));
}

template <typename Config>
ConfigLoadStatus load_config(const hal::ConfigStore& store, std::uint32_t magic, Config& out) noexcept {
  static_assert(std::is_trivially_copyable_v<Config>);
  std::uint8_t buffer[sizeof(ConfigRecordHeader) + sizeof(Config)];
  switch (store.read(buffer, sizeof(buffer))) {
    case hal::ConfigStoreStatus::kOk: break;
    case hal::ConfigStoreStatus::kEmpty: return ConfigLoadStatus::kEmpty;
    case hal::ConfigStoreStatus::kTooLarge: return ConfigLoadStatus::kBadSize;
    default: return ConfigLoadStatus::kIoError;
  }
  ConfigRecordHeader header;
  std::memcpy(&header, buffer, sizeof(header));
  if (header.magic != magic) return ConfigLoadStatus::kBadMagic;
  if (header.version != kConfigVersion) return ConfigLoadStatus::kBadVersion;
  if (header.payload_size != sizeof(Config)) return ConfigLoadStatus::kBadSize;
  if (crc32(buffer + sizeof(header), sizeof(Config)) != header.crc) return ConfigLoadStatus::kBadCrc;
  std::memcpy(&out, buffer + sizeof(header), sizeof(Config));
  return ConfigLoadStatus::kOk;
}

}  // namespace coopnav::firmware
