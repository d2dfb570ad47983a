// The bootloader's Flash on the STM32F103 flash controller (RM0008 §3.3.3,
// PM0075): the region from boot::kAppBaseAddress, boot::kRegionSize bytes
// (application + metadata page); page erase and half-word programming with
// the controller's busy/error flags; reads are memory-mapped. Any offset
// outside the region is refused, so the bootloader's own pages and the
// configuration page cannot be touched. Blocking (erase ~20 ms per page).
#pragma once

#include "coopnav/bootloader/flash.hpp"

namespace coopnav::bootloader::stm32f1 {

class Stm32Flash final : public Flash {
 public:
  std::uint32_t size() const noexcept override;
  std::uint32_t page_size() const noexcept override;
  FlashStatus read(std::uint32_t offset, std::uint8_t* out, std::uint32_t size) const noexcept override;
  FlashStatus erase_page(std::uint32_t page_index) noexcept override;
  FlashStatus program(std::uint32_t offset, const std::uint8_t* data, std::uint32_t size) noexcept override;
};

}  // namespace coopnav::bootloader::stm32f1
