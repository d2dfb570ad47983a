// Pan-tilt board image (node 3) for the STM32F103: the portable PanTiltBoard
// core on bxCAN, TIM3 servo PWM (50 Hz), SysTick 1 kHz and the IWDG.
//
// Configuration as the wheel image: flash CONFIG page, erased = defaults
// (PanTiltConfig{}), corrupt = defaults too, reported in BOOT_IDENTITY.
#include "app_service.hpp"
#include "bxcan.hpp"
#include "coopnav/firmware/core/config_access.hpp"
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
  // A stored record if whole and valid; otherwise the defaults (reported in BOOT_IDENTITY).
  firmware::ConfigPageState page = firmware::ConfigPageState::kDefaults;
  const firmware::PanTiltConfig config = firmware::load_or_defaults<firmware::PanTiltConfig>(
      g_config_store, firmware::kPanTiltConfigMagic,
      [](const firmware::PanTiltConfig& c) { return validate(c) == firmware::PanTiltConfigStatus::kOk; }, page);
  g_board.configure(config, g_watchdog.caused_last_reset());
  static firmware::PanTiltConfigAccess access(g_config_store, config);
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
