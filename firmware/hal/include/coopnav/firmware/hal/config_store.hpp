// coopnav/firmware/hal/config_store.hpp — non-volatile storage for one
// configuration record (a flash page on the STM32, a file or RAM elsewhere).
//
// The record format (magic, version, CRC) belongs to the core
// (firmware/core config_record.hpp); the store only keeps bytes.
// Not real-time safe: read at start-up, written only when provisioning.
#pragma once

#include <cstddef>
#include <cstdint>

namespace coopnav::firmware::hal {

enum class ConfigStoreStatus : unsigned char {
  kOk = 0,
  kEmpty,     // nothing stored (erased flash, missing file)
  kTooLarge,  // size exceeds capacity()
  kIoError,   // flash program/verify or file error
};

class ConfigStore {
 public:
  virtual std::size_t capacity() const noexcept = 0;
  // Copies `size` stored bytes into `out`. Errors: kEmpty, kTooLarge, kIoError.
  virtual ConfigStoreStatus read(std::uint8_t* out, std::size_t size) const noexcept = 0;
  // Replaces the stored bytes. Errors: kTooLarge, kIoError.
  virtual ConfigStoreStatus write(const std::uint8_t* data, std::size_t size) noexcept = 0;

 protected:
  ConfigStore() = default;
  ~ConfigStore() = default;
  ConfigStore(const ConfigStore&) = default;
  ConfigStore& operator=(const ConfigStore&) = default;
};

}  // namespace coopnav::firmware::hal
