// Pan-tilt board image (node 3) for the STM32F103: the portable PanTiltBoard
// core on bxCAN, TIM3 servo PWM (50 Hz), SysTick 1 kHz and the IWDG.
//
// Configuration as the wheel image: flash CONFIG page, erased = defaults
// (PanTiltConfig{}), corrupt = defaults too, reported in BOOT_IDENTITY.
#include "board_app.hpp"
#include "bxcan.hpp"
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

// The image's identity, found by the bootloader and `coopnav flash` (linker
// section .app_identity, right after the vector table).
extern "C" __attribute__((section(".app_identity"), used))
const boot::AppIdentity coopnav_app_identity{boot::AppIdentity::kMagic0,
                                             boot::kBoardPanTilt,
                                             firmware::kFirmwareVersionMajor,
                                             firmware::kFirmwareVersionMinor,
                                             0,
                                             COOPNAV_GIT_HASH32,
                                             boot::AppIdentity::kMagic1};

extern "C" [[noreturn]] void board_main() {
  g_watchdog.read_reset_cause();
  g_servos.init();
  g_can.init();
  run_board_app<firmware::PanTiltConfig>(g_board, BoardAppDevices{g_can, g_watchdog, g_tick, g_config_store},
                                         coopnav_app_identity, kWatchdogTimeoutMs);
}
