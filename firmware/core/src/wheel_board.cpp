// Wheel board core; see wheel_board.hpp.
#include "coopnav/firmware/core/wheel_board.hpp"

namespace coopnav::firmware {

WheelBoard::WheelBoard(const WheelBoardHal& hal) noexcept
    : hal_(hal), odometry_period_(odometry_period_ticks()), heartbeat_period_(heartbeat_period_ticks()) {}

WheelConfigStatus WheelBoard::configure(const WheelConfig& config, bool watchdog_reset) noexcept {
  const WheelConfigStatus status = validate(config);
  config_ = config;
  if (config_.node_id != kNodeWheelLeft && config_.node_id != kNodeWheelRight) config_.node_id = kNodeWheelLeft;
  error_flags_ = watchdog_reset ? error_flag::kWatchdogReset : std::uint8_t{0};
  encoder_.reset(hal_.encoder.count());
  config_valid_ = status == WheelConfigStatus::kOk && loop_.configure(config_) &&
                  velocity_.configure(config_.velocity_window_ticks, config_.counts_per_rev,
                                      WheelVelocityLoop::kPeriodS, encoder_.position_counts());
  CanFilter filters[kRxFilterCount];
  rx_filters(filters);
  hal_.can.set_filters(filters, kRxFilterCount);
  hal_.motor.coast();
  duty_ = 0.0F;
  target_rad_s_ = 0.0F;
  if (!config_valid_) {
    latch(error_flag::kInvalidConfig);
    return status == WheelConfigStatus::kOk ? WheelConfigStatus::kBadGains : status;
  }
  stall_.configure(config_);
  command_watchdog_.configure(config_.command_timeout_ms);  // one tick per millisecond
  enter(BoardState::kIdle);
  return status;
}

void WheelBoard::configure_failed(bool watchdog_reset) noexcept {
  WheelConfig invalid;
  invalid.command_timeout_ms = 0;  // an invalid record: configure() latches the fault
  configure(invalid, watchdog_reset);
}

void WheelBoard::tick() noexcept {
  if (state_ == BoardState::kBoot) return;
  ++ticks_;
  command_watchdog_.advance();
  drain_rx();
  if (config_valid_) {
    encoder_.update(hal_.encoder.count());
    velocity_.update(encoder_.position_counts());
  }
  if (hal_.motor.over_current()) latch(error_flag::kOverCurrent);
  if (state_ == BoardState::kRunning && command_watchdog_.expired()) enter(BoardState::kTimeout);
  apply_output();
  if (state_changed_) {
    state_changed_ = false;
    send_odometry();             // report the change at once ...
    odometry_period_.restart();  // ... and keep the 10 ms cycle from here
  } else if (odometry_period_.due()) {
    send_odometry();
  }
  if (heartbeat_period_.due()) {
    check_bus();
    send_heartbeat();
  }
  hal_.watchdog.kick();
}

void WheelBoard::drain_rx() noexcept {
  CanFrame frame;
  for (std::size_t i = 0; i < kMaxRxFramesPerTick; ++i) {
    if (hal_.can.receive(frame, 0) != CanStatus::kOk) return;
    const RxMessage message = classify_frame(frame, config_.node_id);
    rx_.count(message.kind);
    if (!is_bad(message.kind)) handle(message);
  }
}

void WheelBoard::handle(const RxMessage& message) noexcept {
  switch (message.kind) {
    case RxKind::kEmergencyStop:
      enter(BoardState::kEstop);
      apply_output();  // output off now, not at the end of the tick
      break;
    case RxKind::kClearErrors:
      error_flags_ = config_valid_ ? std::uint8_t{0} : error_flag::kInvalidConfig;
      if ((state_ == BoardState::kEstop || state_ == BoardState::kFault) && config_valid_) enter(BoardState::kIdle);
      break;
    case RxKind::kWheelVelocity:
      if (state_ == BoardState::kIdle || state_ == BoardState::kRunning || state_ == BoardState::kTimeout) {
        target_rad_s_ = message.velocity_rad_s;
        command_watchdog_.feed();
        enter(BoardState::kRunning);
      }
      break;
    default:
      break;
  }
}

void WheelBoard::enter(BoardState next) noexcept {
  if (next == state_) return;
  const bool was_driving = state_ == BoardState::kRunning || state_ == BoardState::kTimeout;
  const bool driving = next == BoardState::kRunning || next == BoardState::kTimeout;
  const bool was_braking = state_ == BoardState::kTimeout && config_.timeout_action == TimeoutAction::kBrake;
  if (driving && (!was_driving || was_braking)) {
    loop_.reset(velocity_.velocity_rad_s());  // take over bumplessly from the wheel's actual speed
    stall_.reset();
  }
  if (next == BoardState::kTimeout && config_.timeout_action == TimeoutAction::kBrake) loop_.reset(0.0F);
  state_ = next;
  state_changed_ = true;  // reported at the end of this tick, with the outputs it set
}

void WheelBoard::latch(std::uint8_t flags) noexcept {
  error_flags_ = static_cast<std::uint8_t>(error_flags_ | flags);
  if ((flags & error_flag::kFaultMask) != 0 && state_ != BoardState::kEstop) enter(BoardState::kFault);
}

void WheelBoard::apply_output() noexcept {
  switch (state_) {
    case BoardState::kRunning:
      duty_ = loop_.step(target_rad_s_, velocity_.velocity_rad_s());
      hal_.motor.set_duty(duty_);
      break;
    case BoardState::kTimeout:
      if (config_.timeout_action == TimeoutAction::kBrake) {
        duty_ = 0.0F;
        hal_.motor.brake();
      } else {
        duty_ = loop_.step(0.0F, velocity_.velocity_rad_s());
        hal_.motor.set_duty(duty_);
      }
      break;
    default:  // BOOT, IDLE, ESTOP, FAULT: no drive
      duty_ = 0.0F;
      hal_.motor.coast();
      return;
  }
  if (stall_.update(duty_, encoder_.position_counts())) {
    latch(error_flag::kEncoderStall);
    duty_ = 0.0F;
    hal_.motor.coast();
  }
}

void WheelBoard::check_bus() noexcept {
  const CanCounters counters = hal_.can.counters();
  const CanBusState bus = hal_.can.bus_state();
  if (counters.bus_off_events != bus_off_events_seen_ || bus == CanBusState::kBusOff ||
      bus == CanBusState::kErrorPassive) {
    bus_off_events_seen_ = counters.bus_off_events;
    latch(error_flag::kCanErrors);
  }
}

void WheelBoard::send_odometry() noexcept {
  WheelOdometry odometry;
  odometry.encoder_counts = encoder_.position_counts();
  odometry.velocity_rad_s = velocity_.velocity_rad_s();
  odometry.duty = duty_;
  odometry.state = state_;
  odometry.error_flags = error_flags_;
  odometry.sequence = odometry_sequence_++;
  CanFrame frame;
  if (encode_wheel_odometry(config_.node_id, odometry, frame)) send(frame);
}

void WheelBoard::send_heartbeat() noexcept {
  BoardHeartbeat heartbeat;
  heartbeat.state = state_;
  heartbeat.error_flags = error_flags_;
  heartbeat.bad_frames = rx_.bad_total();
  heartbeat.uptime_ms = static_cast<std::uint32_t>(ticks_);
  CanFrame frame;
  if (encode_heartbeat(config_.node_id, heartbeat, frame)) send(frame);
}

void WheelBoard::send(const CanFrame& frame) noexcept {
  if (hal_.can.send(frame, 0) != CanStatus::kOk) ++tx_failures_;
}

}  // namespace coopnav::firmware
