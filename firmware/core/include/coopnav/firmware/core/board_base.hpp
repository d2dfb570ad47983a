// coopnav/firmware/core/board_base.hpp — what every board core does the same
// way, written once: the 1 kHz tick's order, draining received frames (at
// most kMaxRxFramesPerTick), EMERGENCY_STOP and CLEAR_ERRORS, the command
// watchdog's TIMEOUT, latched faults, the bus check, the heartbeat and the
// status report on every state change. A board (WheelBoard, PanTiltBoard)
// derives from BoardBase<Board> (CRTP: no virtual call in the tick) and
// provides, as private members with `friend class BoardBase<Board>;`:
//
//   std::uint8_t node_id() const      its CAN node id
//   void update_inputs()              after the frames, before the timeout check
//   void handle_command(const RxMessage&)  a frame other than e-stop / clear errors
//   void on_enter(BoardState from, BoardState to)  before a state change
//   void on_cleared()                 CLEAR_ERRORS is taking ESTOP/FAULT to IDLE
//   void apply_output()               drive the actuators for this tick's state
//   void send_status()                its status frame (odometry, pan-tilt status)
//
// Memory: a few dozen bytes inline, no heap. tick() is O(kMaxRxFramesPerTick
// + the board's own work), noexcept, real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/core/board_state.hpp"
#include "coopnav/firmware/core/command_watchdog.hpp"
#include "coopnav/firmware/core/periodic.hpp"
#include "coopnav/firmware/core/protocol_io.hpp"
#include "coopnav/firmware/core/rx_counters.hpp"
#include "coopnav/firmware/core/service_endpoint.hpp"
#include "coopnav/firmware/hal/can.hpp"
#include "coopnav/firmware/hal/watchdog.hpp"

namespace coopnav::firmware {

template <typename Board>
class BoardBase {
 public:
  // Frames drained per tick; more wait for the next tick (a flood cannot
  // starve the control loop). 16 frames/ms is above a 1 Mbit/s bus's ~8.
  static constexpr std::size_t kMaxRxFramesPerTick = 16;

  // One 1 kHz control period.
  void tick() noexcept {
    if (state_ == BoardState::kBoot) return;
    ++ticks_;
    command_watchdog_.advance();
    drain_rx();
    self().update_inputs();
    if (state_ == BoardState::kRunning && command_watchdog_.expired()) enter(BoardState::kTimeout);
    self().apply_output();
    if (state_changed_) {
      state_changed_ = false;
      self().send_status();      // report the change at once ...
      status_period_.restart();  // ... and keep the status cycle from here
    } else if (status_period_.due()) {
      self().send_status();
    }
    if (heartbeat_period_.due()) {
      check_bus();
      send_heartbeat();
    }
    watchdog_.kick();
  }

  BoardState state() const noexcept { return state_; }
  std::uint8_t error_flags() const noexcept { return error_flags_; }
  const RxCounters& rx_counters() const noexcept { return rx_; }
  std::uint64_t ticks() const noexcept { return ticks_; }
  std::uint64_t tx_failures() const noexcept { return tx_failures_; }
  // The BOOT_* service (identity, enter bootloader, configuration); null: none.
  void attach_service(ServiceEndpoint* service) noexcept { service_ = service; }

 protected:
  BoardBase(hal::CanPort& can, hal::Watchdog& watchdog, std::uint32_t status_period_ticks) noexcept
      : can_(can),
        watchdog_(watchdog),
        status_period_(status_period_ticks),
        heartbeat_period_(heartbeat_period_ticks()) {}

  // A state change, reported at the end of the tick it happens in.
  void enter(BoardState next) noexcept {
    if (next == state_) return;
    self().on_enter(state_, next);
    state_ = next;
    state_changed_ = true;
  }

  // Sets error flags; a fault flag (kFaultMask) also enters FAULT, unless the
  // board is in ESTOP (which stays until CLEAR_ERRORS).
  void latch(std::uint8_t flags) noexcept {
    error_flags_ = static_cast<std::uint8_t>(error_flags_ | flags);
    if ((flags & error_flag::kFaultMask) != 0 && state_ != BoardState::kEstop) enter(BoardState::kFault);
  }

  void send(const CanFrame& frame) noexcept {
    if (can_.send(frame, 0) != CanStatus::kOk) ++tx_failures_;
  }

  hal::CanPort& can_;
  hal::Watchdog& watchdog_;
  CommandWatchdog command_watchdog_;
  Periodic status_period_;
  Periodic heartbeat_period_;
  RxCounters rx_;
  BoardState state_ = BoardState::kBoot;
  std::uint8_t error_flags_ = 0;
  bool config_valid_ = false;
  bool state_changed_ = false;
  std::uint64_t ticks_ = 0;
  std::uint64_t tx_failures_ = 0;
  std::uint64_t bus_off_events_seen_ = 0;
  ServiceEndpoint* service_ = nullptr;

 private:
  Board& self() noexcept { return static_cast<Board&>(*this); }

  void drain_rx() noexcept {
    CanFrame frame;
    for (std::size_t i = 0; i < kMaxRxFramesPerTick; ++i) {
      if (can_.receive(frame, 0) != CanStatus::kOk) return;
      const RxMessage message = classify_frame(frame, self().node_id());
      rx_.count(message.kind);
      if (message.kind == RxKind::kService) {
        if (service_ != nullptr) service_->handle(frame, ticks_, error_flags_);
      } else if (!is_bad(message.kind)) {
        handle(message);
      }
    }
  }

  void handle(const RxMessage& message) noexcept {
    switch (message.kind) {
      case RxKind::kEmergencyStop:
        enter(BoardState::kEstop);
        self().apply_output();  // outputs off now, not at the end of the tick
        break;
      case RxKind::kClearErrors:
        error_flags_ = config_valid_ ? std::uint8_t{0} : error_flag::kInvalidConfig;
        if ((state_ == BoardState::kEstop || state_ == BoardState::kFault) && config_valid_) {
          self().on_cleared();
          enter(BoardState::kIdle);
        }
        break;
      default: self().handle_command(message); break;
    }
  }

  // Bus-off since the last check, or error-passive now: kCanErrors (informational).
  void check_bus() noexcept {
    const CanCounters counters = can_.counters();
    const CanBusState bus = can_.bus_state();
    if (counters.bus_off_events != bus_off_events_seen_ || bus == CanBusState::kBusOff ||
        bus == CanBusState::kErrorPassive) {
      bus_off_events_seen_ = counters.bus_off_events;
      latch(error_flag::kCanErrors);
    }
  }

  void send_heartbeat() noexcept {
    BoardHeartbeat heartbeat;
    heartbeat.state = state_;
    heartbeat.error_flags = error_flags_;
    heartbeat.bad_frames = rx_.bad_total();
    heartbeat.uptime_ms = static_cast<std::uint32_t>(ticks_);
    CanFrame frame;
    if (encode_heartbeat(self().node_id(), heartbeat, frame)) send(frame);
  }
};

}  // namespace coopnav::firmware
