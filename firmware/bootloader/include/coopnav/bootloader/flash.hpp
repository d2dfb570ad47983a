// coopnav/bootloader/flash.hpp — the flash the bootloader manages: the
// application area and the metadata page (coopnav/shared/boot_image.hpp),
// addressed by offsets from the application's base. The bootloader's own
// pages and the configuration page are outside it, so no call can reach them.
//
// NOR flash rules every implementation keeps: erase sets a page to 0xFF;
// program only writes into erased bytes (STM32F1: half-words, even offsets
// and sizes). Implementations: the STM32F103 flash controller
// (firmware/bootloader/stm32f1), a file (firmware/bootloader/posix), RAM in
// tests. Not real-time code: erase and program block for milliseconds.
#pragma once

#include <cstddef>
#include <cstdint>

namespace coopnav::bootloader {

enum class FlashStatus : std::uint8_t {
  kOk = 0,
  kOutOfRange,  // offset/size outside the region, or misaligned
  kNotErased,   // program over bytes that are not 0xFF
  kIoError,     // the controller or the file failed
};

class Flash {
 public:
  virtual std::uint32_t size() const noexcept = 0;       // bytes in the region
  virtual std::uint32_t page_size() const noexcept = 0;  // erase unit
  virtual FlashStatus read(std::uint32_t offset, std::uint8_t* out, std::uint32_t size) const noexcept = 0;
  virtual FlashStatus erase_page(std::uint32_t page_index) noexcept = 0;
  virtual FlashStatus program(std::uint32_t offset, const std::uint8_t* data, std::uint32_t size) noexcept = 0;

 protected:
  Flash() = default;
  ~Flash() = default;
  Flash(const Flash&) = default;
  Flash& operator=(const Flash&) = default;
};

}  // namespace coopnav::bootloader
