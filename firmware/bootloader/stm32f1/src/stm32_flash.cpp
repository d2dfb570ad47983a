// STM32F103 flash controller for the bootloader; see stm32_flash.hpp.
#include "stm32_flash.hpp"

#include <cstring>

#include "coopnav/shared/boot_image.hpp"
#include "registers.hpp"

namespace coopnav::bootloader::stm32f1 {
namespace {

using namespace coopnav::stm32f1;

bool in_region(std::uint32_t offset, std::uint32_t size) noexcept {
  return offset <= boot::kRegionSize && size <= boot::kRegionSize - offset;
}

bool wait_done() noexcept {
  coopnav::stm32f1::Flash& flash = FLASH();
  while ((flash.SR & FLASH_SR_BSY) != 0) {
  }
  const bool ok = (flash.SR & (FLASH_SR_PGERR | FLASH_SR_WRPRTERR)) == 0;
  flash.SR = FLASH_SR_EOP | FLASH_SR_PGERR | FLASH_SR_WRPRTERR;  // rc_w1
  return ok;
}

void unlock() noexcept {
  FLASH().KEYR = FLASH_KEY1;
  FLASH().KEYR = FLASH_KEY2;
}

const std::uint8_t* address(std::uint32_t offset) noexcept {
  return reinterpret_cast<const std::uint8_t*>(static_cast<std::uintptr_t>(boot::kAppBaseAddress + offset));
}

}  // namespace

std::uint32_t Stm32Flash::size() const noexcept { return boot::kRegionSize; }
std::uint32_t Stm32Flash::page_size() const noexcept { return boot::kFlashPageSize; }

FlashStatus Stm32Flash::read(std::uint32_t offset, std::uint8_t* out, std::uint32_t size) const noexcept {
  if (!in_region(offset, size)) return FlashStatus::kOutOfRange;
  std::memcpy(out, address(offset), size);
  return FlashStatus::kOk;
}

FlashStatus Stm32Flash::erase_page(std::uint32_t page_index) noexcept {
  if (page_index >= boot::kRegionSize / boot::kFlashPageSize) return FlashStatus::kOutOfRange;
  unlock();
  coopnav::stm32f1::Flash& flash = FLASH();
  flash.CR = FLASH_CR_PER;
  flash.AR = boot::kAppBaseAddress + page_index * boot::kFlashPageSize;
  flash.CR = FLASH_CR_PER | FLASH_CR_STRT;
  const bool ok = wait_done();
  flash.CR = FLASH_CR_LOCK;
  return ok ? FlashStatus::kOk : FlashStatus::kIoError;
}

FlashStatus Stm32Flash::program(std::uint32_t offset, const std::uint8_t* data, std::uint32_t size) noexcept {
  if (!in_region(offset, size) || (offset & 1u) != 0 || (size & 1u) != 0) return FlashStatus::kOutOfRange;
  const std::uint8_t* target = address(offset);
  for (std::uint32_t i = 0; i < size; ++i) {
    if (target[i] != 0xFF) return FlashStatus::kNotErased;
  }
  unlock();
  coopnav::stm32f1::Flash& flash = FLASH();
  flash.CR = FLASH_CR_PG;
  auto* half = reinterpret_cast<volatile std::uint16_t*>(const_cast<std::uint8_t*>(target));
  bool ok = true;
  for (std::uint32_t i = 0; ok && i < size; i += 2) {
    half[i / 2] = static_cast<std::uint16_t>(data[i] | (data[i + 1] << 8));
    ok = wait_done();
  }
  flash.CR = FLASH_CR_LOCK;
  return ok ? FlashStatus::kOk : FlashStatus::kIoError;
}

}  // namespace coopnav::bootloader::stm32f1
