// registers.hpp — STM32F103 (medium density) peripheral registers used by
// the boards, written from the reference manual RM0008 (rev. 21); register and
// bit names as there (libopencm3 style: RCC_CR_HSEON), offsets in comments.
// Cortex-M3 core registers (SysTick, NVIC, SCB) from the ARMv7-M ARM / PM0056.
// Header only; every access is a volatile load/store.
#pragma once

#include <cstdint>

namespace coopnav::stm32f1 {

using reg32 = volatile std::uint32_t;

// ---- RCC (RM0008 §7.3), 0x4002 1000 -------------------------------------
struct Rcc {
  reg32 CR;        // 0x00
  reg32 CFGR;      // 0x04
  reg32 CIR;       // 0x08
  reg32 APB2RSTR;  // 0x0C
  reg32 APB1RSTR;  // 0x10
  reg32 AHBENR;    // 0x14
  reg32 APB2ENR;   // 0x18
  reg32 APB1ENR;   // 0x1C
  reg32 BDCR;      // 0x20
  reg32 CSR;       // 0x24
};
inline constexpr std::uint32_t RCC_CR_HSION = 1u << 0;
inline constexpr std::uint32_t RCC_CR_HSEON = 1u << 16;
inline constexpr std::uint32_t RCC_CR_HSERDY = 1u << 17;
inline constexpr std::uint32_t RCC_CR_PLLON = 1u << 24;
inline constexpr std::uint32_t RCC_CR_PLLRDY = 1u << 25;
inline constexpr std::uint32_t RCC_CFGR_SW_PLL = 2u << 0;
inline constexpr std::uint32_t RCC_CFGR_SW_MASK = 3u << 0;
inline constexpr std::uint32_t RCC_CFGR_SWS_PLL = 2u << 2;
inline constexpr std::uint32_t RCC_CFGR_SWS_MASK = 3u << 2;
inline constexpr std::uint32_t RCC_CFGR_PPRE1_DIV2 = 4u << 8;
inline constexpr std::uint32_t RCC_CFGR_PLLSRC = 1u << 16;    // HSE (PREDIV1) as PLL input
inline constexpr std::uint32_t RCC_CFGR_PLLMULL9 = 7u << 18;  // x9
inline constexpr std::uint32_t RCC_APB2ENR_AFIOEN = 1u << 0;
inline constexpr std::uint32_t RCC_APB2ENR_IOPAEN = 1u << 2;
inline constexpr std::uint32_t RCC_APB2ENR_IOPBEN = 1u << 3;
inline constexpr std::uint32_t RCC_APB1ENR_TIM2EN = 1u << 0;
inline constexpr std::uint32_t RCC_APB1ENR_TIM3EN = 1u << 1;
inline constexpr std::uint32_t RCC_APB1ENR_CANEN = 1u << 25;
inline constexpr std::uint32_t RCC_CSR_LSION = 1u << 0;
inline constexpr std::uint32_t RCC_CSR_RMVF = 1u << 24;
inline constexpr std::uint32_t RCC_CSR_IWDGRSTF = 1u << 29;

// ---- FLASH interface (RM0008 §3.3.3, PM0075), 0x4002 2000 -----------------
struct Flash {
  reg32 ACR;       // 0x00
  reg32 KEYR;      // 0x04
  reg32 OPTKEYR;   // 0x08
  reg32 SR;        // 0x0C
  reg32 CR;        // 0x10
  reg32 AR;        // 0x14
  reg32 RESERVED;  // 0x18
  reg32 OBR;       // 0x1C
  reg32 WRPR;      // 0x20
};
inline constexpr std::uint32_t FLASH_ACR_LATENCY_2 = 2u << 0;  // 48 < SYSCLK <= 72 MHz
inline constexpr std::uint32_t FLASH_ACR_PRFTBE = 1u << 4;
inline constexpr std::uint32_t FLASH_KEY1 = 0x45670123u;
inline constexpr std::uint32_t FLASH_KEY2 = 0xCDEF89ABu;
inline constexpr std::uint32_t FLASH_SR_BSY = 1u << 0;
inline constexpr std::uint32_t FLASH_SR_PGERR = 1u << 2;
inline constexpr std::uint32_t FLASH_SR_WRPRTERR = 1u << 4;
inline constexpr std::uint32_t FLASH_SR_EOP = 1u << 5;
inline constexpr std::uint32_t FLASH_CR_PG = 1u << 0;
inline constexpr std::uint32_t FLASH_CR_PER = 1u << 1;
inline constexpr std::uint32_t FLASH_CR_STRT = 1u << 6;
inline constexpr std::uint32_t FLASH_CR_LOCK = 1u << 7;

// ---- GPIO (RM0008 §9.2), GPIOA 0x4001 0800, GPIOB 0x4001 0C00 --------------
struct Gpio {
  reg32 CRL;   // 0x00 pins 0-7, 4 bits each: MODE[1:0], CNF[1:0]
  reg32 CRH;   // 0x04 pins 8-15
  reg32 IDR;   // 0x08
  reg32 ODR;   // 0x0C
  reg32 BSRR;  // 0x10
  reg32 BRR;   // 0x14
  reg32 LCKR;  // 0x18
};
// CNF:MODE nibbles (RM0008 Table 20).
inline constexpr std::uint32_t GPIO_INPUT_FLOATING = 0x4u;
inline constexpr std::uint32_t GPIO_INPUT_PULL = 0x8u;  // pull-up/down by ODR
inline constexpr std::uint32_t GPIO_AF_PUSH_PULL_50MHZ = 0xBu;

// ---- TIMx general purpose (RM0008 §15.4), TIM2 0x4000 0000, TIM3 0x4000 0400
struct Tim {
  reg32 CR1;    // 0x00
  reg32 CR2;    // 0x04
  reg32 SMCR;   // 0x08
  reg32 DIER;   // 0x0C
  reg32 SR;     // 0x10
  reg32 EGR;    // 0x14
  reg32 CCMR1;  // 0x18
  reg32 CCMR2;  // 0x1C
  reg32 CCER;   // 0x20
  reg32 CNT;    // 0x24
  reg32 PSC;    // 0x28
  reg32 ARR;    // 0x2C
  reg32 RCR;    // 0x30
  reg32 CCR1;   // 0x34
  reg32 CCR2;   // 0x38
  reg32 CCR3;   // 0x3C
  reg32 CCR4;   // 0x40
};
inline constexpr std::uint32_t TIM_CR1_CEN = 1u << 0;
inline constexpr std::uint32_t TIM_CR1_ARPE = 1u << 7;
inline constexpr std::uint32_t TIM_SMCR_SMS_ENCODER3 = 3u << 0;  // count on TI1 and TI2 edges (x4)
inline constexpr std::uint32_t TIM_EGR_UG = 1u << 0;
inline constexpr std::uint32_t TIM_CCMR1_CC1S_TI1 = 1u << 0;
inline constexpr std::uint32_t TIM_CCMR1_OC1PE = 1u << 3;
inline constexpr std::uint32_t TIM_CCMR1_OC1M_PWM1 = 6u << 4;
inline constexpr std::uint32_t TIM_CCMR1_IC1F_N8 = 3u << 4;  // fCK_INT, N = 8
inline constexpr std::uint32_t TIM_CCMR1_CC2S_TI2 = 1u << 8;
inline constexpr std::uint32_t TIM_CCMR1_OC2PE = 1u << 11;
inline constexpr std::uint32_t TIM_CCMR1_OC2M_PWM1 = 6u << 12;
inline constexpr std::uint32_t TIM_CCMR1_IC2F_N8 = 3u << 12;
inline constexpr std::uint32_t TIM_CCER_CC1E = 1u << 0;
inline constexpr std::uint32_t TIM_CCER_CC2E = 1u << 4;

// ---- IWDG (RM0008 §19.4), 0x4000 3000 --------------------------------------
struct Iwdg {
  reg32 KR;   // 0x00
  reg32 PR;   // 0x04
  reg32 RLR;  // 0x08
  reg32 SR;   // 0x0C
};
inline constexpr std::uint32_t IWDG_KR_ACCESS = 0x5555u;
inline constexpr std::uint32_t IWDG_KR_RELOAD = 0xAAAAu;
inline constexpr std::uint32_t IWDG_KR_START = 0xCCCCu;
inline constexpr std::uint32_t IWDG_PR_DIV32 = 3u;
inline constexpr std::uint32_t IWDG_SR_PVU = 1u << 0;
inline constexpr std::uint32_t IWDG_SR_RVU = 1u << 1;

// ---- bxCAN (RM0008 §24.9), 0x4000 6400 -------------------------------------
struct CanTxMailbox {
  reg32 TIR;   // identifier
  reg32 TDTR;  // length and time stamp
  reg32 TDLR;  // data bytes 0-3
  reg32 TDHR;  // data bytes 4-7
};
struct CanRxFifo {
  reg32 RIR;
  reg32 RDTR;
  reg32 RDLR;
  reg32 RDHR;
};
struct CanFilterBank {
  reg32 FR1;
  reg32 FR2;
};
struct Can {
  reg32 MCR;                          // 0x000
  reg32 MSR;                          // 0x004
  reg32 TSR;                          // 0x008
  reg32 RF0R;                         // 0x00C
  reg32 RF1R;                         // 0x010
  reg32 IER;                          // 0x014
  reg32 ESR;                          // 0x018
  reg32 BTR;                          // 0x01C
  reg32 RESERVED0[88];                // 0x020-0x17F
  CanTxMailbox sTxMailBox[3];         // 0x180
  CanRxFifo sFIFOMailBox[2];          // 0x1B0
  reg32 RESERVED1[12];                // 0x1D0-0x1FF
  reg32 FMR;                          // 0x200
  reg32 FM1R;                         // 0x204
  reg32 RESERVED2;                    // 0x208
  reg32 FS1R;                         // 0x20C
  reg32 RESERVED3;                    // 0x210
  reg32 FFA1R;                        // 0x214
  reg32 RESERVED4;                    // 0x218
  reg32 FA1R;                         // 0x21C
  reg32 RESERVED5[8];                 // 0x220-0x23F
  CanFilterBank sFilterRegister[14];  // 0x240
};
inline constexpr std::uint32_t CAN_MCR_INRQ = 1u << 0;
inline constexpr std::uint32_t CAN_MCR_SLEEP = 1u << 1;
inline constexpr std::uint32_t CAN_MCR_TXFP = 1u << 2;
inline constexpr std::uint32_t CAN_MCR_NART = 1u << 4;
inline constexpr std::uint32_t CAN_MCR_AWUM = 1u << 5;
inline constexpr std::uint32_t CAN_MCR_ABOM = 1u << 6;
inline constexpr std::uint32_t CAN_MSR_INAK = 1u << 0;
inline constexpr std::uint32_t CAN_MSR_SLAK = 1u << 1;
inline constexpr std::uint32_t CAN_TSR_TME0 = 1u << 26;
inline constexpr std::uint32_t CAN_TSR_TME1 = 1u << 27;
inline constexpr std::uint32_t CAN_TSR_TME2 = 1u << 28;
inline constexpr std::uint32_t CAN_RF0R_FMP0_MASK = 3u << 0;
inline constexpr std::uint32_t CAN_RF0R_FOVR0 = 1u << 4;
inline constexpr std::uint32_t CAN_RF0R_RFOM0 = 1u << 5;
inline constexpr std::uint32_t CAN_IER_FMPIE0 = 1u << 1;
inline constexpr std::uint32_t CAN_IER_FOVIE0 = 1u << 3;
inline constexpr std::uint32_t CAN_IER_EPVIE = 1u << 9;
inline constexpr std::uint32_t CAN_IER_BOFIE = 1u << 10;
inline constexpr std::uint32_t CAN_IER_ERRIE = 1u << 15;
inline constexpr std::uint32_t CAN_ESR_EWGF = 1u << 0;
inline constexpr std::uint32_t CAN_ESR_EPVF = 1u << 1;
inline constexpr std::uint32_t CAN_ESR_BOFF = 1u << 2;
inline constexpr std::uint32_t CAN_MSR_ERRI = 1u << 2;
inline constexpr std::uint32_t CAN_TIR_TXRQ = 1u << 0;
inline constexpr std::uint32_t CAN_TIR_RTR = 1u << 1;
inline constexpr std::uint32_t CAN_TIR_IDE = 1u << 2;
inline constexpr unsigned CAN_TIR_STID_SHIFT = 21;
inline constexpr unsigned CAN_TIR_EXID_SHIFT = 3;
inline constexpr std::uint32_t CAN_RIR_RTR = 1u << 1;
inline constexpr std::uint32_t CAN_RIR_IDE = 1u << 2;
inline constexpr std::uint32_t CAN_FMR_FINIT = 1u << 0;
inline constexpr unsigned CAN_BTR_TS1_SHIFT = 16;
inline constexpr unsigned CAN_BTR_TS2_SHIFT = 20;
inline constexpr unsigned CAN_BTR_SJW_SHIFT = 24;

// ---- Cortex-M3 core --------------------------------------------------------
struct SysTickRegs {
  reg32 CTRL;  // 0xE000 E010
  reg32 LOAD;
  reg32 VAL;
  reg32 CALIB;
};
inline constexpr std::uint32_t SysTick_CTRL_ENABLE = 1u << 0;
inline constexpr std::uint32_t SysTick_CTRL_TICKINT = 1u << 1;
inline constexpr std::uint32_t SysTick_CTRL_CLKSOURCE = 1u << 2;  // processor clock

struct Nvic {
  reg32 ISER[8];  // 0xE000 E100
};
inline reg32& SCB_VTOR() noexcept { return *reinterpret_cast<reg32*>(0xE000ED08u); }

// IRQ numbers of the medium-density STM32F103 (RM0008 Table 63).
inline constexpr unsigned kIrqUsbLpCan1Rx0 = 20;
inline constexpr unsigned kIrqCan1Sce = 22;
inline constexpr unsigned kIrqCount = 43;

// ---- Instances (functions, so no static initialisation is involved) --------
inline Rcc& RCC() noexcept { return *reinterpret_cast<Rcc*>(0x40021000u); }
inline Flash& FLASH() noexcept { return *reinterpret_cast<Flash*>(0x40022000u); }
inline Gpio& GPIOA() noexcept { return *reinterpret_cast<Gpio*>(0x40010800u); }
inline Gpio& GPIOB() noexcept { return *reinterpret_cast<Gpio*>(0x40010C00u); }
inline Tim& TIM2() noexcept { return *reinterpret_cast<Tim*>(0x40000000u); }
inline Tim& TIM3() noexcept { return *reinterpret_cast<Tim*>(0x40000400u); }
inline Iwdg& IWDG() noexcept { return *reinterpret_cast<Iwdg*>(0x40003000u); }
inline Can& CAN1() noexcept { return *reinterpret_cast<Can*>(0x40006400u); }
inline SysTickRegs& SYSTICK() noexcept { return *reinterpret_cast<SysTickRegs*>(0xE000E010u); }
inline Nvic& NVIC() noexcept { return *reinterpret_cast<Nvic*>(0xE000E100u); }

static_assert(sizeof(Can) == 0x240 + 14 * 8, "bxCAN register map offsets (RM0008 Table 185)");

inline void nvic_enable(unsigned irq) noexcept { NVIC().ISER[irq / 32] = 1u << (irq % 32); }

// Sets the 4-bit CNF:MODE field of one pin (RM0008 §9.2.1/§9.2.2).
inline void gpio_configure(Gpio& port, unsigned pin, std::uint32_t cnf_mode) noexcept {
  reg32& cr = pin < 8 ? port.CRL : port.CRH;
  const unsigned shift = (pin % 8) * 4;
  cr = (cr & ~(0xFu << shift)) | (cnf_mode << shift);
}

}  // namespace coopnav::stm32f1
