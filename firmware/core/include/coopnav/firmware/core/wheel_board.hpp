// coopnav/firmware/core/wheel_board.hpp — the wheel board core (nodes 1, 2):
// velocity commands in, PI velocity control of one motor, odometry/status
// and heartbeat out, command watchdog, emergency stop and latched faults.
//
// Steppable: the port (bare metal, POSIX, or the simulator in-process) calls
// tick() once per 1 ms with the HAL in its current state; the core has no
// thread, clock or interrupt of its own.
//
// States (BoardState): BOOT until configure(); IDLE until the first valid
// command; RUNNING; TIMEOUT when no valid command for this node arrived for
// command_timeout_ms (ramp the setpoint to 0 or brake, per configuration; the
// next valid command resumes RUNNING); ESTOP (EMERGENCY_STOP: output off in the
// same tick, latched until CLEAR_ERRORS); FAULT (encoder stall, over-current or
// invalid configuration, latched until CLEAR_ERRORS). Every state change sends
// an odometry/status frame at the end of the tick it happens in (with the
// output that tick applied) and restarts the 10 ms odometry cycle.
//
// Memory: about 0.7 KiB inline (the velocity estimator's history), no heap.
// tick() is O(kMaxRxFramesPerTick + 1), noexcept, allocation free and real-time
// safe; configure() is O(1) but meant for start-up.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/core/board_base.hpp"
#include "coopnav/firmware/core/board_state.hpp"
#include "coopnav/firmware/core/command_watchdog.hpp"
#include "coopnav/firmware/core/encoder_tracker.hpp"
#include "coopnav/firmware/core/periodic.hpp"
#include "coopnav/firmware/core/protocol_io.hpp"
#include "coopnav/firmware/core/rx_counters.hpp"
#include "coopnav/firmware/core/velocity_estimator.hpp"
#include "coopnav/firmware/core/wheel_config.hpp"
#include "coopnav/firmware/core/wheel_velocity_loop.hpp"
#include "coopnav/firmware/hal/can.hpp"
#include "coopnav/firmware/hal/encoder_counter.hpp"
#include "coopnav/firmware/hal/motor_driver.hpp"
#include "coopnav/firmware/hal/watchdog.hpp"

namespace coopnav::firmware {

struct WheelBoardHal {
  hal::CanPort& can;
  hal::MotorDriver& motor;
  hal::EncoderCounter& encoder;
  hal::Watchdog& watchdog;
};

class WheelBoard : public BoardBase<WheelBoard> {
 public:
  explicit WheelBoard(const WheelBoardHal& hal) noexcept;

  // Applies a configuration and sets the CAN filters. On an invalid one the
  // board enters FAULT with kInvalidConfig (reporting under config.node_id if
  // that is a wheel node, else node 1) and never drives the motor.
  // `watchdog_reset`: the last reset was the hardware watchdog (ErrorFlags bit3).
  WheelConfigStatus configure(const WheelConfig& config, bool watchdog_reset) noexcept;

  // The stored configuration could not be read (corrupt record): FAULT with
  // kInvalidConfig under the default node id, outputs off, still reporting.
  void configure_failed(bool watchdog_reset) noexcept;

  // tick(), state(), error_flags(), rx_counters(), ticks(), tx_failures():
  // BoardBase (board_base.hpp).
  std::uint8_t node_id() const noexcept { return config_.node_id; }
  float duty() const noexcept { return duty_; }
  float velocity_rad_s() const noexcept { return velocity_.velocity_rad_s(); }
  float setpoint_rad_s() const noexcept { return loop_.setpoint_rad_s(); }
  float target_rad_s() const noexcept { return target_rad_s_; }
  std::int64_t position_counts() const noexcept { return encoder_.position_counts(); }
  const WheelVelocityLoop& loop() const noexcept { return loop_; }

 private:
  friend class BoardBase<WheelBoard>;
  // BoardBase's hooks.
  void update_inputs() noexcept;
  void handle_command(const RxMessage& message) noexcept;
  void on_enter(BoardState from, BoardState to) noexcept;
  void on_cleared() noexcept {}
  void apply_output() noexcept;
  void send_status() noexcept;  // the odometry/status frame

  WheelBoardHal hal_;
  WheelConfig config_{};
  WheelVelocityLoop loop_;
  StallDetector stall_;
  EncoderTracker encoder_;
  VelocityEstimator velocity_;
  std::uint8_t odometry_sequence_ = 0;
  float target_rad_s_ = 0.0F;
  float duty_ = 0.0F;
};

}  // namespace coopnav::firmware
