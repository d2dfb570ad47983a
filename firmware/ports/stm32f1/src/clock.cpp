// 72 MHz from HSE; see clock.hpp.
#include "clock.hpp"

#include "registers.hpp"

namespace coopnav::stm32f1 {

void clock_init_72mhz_from_hse() noexcept {
  Rcc& rcc = RCC();
  rcc.CR |= RCC_CR_HSEON;
  while ((rcc.CR & RCC_CR_HSERDY) == 0) {
  }
  FLASH().ACR = FLASH_ACR_PRFTBE | FLASH_ACR_LATENCY_2;
  rcc.CFGR = RCC_CFGR_PLLSRC | RCC_CFGR_PLLMULL9 | RCC_CFGR_PPRE1_DIV2;  // AHB /1, APB2 /1
  rcc.CR |= RCC_CR_PLLON;
  while ((rcc.CR & RCC_CR_PLLRDY) == 0) {
  }
  rcc.CFGR = (rcc.CFGR & ~RCC_CFGR_SW_MASK) | RCC_CFGR_SW_PLL;
  while ((rcc.CFGR & RCC_CFGR_SWS_MASK) != RCC_CFGR_SWS_PLL) {
  }
}

}  // namespace coopnav::stm32f1
