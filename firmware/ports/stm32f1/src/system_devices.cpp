// SysTick tick, IWDG, flash configuration page; see system_devices.hpp.
#include "system_devices.hpp"

#include <cstring>

#include "clock.hpp"
#include "registers.hpp"

extern "C" {
extern const std::uint8_t _config_start[];
extern const std::uint8_t _config_size[];  // linker symbol: its address is the size
}

namespace coopnav::stm32f1 {
namespace {

SysTickSource* g_tick = nullptr;
constexpr std::uint32_t kLsiHz = 40'000;
constexpr std::uint32_t kIwdgDivider = 32;

std::size_t config_size() noexcept { return reinterpret_cast<std::uintptr_t>(_config_size); }

bool flash_wait() noexcept {
  Flash& flash = FLASH();
  while ((flash.SR & FLASH_SR_BSY) != 0) {
  }
  const bool ok = (flash.SR & (FLASH_SR_PGERR | FLASH_SR_WRPRTERR)) == 0;
  flash.SR = FLASH_SR_EOP | FLASH_SR_PGERR | FLASH_SR_WRPRTERR;  // rc_w1
  return ok;
}

}  // namespace

void SysTickSource::init() noexcept {
  g_tick = this;
  SysTickRegs& systick = SYSTICK();
  systick.LOAD = kSysclkHz / kTickHz - 1;
  systick.VAL = 0;
  systick.CTRL = SysTick_CTRL_CLKSOURCE | SysTick_CTRL_TICKINT | SysTick_CTRL_ENABLE;
}

firmware::hal::TickStatus SysTickSource::wait_next() noexcept {
  while (pending_ == seen_) __asm volatile("wfi");
  const std::uint32_t now = pending_;
  const std::uint32_t elapsed = now - seen_;
  seen_ = now;
  served_ += elapsed;
  if (elapsed > 1) {
    missed_ += elapsed - 1;
    return firmware::hal::TickStatus::kOverrun;
  }
  return firmware::hal::TickStatus::kOk;
}

void IwdgWatchdog::read_reset_cause() noexcept {
  caused_last_reset_ = (RCC().CSR & RCC_CSR_IWDGRSTF) != 0;
  RCC().CSR |= RCC_CSR_RMVF;
}

void IwdgWatchdog::start(std::uint32_t timeout_ms) noexcept {
  std::uint32_t reload = timeout_ms * (kLsiHz / kIwdgDivider) / 1000u;
  if (reload < 1) reload = 1;
  if (reload > 0xFFFu) reload = 0xFFFu;
  auto& iwdg = IWDG();
  iwdg.KR = IWDG_KR_START;  // also starts the LSI
  iwdg.KR = IWDG_KR_ACCESS;
  while ((iwdg.SR & (IWDG_SR_PVU | IWDG_SR_RVU)) != 0) {
  }
  iwdg.PR = IWDG_PR_DIV32;
  iwdg.RLR = reload;
  while ((iwdg.SR & (IWDG_SR_PVU | IWDG_SR_RVU)) != 0) {
  }
  iwdg.KR = IWDG_KR_RELOAD;
}

void IwdgWatchdog::kick() noexcept { IWDG().KR = IWDG_KR_RELOAD; }

std::size_t FlashConfigStore::capacity() const noexcept { return config_size(); }

firmware::hal::ConfigStoreStatus FlashConfigStore::read(std::uint8_t* out, std::size_t size) const noexcept {
  if (size > config_size()) return firmware::hal::ConfigStoreStatus::kTooLarge;
  bool erased = true;
  for (std::size_t i = 0; i < size; ++i) erased = erased && _config_start[i] == 0xFFu;
  if (erased) return firmware::hal::ConfigStoreStatus::kEmpty;
  std::memcpy(out, _config_start, size);
  return firmware::hal::ConfigStoreStatus::kOk;
}

firmware::hal::ConfigStoreStatus FlashConfigStore::write(const std::uint8_t* data, std::size_t size) noexcept {
  if (size > config_size()) return firmware::hal::ConfigStoreStatus::kTooLarge;
  Flash& flash = FLASH();
  flash.KEYR = FLASH_KEY1;
  flash.KEYR = FLASH_KEY2;
  flash.CR = FLASH_CR_PER;
  flash.AR = reinterpret_cast<std::uintptr_t>(_config_start);
  flash.CR = FLASH_CR_PER | FLASH_CR_STRT;
  bool ok = flash_wait();
  flash.CR = FLASH_CR_PG;  // half-word programming (RM0008 §3.3.3)
  auto* target = reinterpret_cast<volatile std::uint16_t*>(reinterpret_cast<std::uintptr_t>(_config_start));
  for (std::size_t i = 0; ok && i < size; i += 2) {
    const std::uint16_t low = data[i];
    const std::uint16_t high = i + 1 < size ? data[i + 1] : 0xFFu;
    target[i / 2] = static_cast<std::uint16_t>(low | (high << 8));
    ok = flash_wait();
  }
  flash.CR = FLASH_CR_LOCK;
  if (ok) ok = std::memcmp(_config_start, data, size) == 0;  // verify
  return ok ? firmware::hal::ConfigStoreStatus::kOk : firmware::hal::ConfigStoreStatus::kIoError;
}

}  // namespace coopnav::stm32f1

extern "C" void SysTick_Handler() {
  if (coopnav::stm32f1::g_tick != nullptr) coopnav::stm32f1::g_tick->on_interrupt();
}
