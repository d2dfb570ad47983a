// Wheel board image (nodes 1/2) for the STM32F103: the portable WheelBoard
// core on bxCAN, TIM2 encoder, TIM3 H-bridge PWM, SysTick 1 kHz and the IWDG.
//
// Configuration: the record in the flash CONFIG page; an erased page means
// the built-in defaults (node 1, WheelConfig{}); a corrupt record latches
// FAULT with the invalid-configuration flag.
#include "bxcan.hpp"
#include "coopnav/firmware/core/config_record.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "system_devices.hpp"
#include "timers.hpp"

namespace {

using namespace coopnav;
using namespace coopnav::stm32f1;

constexpr std::uint32_t kWatchdogTimeoutMs = 50;  // 50 missed ticks reset the board

Bxcan g_can;
Tim2Encoder g_encoder;
Tim3HBridge g_motor;
IwdgWatchdog g_watchdog;
SysTickSource g_tick;
FlashConfigStore g_config_store;
firmware::WheelBoard g_board{firmware::WheelBoardHal{g_can, g_motor, g_encoder, g_watchdog}};

}  // namespace

extern "C" [[noreturn]] void board_main() {
  g_watchdog.read_reset_cause();
  g_motor.init();
  g_motor.coast();
  g_encoder.init();
  g_can.init();
  firmware::WheelConfig config;
  const firmware::ConfigLoadStatus loaded = firmware::load_config(g_config_store, firmware::kWheelConfigMagic, config);
  if (loaded == firmware::ConfigLoadStatus::kOk || loaded == firmware::ConfigLoadStatus::kEmpty) {
    g_board.configure(config, g_watchdog.caused_last_reset());
  } else {
    g_board.configure_failed(g_watchdog.caused_last_reset());
  }
  g_watchdog.start(kWatchdogTimeoutMs);
  g_tick.init();
  for (;;) {
    g_tick.wait_next();
    g_board.tick();
  }
}
