// Wheel board core; see wheel_board.hpp.
#include "coopnav/firmware/core/wheel_board.hpp"

namespace coopnav::firmware {

WheelBoard::WheelBoard(const WheelBoardHal& hal) noexcept
    : BoardBase(hal.can, hal.watchdog, odometry_period_ticks()), hal_(hal) {}

WheelConfigStatus WheelBoard::configure(const WheelConfig& config, bool watchdog_reset) noexcept {
  const WheelConfigStatus status = validate(config);
  config_ = config;
  if (config_.node_id != proto::kNodeWheelL && config_.node_id != proto::kNodeWheelR)
    config_.node_id = proto::kNodeWheelL;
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

void WheelBoard::update_inputs() noexcept {
  if (config_valid_) {
    encoder_.update(hal_.encoder.count());
    velocity_.update(encoder_.position_counts());
  }
  if (hal_.motor.over_current()) latch(error_flag::kOverCurrent);
}

void WheelBoard::handle_command(const RxMessage& message) noexcept {
  if (message.kind != RxKind::kWheelVelocity) return;
  if (state_ == BoardState::kIdle || state_ == BoardState::kRunning || state_ == BoardState::kTimeout) {
    target_rad_s_ = message.velocity_rad_s;
    command_watchdog_.feed();
    enter(BoardState::kRunning);
  }
}

void WheelBoard::on_enter(BoardState from, BoardState to) noexcept {
  const bool was_driving = from == BoardState::kRunning || from == BoardState::kTimeout;
  const bool driving = to == BoardState::kRunning || to == BoardState::kTimeout;
  const bool was_braking = from == BoardState::kTimeout && config_.timeout_action == TimeoutAction::kBrake;
  if (driving && (!was_driving || was_braking)) {
    loop_.reset(velocity_.velocity_rad_s());  // take over bumplessly from the wheel's actual speed
    stall_.reset();
  }
  if (to == BoardState::kTimeout && config_.timeout_action == TimeoutAction::kBrake) loop_.reset(0.0F);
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

void WheelBoard::send_status() noexcept {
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

}  // namespace coopnav::firmware
