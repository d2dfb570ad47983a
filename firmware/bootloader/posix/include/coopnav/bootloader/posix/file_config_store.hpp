// coopnav/bootloader/posix/file_config_store.hpp — the configuration page of
// the POSIX port: a file holding the record bytes (1 KiB at most, like the
// STM32's page). Written in place, so a kill during a save leaves a torn
// record that the record's CRC rejects. Not real-time code.
#pragma once

#include <string>

#include "coopnav/firmware/hal/config_store.hpp"

namespace coopnav::bootloader::posix {

class FileConfigStore final : public firmware::hal::ConfigStore {
 public:
  explicit FileConfigStore(std::string path) : path_(std::move(path)) {}
  std::size_t capacity() const noexcept override { return 1024; }
  firmware::hal::ConfigStoreStatus read(std::uint8_t* out, std::size_t size) const noexcept override;
  firmware::hal::ConfigStoreStatus write(const std::uint8_t* data, std::size_t size) noexcept override;

 private:
  std::string path_;
};

}  // namespace coopnav::bootloader::posix
