// system_devices.hpp — the 1 kHz SysTick tick, the IWDG and the flash
// configuration page of the STM32F103 boards.
//
// SysTickSource::wait_next() sleeps (WFI) until the next SysTick interrupt:
// O(1), the main loop's only wait. IwdgWatchdog::kick() is one register write.
// FlashConfigStore reads/writes the 1 KiB CONFIG page (linker script) with
// the FPEC (RM0008 §3.3.3 / PM0075): start-up or provisioning only, not
// real-time (a page erase takes ~20 ms). No heap anywhere.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/hal/config_store.hpp"
#include "coopnav/firmware/hal/tick_source.hpp"
#include "coopnav/firmware/hal/watchdog.hpp"

namespace coopnav::stm32f1 {

class SysTickSource final : public firmware::hal::TickSource {
 public:
  void init() noexcept;  // 72 MHz / 72000 = 1 kHz
  firmware::hal::TickStatus wait_next() noexcept override;
  std::uint64_t ticks() const noexcept override { return served_; }
  std::uint64_t missed_ticks() const noexcept override { return missed_; }
  void on_interrupt() noexcept { pending_ = pending_ + 1; }

 private:
  volatile std::uint32_t pending_ = 0;  // interrupts not yet served
  std::uint32_t seen_ = 0;
  std::uint64_t served_ = 0;
  std::uint64_t missed_ = 0;
};

// LSI ≈ 40 kHz / 32 = 1.25 kHz counter (RM0008 §19.3); the timeout is
// approximate because the LSI is (30–60 kHz).
class IwdgWatchdog final : public firmware::hal::Watchdog {
 public:
  void start(std::uint32_t timeout_ms) noexcept override;
  void kick() noexcept override;
  bool caused_last_reset() const noexcept override { return caused_last_reset_; }
  // Reads and clears the reset flags (RCC_CSR); call once at start-up.
  void read_reset_cause() noexcept;

 private:
  bool caused_last_reset_ = false;
};

class FlashConfigStore final : public firmware::hal::ConfigStore {
 public:
  std::size_t capacity() const noexcept override;
  firmware::hal::ConfigStoreStatus read(std::uint8_t* out, std::size_t size) const noexcept override;
  firmware::hal::ConfigStoreStatus write(const std::uint8_t* data, std::size_t size) noexcept override;
};

}  // namespace coopnav::stm32f1
