// Wheel board image (nodes 1/2) for the STM32F103: the portable WheelBoard
// core on bxCAN, TIM2 encoder, TIM3 H-bridge PWM, SysTick 1 kHz and the IWDG.
//
// Configuration: the record in the flash CONFIG page; an erased page means
// the built-in defaults (node 1, WheelConfig{}); a corrupt or invalid record
// too, reported as such in BOOT_IDENTITY (ConfigState CORRUPT_DEFAULTS).
#include "app_service.hpp"
#include "bxcan.hpp"
#include "coopnav/firmware/core/config_access.hpp"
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
  // A stored record if whole and valid; otherwise the defaults (reported in BOOT_IDENTITY).
  firmware::ConfigPageState page = firmware::ConfigPageState::kDefaults;
  const firmware::WheelConfig config = firmware::load_or_defaults<firmware::WheelConfig>(
      g_config_store, firmware::kWheelConfigMagic,
      [](const firmware::WheelConfig& c) { return validate(c) == firmware::WheelConfigStatus::kOk; }, page);
  g_board.configure(config, g_watchdog.caused_last_reset());
  static firmware::WheelConfigAccess access(g_config_store, config);
  static firmware::ServiceEndpoint service(g_can, config.node_id, app_service_identity(coopnav_app_identity, page),
                                           &access);
  g_board.attach_service(&service);
  g_watchdog.start(kWatchdogTimeoutMs);
  g_tick.init();
  for (;;) {
    g_tick.wait_next();
    g_board.tick();
    if (service.request() != firmware::ServiceRequest::kNone) reset_for(service.request());
  }
}
