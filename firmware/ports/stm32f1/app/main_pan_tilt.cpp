// Pan-tilt board image (node 3) for the STM32F103: the portable PanTiltBoard
// core on bxCAN, TIM3 servo PWM (50 Hz), SysTick 1 kHz and the IWDG.
//
// Configuration as the wheel image: flash CONFIG page, erased = defaults
// (PanTiltConfig{}), corrupt = FAULT with the invalid-configuration flag.
#include "bxcan.hpp"
#include "coopnav/firmware/core/config_record.hpp"
#include "coopnav/firmware/core/pan_tilt_board.hpp"
#include "system_devices.hpp"
#include "timers.hpp"

namespace {

using namespace coopnav;
using namespace coopnav::stm32f1;

constexpr std::uint32_t kWatchdogTimeoutMs = 50;

Bxcan g_can;
Tim3Servos g_servos;
IwdgWatchdog g_watchdog;
SysTickSource g_tick;
FlashConfigStore g_config_store;
firmware::PanTiltBoard g_board{firmware::PanTiltBoardHal{g_can, g_servos, g_watchdog}};

}  // namespace

extern "C" [[noreturn]] void board_main() {
  g_watchdog.read_reset_cause();
  g_servos.init();
  g_can.init();
  firmware::PanTiltConfig config;
  const firmware::ConfigLoadStatus loaded =
      firmware::load_config(g_config_store, firmware::kPanTiltConfigMagic, config);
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
