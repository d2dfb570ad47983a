// coopnav/bootloader/posix/file_flash.hpp — the bootloader's Flash backed by
// a file of boot::kRegionSize bytes (created erased, all 0xFF): the POSIX
// port's "chip". Every program/erase is a pwrite() into the page cache, so a
// SIGKILL of the process (the HIL's power cut) leaves exactly the bytes
// written before it; a power cut of the machine itself is not modelled (no
// fsync). Checks the NOR rules (program only over 0xFF, even offsets and
// sizes) like the STM32F1 flash controller.
//
// Memory: one file descriptor. Calls are O(bytes) system calls; not
// real-time code.
#pragma once

#include <cstdint>
#include <string>

#include "coopnav/bootloader/flash.hpp"

namespace coopnav::bootloader::posix {

class FileFlash final : public Flash {
 public:
  FileFlash() = default;
  ~FileFlash();
  FileFlash(const FileFlash&) = delete;
  FileFlash& operator=(const FileFlash&) = delete;

  // Opens `path`, creating it erased when missing or of another size.
  // Returns false with errno set on failure.
  bool open(const std::string& path) noexcept;

  std::uint32_t size() const noexcept override;
  std::uint32_t page_size() const noexcept override;
  FlashStatus read(std::uint32_t offset, std::uint8_t* out, std::uint32_t size) const noexcept override;
  FlashStatus erase_page(std::uint32_t page_index) noexcept override;
  FlashStatus program(std::uint32_t offset, const std::uint8_t* data, std::uint32_t size) noexcept override;

 private:
  int fd_ = -1;
};

}  // namespace coopnav::bootloader::posix
