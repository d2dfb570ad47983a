// Reset handler and vector table of the STM32F103 application image.
//
// The image starts at 0x0800 2000 (after the 8 KiB bootloader region), so the
// first thing Reset_Handler does is point SCB_VTOR at this table. Then .data is
// copied from flash, .bss zeroed, the clock set to 72 MHz, static constructors
// run and board_main() called. No heap, no exceptions, no C library start-up.
#include <cstdint>

#include "clock.hpp"
#include "registers.hpp"

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack, _app_start;
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();
// The board image's entry point (app/main_*.cpp); never returns.
[[noreturn]] void board_main();

[[noreturn]] void Reset_Handler();
void Default_Handler();
void NMI_Handler() __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler() __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler() __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler() __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler() __attribute__((weak, alias("Default_Handler")));
void SVC_Handler() __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler() __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler() __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler() __attribute__((weak, alias("Default_Handler")));
void USB_LP_CAN1_RX0_IRQHandler() __attribute__((weak, alias("Default_Handler")));
void CAN1_SCE_IRQHandler() __attribute__((weak, alias("Default_Handler")));

// Called for a pure virtual call (a bug): stop and let the IWDG reset the board.
void __cxa_pure_virtual() { Default_Handler(); }
}

namespace {

union Vector {
  void (*handler)();
  std::uint32_t* stack;
};

constexpr unsigned kSystemVectors = 16;

}  // namespace

// RM0008 Table 63 (medium density): 16 system entries + 43 IRQs.
extern "C" __attribute__((section(".isr_vector"), used))
const Vector vector_table[kSystemVectors + coopnav::stm32f1::kIrqCount] = {
    {.stack = &_estack},
    {.handler = Reset_Handler},
    {.handler = NMI_Handler},
    {.handler = HardFault_Handler},
    {.handler = MemManage_Handler},
    {.handler = BusFault_Handler},
    {.handler = UsageFault_Handler},
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = SVC_Handler},
    {.handler = DebugMon_Handler},
    {.handler = nullptr},
    {.handler = PendSV_Handler},
    {.handler = SysTick_Handler},
    // IRQ 0 .. 42
    {.handler = Default_Handler},             // 0 WWDG
    {.handler = Default_Handler},             // 1 PVD
    {.handler = Default_Handler},             // 2 TAMPER
    {.handler = Default_Handler},             // 3 RTC
    {.handler = Default_Handler},             // 4 FLASH
    {.handler = Default_Handler},             // 5 RCC
    {.handler = Default_Handler},             // 6 EXTI0
    {.handler = Default_Handler},             // 7 EXTI1
    {.handler = Default_Handler},             // 8 EXTI2
    {.handler = Default_Handler},             // 9 EXTI3
    {.handler = Default_Handler},             // 10 EXTI4
    {.handler = Default_Handler},             // 11 DMA1_Channel1
    {.handler = Default_Handler},             // 12 DMA1_Channel2
    {.handler = Default_Handler},             // 13 DMA1_Channel3
    {.handler = Default_Handler},             // 14 DMA1_Channel4
    {.handler = Default_Handler},             // 15 DMA1_Channel5
    {.handler = Default_Handler},             // 16 DMA1_Channel6
    {.handler = Default_Handler},             // 17 DMA1_Channel7
    {.handler = Default_Handler},             // 18 ADC1_2
    {.handler = Default_Handler},             // 19 USB_HP_CAN1_TX
    {.handler = USB_LP_CAN1_RX0_IRQHandler},  // 20 USB_LP_CAN1_RX0
    {.handler = Default_Handler},             // 21 CAN1_RX1
    {.handler = CAN1_SCE_IRQHandler},         // 22 CAN1_SCE
    {.handler = Default_Handler},             // 23 EXTI9_5
    {.handler = Default_Handler},             // 24 TIM1_BRK
    {.handler = Default_Handler},             // 25 TIM1_UP
    {.handler = Default_Handler},             // 26 TIM1_TRG_COM
    {.handler = Default_Handler},             // 27 TIM1_CC
    {.handler = Default_Handler},             // 28 TIM2
    {.handler = Default_Handler},             // 29 TIM3
    {.handler = Default_Handler},             // 30 TIM4
    {.handler = Default_Handler},             // 31 I2C1_EV
    {.handler = Default_Handler},             // 32 I2C1_ER
    {.handler = Default_Handler},             // 33 I2C2_EV
    {.handler = Default_Handler},             // 34 I2C2_ER
    {.handler = Default_Handler},             // 35 SPI1
    {.handler = Default_Handler},             // 36 SPI2
    {.handler = Default_Handler},             // 37 USART1
    {.handler = Default_Handler},             // 38 USART2
    {.handler = Default_Handler},             // 39 USART3
    {.handler = Default_Handler},             // 40 EXTI15_10
    {.handler = Default_Handler},             // 41 RTCAlarm
    {.handler = Default_Handler},             // 42 USBWakeup
};

extern "C" void Reset_Handler() {
  coopnav::stm32f1::SCB_VTOR() = reinterpret_cast<std::uintptr_t>(&_app_start);
  const std::uint32_t* src = &_sidata;
  for (std::uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  coopnav::stm32f1::clock_init_72mhz_from_hse();
  for (void (**ctor)() = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  board_main();
}

// Unexpected interrupt or fault: spin; the IWDG (once started) resets the board.
extern "C" void Default_Handler() {
  for (;;) {
  }
}
