// board_app.hpp — what every STM32F103 board image does once its own devices
// are initialised: load the configuration page (config_access.hpp: the
// stored record, or the defaults and why), configure the core, serve the
// board's configuration and the bootloader requests over CAN
// (ServiceEndpoint), start the IWDG and tick the core at 1 kHz for ever.
//
// No heap: the configuration access and the service endpoint are
// function-local statics (one image runs one board). Never returns; a
// service request ends in reset_for() (app_service.hpp).
#pragma once

#include <cstdint>

#include "app_service.hpp"
#include "bxcan.hpp"
#include "coopnav/firmware/core/config_access.hpp"
#include "system_devices.hpp"

namespace coopnav::stm32f1 {

struct BoardAppDevices {
  Bxcan& can;
  IwdgWatchdog& watchdog;
  SysTickSource& tick;
  FlashConfigStore& config_store;
};

// `Board` is a core (WheelBoard, PanTiltBoard) taking a `Config`; the caller
// has called watchdog.read_reset_cause() and initialised CAN and its outputs.
template <typename Config, typename Board>
[[noreturn]] void run_board_app(Board& board, const BoardAppDevices& d, const boot::AppIdentity& identity,
                                std::uint32_t watchdog_timeout_ms) noexcept {
  firmware::ConfigPageState page = firmware::ConfigPageState::kDefaults;
  const Config config = firmware::load_or_defaults<Config>(d.config_store, page);
  board.configure(config, d.watchdog.caused_last_reset());
  static firmware::BoardConfigAccess<Config> access(d.config_store, config);
  static firmware::ServiceEndpoint service(d.can, config.node_id, app_service_identity(identity, page), &access);
  board.attach_service(&service);
  d.watchdog.start(watchdog_timeout_ms);
  d.tick.init();
  for (;;) {
    d.tick.wait_next();
    board.tick();
    if (service.request() != firmware::ServiceRequest::kNone) reset_for(service.request());
  }
}

}  // namespace coopnav::stm32f1
