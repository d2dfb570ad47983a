// Wheel board image (nodes 1/2) for the STM32F103: the portable WheelBoard
// core on bxCAN, TIM2 encoder, TIM3 H-bridge PWM, SysTick 1 kHz and the IWDG.
//
// Configuration: the record in the flash CONFIG page; an erased page means
// the built-in defaults (node 1, WheelConfig{}); a corrupt or invalid record
// too, reported as such in BOOT_IDENTITY (ConfigState CORRUPT_DEFAULTS).
#include "board_app.hpp"
#include "bxcan.hpp"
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

// The image's identity, found by the bootloader and `coopnav flash` (linker
// section .app_identity, right after the vector table).
extern "C" __attribute__((section(".app_identity"), used))
const boot::AppIdentity coopnav_app_identity{boot::AppIdentity::kMagic0,
                                             boot::kBoardWheel,
                                             firmware::kFirmwareVersionMajor,
                                             firmware::kFirmwareVersionMinor,
                                             0,
                                             COOPNAV_GIT_HASH32,
                                             boot::AppIdentity::kMagic1};

extern "C" [[noreturn]] void board_main() {
  g_watchdog.read_reset_cause();
  g_motor.init();
  g_motor.coast();
  g_encoder.init();
  g_can.init();
  run_board_app<firmware::WheelConfig>(g_board, BoardAppDevices{g_can, g_watchdog, g_tick, g_config_store},
                                       coopnav_app_identity, kWatchdogTimeoutMs);
}
