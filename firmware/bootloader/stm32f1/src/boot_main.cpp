// STM32F103 bootloader image: reset, the RAM flag, the bootloader core on
// bxCAN with the flash controller, and the jump to the application at
// 0x0800 2000 (docs/firmware.md, "Bootloader"). No heap, no exceptions.
#include <cstdint>

#include "bxcan.hpp"
#include "clock.hpp"
#include "coopnav/bootloader/bootloader.hpp"
#include "coopnav/shared/boot_image.hpp"
#include "registers.hpp"
#include "stm32_flash.hpp"

extern "C" {
extern std::uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _estack;
[[noreturn]] void Reset_Handler();
void Default_Handler();
void SysTick_Handler();
void USB_LP_CAN1_RX0_IRQHandler();
void CAN1_SCE_IRQHandler();
void __cxa_pure_virtual() { Default_Handler(); }
}

namespace {

using namespace coopnav;
using namespace coopnav::stm32f1;

// The application writes kEnterBootloaderMagic here and resets (top 16 bytes
// of RAM, outside both images' stacks: the linker scripts end RAM before them).
constexpr std::uintptr_t kRamFlagAddress = boot::kRamBaseAddress + boot::kRamSize - 16;
constexpr std::uint32_t kEnterBootloaderMagic = 0xB007'10ADu;

volatile std::uint32_t g_ms = 0;

// Bxcan::send drops a frame when the three mailboxes are full; the
// bootloader waits for one instead (read-back streams 32 frames).
class WaitingCan final : public CanPort {
 public:
  explicit WaitingCan(Bxcan& can) : can_(can) {}
  CanStatus send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept override {
    const std::uint32_t start = g_ms;
    const auto limit = static_cast<std::uint32_t>(timeout_ns >> 20) + 1u;  // ns / 2^20: about ms, no 64-bit division
    for (;;) {
      const CanStatus status = can_.send(frame, 0);
      if (status != CanStatus::kQueueFull || g_ms - start > limit) return status;
    }
  }
  CanStatus receive(CanFrame& out, std::uint64_t timeout_ns) noexcept override { return can_.receive(out, timeout_ns); }
  CanStatus set_filters(const CanFilter* filters, std::size_t count) noexcept override {
    return can_.set_filters(filters, count);
  }
  CanBusState bus_state() const noexcept override { return can_.bus_state(); }
  CanCounters counters() const noexcept override { return can_.counters(); }

 private:
  Bxcan& can_;
};

union Vector {
  void (*handler)();
  std::uint32_t* stack;
};

[[noreturn]] void start_application() {
  __asm volatile("cpsid i" ::: "memory");
  SYSTICK().CTRL = 0;
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E180u) = 0xFFFF'FFFFu;  // NVIC_ICER0..1: every IRQ off
  *reinterpret_cast<volatile std::uint32_t*>(0xE000E184u) = 0xFFFF'FFFFu;
  RCC().APB1RSTR = RCC_APB1ENR_CANEN;  // bxCAN back to its reset state
  RCC().APB1RSTR = 0;
  // Back to the 8 MHz HSI, PLL off: the application's clock set-up starts from reset values.
  RCC().CFGR = RCC().CFGR & ~RCC_CFGR_SW_MASK;
  while ((RCC().CFGR & RCC_CFGR_SWS_MASK) != 0) {
  }
  RCC().CR = RCC().CR & ~RCC_CR_PLLON;
  const auto* app = reinterpret_cast<const std::uint32_t*>(static_cast<std::uintptr_t>(boot::kAppBaseAddress));
  SCB_VTOR() = boot::kAppBaseAddress;
  __asm volatile(
      "msr msp, %0\n"
      "cpsie i\n"
      "bx %1\n" ::"r"(app[0]),
      "r"(app[1])
      : "memory");
  __builtin_unreachable();
}

}  // namespace

// System entries and IRQs 0..22 (the bootloader enables only bxCAN's 20 RX0 and 22 SCE).
constexpr unsigned kBootVectors = 16 + kIrqCan1Sce + 1;
constexpr Vector kDefault{.handler = Default_Handler};
extern "C" __attribute__((section(".isr_vector"), used)) const Vector boot_vector_table[kBootVectors] = {
    {.stack = &_estack},
    {.handler = Reset_Handler},
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = nullptr},
    {.handler = nullptr},
    kDefault,
    kDefault,
    {.handler = nullptr},
    kDefault,
    {.handler = SysTick_Handler},
    // IRQ 0 .. 19
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    kDefault,
    {.handler = USB_LP_CAN1_RX0_IRQHandler},  // 20
    kDefault,                                 // 21 CAN1_RX1
    {.handler = CAN1_SCE_IRQHandler},         // 22
};
static_assert(kIrqUsbLpCan1Rx0 == 20 && kIrqCan1Sce == 22);

extern "C" void Default_Handler() {
  for (;;) {
  }
}

extern "C" void SysTick_Handler() { g_ms = g_ms + 1; }

extern "C" void Reset_Handler() {
  auto* flag = reinterpret_cast<volatile std::uint32_t*>(kRamFlagAddress);
  const bool stay = *flag == kEnterBootloaderMagic;
  *flag = 0;
  const std::uint32_t* src = &_sidata;
  for (std::uint32_t* dst = &_sdata; dst < &_edata;) *dst++ = *src++;
  for (std::uint32_t* dst = &_sbss; dst < &_ebss;) *dst++ = 0;
  clock_init_72mhz_from_hse();
  SYSTICK().LOAD = 72'000u - 1u;  // 1 ms at 72 MHz
  SYSTICK().VAL = 0;
  SYSTICK().CTRL = SysTick_CTRL_ENABLE | SysTick_CTRL_TICKINT | SysTick_CTRL_CLKSOURCE;
  static Bxcan can;
  can.init();
  static WaitingCan port(can);
  static bootloader::stm32f1::Stm32Flash flash;
  bootloader::BootloaderConfig config;
  config.node_id = COOPNAV_BOOT_NODE_ID;
  config.board_type = COOPNAV_BOOT_BOARD_TYPE;
  config.window_ms = 500;
  static bootloader::Bootloader core(port, flash, config);
  core.start(stay, g_ms);
  for (;;) {
    core.poll(g_ms);
    if (core.action() == bootloader::BootAction::kBoot) start_application();
    if (core.action() == bootloader::BootAction::kReset) {
      *reinterpret_cast<volatile std::uint32_t*>(0xE000ED0Cu) = 0x05FA'0004u;  // SCB_AIRCR: SYSRESETREQ
      for (;;) {
      }
    }
  }
}
