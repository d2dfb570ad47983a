// Pan-tilt board core; see pan_tilt_board.hpp.
#include "coopnav/firmware/core/pan_tilt_board.hpp"

namespace coopnav::firmware {

PanTiltBoard::PanTiltBoard(const PanTiltBoardHal& hal) noexcept
    : BoardBase(hal.can, hal.watchdog, pan_tilt_status_period_ticks()), hal_(hal) {}

PanTiltConfigStatus PanTiltBoard::configure(const PanTiltConfig& config, bool watchdog_reset) noexcept {
  const PanTiltConfigStatus status = validate(config);
  config_ = config;
  config_.node_id = proto::kNodePanTilt;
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
    latch(error_flag::kInvalidConfig);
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

void PanTiltBoard::handle_command(const RxMessage& message) noexcept {
  if (message.kind != RxKind::kPanTiltCommand) return;
  if (state_ == BoardState::kIdle || state_ == BoardState::kRunning || state_ == BoardState::kTimeout) {
    const float requested[2] = {message.pan_rad, message.tilt_rad};
    for (std::size_t i = 0; i < 2; ++i) commanded_rad_[i] = clamp_angle(config_.servo[i], requested[i]);
    flags_ = static_cast<std::uint8_t>(
        flags_ & ~(proto::PanTiltStatusFlags::kPanAtLimit | proto::PanTiltStatusFlags::kTiltAtLimit));
    if (commanded_rad_[0] != requested[0]) flags_ |= proto::PanTiltStatusFlags::kPanAtLimit;
    if (commanded_rad_[1] != requested[1]) flags_ |= proto::PanTiltStatusFlags::kTiltAtLimit;
    command_watchdog_.feed();
    enter(BoardState::kRunning);
  }
}

void PanTiltBoard::on_cleared() noexcept {
  for (std::size_t i = 0; i < 2; ++i) commanded_rad_[i] = slew_[i].value();  // hold where it is
}

void PanTiltBoard::apply_output() noexcept {
  constexpr std::uint8_t kTimeoutFlags = proto::PanTiltStatusFlags::kHolding | proto::PanTiltStatusFlags::kParked;
  flags_ = static_cast<std::uint8_t>(flags_ & ~(kTimeoutFlags | proto::PanTiltStatusFlags::kSlewing));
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
    if (slew_[i].limiting()) flags_ |= proto::PanTiltStatusFlags::kSlewing;
    if (slew_[i].value() != config_.servo[i].park_angle_rad) parked = false;
    hal_.servos.set_pulse_ns(i, angle_to_pulse_ns(config_.servo[i], slew_[i].value()));
  }
  outputs_enabled_ = true;
  if (state_ == BoardState::kTimeout) {
    if (config_.timeout_action == PanTiltTimeoutAction::kHold) flags_ |= proto::PanTiltStatusFlags::kHolding;
    if (config_.timeout_action == PanTiltTimeoutAction::kPark && parked) flags_ |= proto::PanTiltStatusFlags::kParked;
  }
}

void PanTiltBoard::send_status() noexcept {
  proto::PanTiltStatus status;
  status.pan_commanded_rad = commanded_rad_[PanTiltConfig::kPan];
  status.tilt_commanded_rad = commanded_rad_[PanTiltConfig::kTilt];
  status.pan_current_rad = slew_[PanTiltConfig::kPan].value();
  status.tilt_current_rad = slew_[PanTiltConfig::kTilt].value();
  status.state = state_;
  status.flags = flags_;
  status.sequence = status_sequence_++;
  CanFrame frame;
  encode_pan_tilt_status(status, frame);
  send(frame);
}

}  // namespace coopnav::firmware
