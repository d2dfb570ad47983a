// Pan-tilt board core; see pantilt_board.hpp.
#include "coopnav/firmware/core/pantilt_board.hpp"

namespace coopnav::firmware {

PanTiltBoard::PanTiltBoard(const PanTiltBoardHal& hal) noexcept
    : hal_(hal), status_period_(pantilt_status_period_ticks()), heartbeat_period_(heartbeat_period_ticks()) {}

PanTiltConfigStatus PanTiltBoard::configure(const PanTiltConfig& config, bool watchdog_reset) noexcept {
  const PanTiltConfigStatus status = validate(config);
  config_ = config;
  config_.node_id = kNodePanTilt;
  error_flags_ = watchdog_reset ? error_flag::kWatchdogReset : std::uint8_t{0};
  config_valid_ = status == PanTiltConfigStatus::kOk;
  for (std::size_t i = 0; i < 2; ++i) {
    const ServoCalibration& servo = config_.servo[i];
    if (config_valid_ && !slew_[i].configure(servo.max_slew_rad_s, kPeriodS)) config_valid_ = false;
    commanded_rad_[i] = config_valid_ ? servo.park_angle_rad : 0.0F;
    slew_[i].reset(commanded_rad_[i]);
  }
  CanFilter filters[kRxFilterCount];
  rx_filters(filters);
  hal_.can.set_filters(filters, kRxFilterCount);
  command_watchdog_.configure(config_.command_timeout_ms);
  flags_ = 0;
  if (!config_valid_) {
    error_flags_ = static_cast<std::uint8_t>(error_flags_ | error_flag::kInvalidConfig);
    enter(BoardState::kFault);
    apply_output();
    return status == PanTiltConfigStatus::kOk ? PanTiltConfigStatus::kBadPanCalibration : status;
  }
  enter(BoardState::kIdle);
  apply_output();
  return status;
}

void PanTiltBoard::configure_failed(bool watchdog_reset) noexcept {
  PanTiltConfig invalid;
  invalid.command_timeout_ms = 0;  // an invalid record: configure() latches the fault
  configure(invalid, watchdog_reset);
}

void PanTiltBoard::tick() noexcept {
  if (state_ == BoardState::kBoot) return;
  ++ticks_;
  command_watchdog_.advance();
  drain_rx();
  if (state_ == BoardState::kRunning && command_watchdog_.expired()) enter(BoardState::kTimeout);
  apply_output();
  if (state_changed_) {
    state_changed_ = false;
    send_status();
    status_period_.restart();
  } else if (status_period_.due()) {
    send_status();
  }
  if (heartbeat_period_.due()) {
    check_bus();
    send_heartbeat();
  }
  hal_.watchdog.kick();
}

void PanTiltBoard::drain_rx() noexcept {
  CanFrame frame;
  for (std::size_t i = 0; i < kMaxRxFramesPerTick; ++i) {
    if (hal_.can.receive(frame, 0) != CanStatus::kOk) return;
    const RxMessage message = classify_frame(frame, config_.node_id);
    rx_.count(message.kind);
    if (!is_bad(message.kind)) handle(message);
  }
}

void PanTiltBoard::handle(const RxMessage& message) noexcept {
  switch (message.kind) {
    case RxKind::kEmergencyStop:
      enter(BoardState::kEstop);
      apply_output();  // pulses off now
      break;
    case RxKind::kClearErrors:
      error_flags_ = config_valid_ ? std::uint8_t{0} : error_flag::kInvalidConfig;
      if ((state_ == BoardState::kEstop || state_ == BoardState::kFault) && config_valid_) {
        for (std::size_t i = 0; i < 2; ++i) commanded_rad_[i] = slew_[i].value();  // hold where it is
        enter(BoardState::kIdle);
      }
      break;
    case RxKind::kPanTiltCommand:
      if (state_ == BoardState::kIdle || state_ == BoardState::kRunning || state_ == BoardState::kTimeout) {
        const float requested[2] = {message.pan_rad, message.tilt_rad};
        for (std::size_t i = 0; i < 2; ++i) commanded_rad_[i] = clamp_angle(config_.servo[i], requested[i]);
        flags_ = static_cast<std::uint8_t>(flags_ & ~(pantilt_flag::kPanAtLimit | pantilt_flag::kTiltAtLimit));
        if (commanded_rad_[0] != requested[0]) flags_ |= pantilt_flag::kPanAtLimit;
        if (commanded_rad_[1] != requested[1]) flags_ |= pantilt_flag::kTiltAtLimit;
        command_watchdog_.feed();
        enter(BoardState::kRunning);
      }
      break;
    default:
      break;
  }
}

void PanTiltBoard::enter(BoardState next) noexcept {
  if (next == state_) return;
  state_ = next;
  state_changed_ = true;  // reported at the end of this tick, with the outputs it set
}

void PanTiltBoard::apply_output() noexcept {
  constexpr std::uint8_t kTimeoutFlags = pantilt_flag::kHolding | pantilt_flag::kParked;
  flags_ = static_cast<std::uint8_t>(flags_ & ~(kTimeoutFlags | pantilt_flag::kSlewing));
  if (state_ == BoardState::kBoot || state_ == BoardState::kEstop || state_ == BoardState::kFault) {
    for (std::size_t i = 0; i < 2; ++i) hal_.servos.disable(i);
    outputs_enabled_ = false;
    return;
  }
  bool parked = true;
  for (std::size_t i = 0; i < 2; ++i) {
    float target = commanded_rad_[i];
    if (state_ == BoardState::kTimeout) {
      if (config_.timeout_action == PanTiltTimeoutAction::kPark) {
        target = config_.servo[i].park_angle_rad;
      } else {
        target = slew_[i].value();  // hold: freeze where the servo is now
      }
    }
    slew_[i].step(target);
    if (slew_[i].limiting()) flags_ |= pantilt_flag::kSlewing;
    if (slew_[i].value() != config_.servo[i].park_angle_rad) parked = false;
    hal_.servos.set_pulse_ns(i, angle_to_pulse_ns(config_.servo[i], slew_[i].value()));
  }
  outputs_enabled_ = true;
  if (state_ == BoardState::kTimeout) {
    if (config_.timeout_action == PanTiltTimeoutAction::kHold) flags_ |= pantilt_flag::kHolding;
    if (config_.timeout_action == PanTiltTimeoutAction::kPark && parked) flags_ |= pantilt_flag::kParked;
  }
}

void PanTiltBoard::check_bus() noexcept {
  const CanCounters counters = hal_.can.counters();
  const CanBusState bus = hal_.can.bus_state();
  if (counters.bus_off_events != bus_off_events_seen_ || bus == CanBusState::kBusOff ||
      bus == CanBusState::kErrorPassive) {
    bus_off_events_seen_ = counters.bus_off_events;
    error_flags_ = static_cast<std::uint8_t>(error_flags_ | error_flag::kCanErrors);
  }
}

void PanTiltBoard::send_status() noexcept {
  PanTiltStatus status;
  status.pan_commanded_rad = commanded_rad_[PanTiltConfig::kPan];
  status.tilt_commanded_rad = commanded_rad_[PanTiltConfig::kTilt];
  status.pan_current_rad = slew_[PanTiltConfig::kPan].value();
  status.tilt_current_rad = slew_[PanTiltConfig::kTilt].value();
  status.state = state_;
  status.flags = flags_;
  status.sequence = status_sequence_++;
  CanFrame frame;
  encode_pantilt_status(status, frame);
  send(frame);
}

void PanTiltBoard::send_heartbeat() noexcept {
  BoardHeartbeat heartbeat;
  heartbeat.state = state_;
  heartbeat.error_flags = error_flags_;
  heartbeat.bad_frames = rx_.bad_total();
  heartbeat.uptime_ms = static_cast<std::uint32_t>(ticks_);
  CanFrame frame;
  if (encode_heartbeat(config_.node_id, heartbeat, frame)) send(frame);
}

void PanTiltBoard::send(const CanFrame& frame) noexcept {
  if (hal_.can.send(frame, 0) != CanStatus::kOk) ++tx_failures_;
}

}  // namespace coopnav::firmware
