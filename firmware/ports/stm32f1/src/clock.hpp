// clock.hpp — system clock of the STM32F103 boards: 8 MHz HSE crystal, PLL x9
// = 72 MHz SYSCLK/HCLK, APB1 36 MHz (timers x2 = 72 MHz), APB2 72 MHz.
// Start-up only.
#pragma once

#include <cstdint>

namespace coopnav::stm32f1 {

inline constexpr std::uint32_t kHseHz = 8'000'000;
inline constexpr std::uint32_t kSysclkHz = 72'000'000;
inline constexpr std::uint32_t kApb1Hz = 36'000'000;       // bxCAN clock
inline constexpr std::uint32_t kApb1TimerHz = 72'000'000;  // TIM2-4 (APB1 prescaler != 1: x2)

// RM0008 §7.2: HSE on, PLL = HSE x9, two flash wait states (§3.3.3), APB1 /2,
// switch SYSCLK to the PLL. Spins on the ready flags (a board without its
// crystal stays here and the debugger shows it).
void clock_init_72mhz_from_hse() noexcept;

}  // namespace coopnav::stm32f1
