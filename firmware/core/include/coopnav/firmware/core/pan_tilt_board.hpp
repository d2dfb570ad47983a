// coopnav/firmware/core/pan_tilt_board.hpp — the pan-tilt board core (node 3):
// two hobby servos at 50 Hz carrying the cameras.
//
// PAN_TILT_CMD angles are clamped to each servo's limits (Flags bit0/bit1),
// then followed at the servo's slew-rate limit (bit2 while slewing); the pulse
// comes from the per-servo calibration (servo_mapping.hpp). Without a valid
// command for command_timeout_ms: TIMEOUT, holding the position (bit3) or
// slewing to the park angles (bit4 once there), per configuration; the next
// command resumes. EMERGENCY_STOP stops the pulses at once, latched until
// CLEAR_ERRORS. IDLE (before the first command) holds the park angles.
// Status at 50 Hz, heartbeat at 10 Hz (the DBC cycle times), and a status
// frame at once on every state change.
//
// Steppable like the wheel board: tick() once per 1 ms, no clock of its own.
// Memory: about 0.2 KiB inline, no heap. tick() is O(kMaxRxFramesPerTick + 1),
// noexcept, allocation free, real-time safe; configure() is for start-up.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/core/board_base.hpp"
#include "coopnav/firmware/core/board_state.hpp"
#include "coopnav/firmware/core/command_watchdog.hpp"
#include "coopnav/firmware/core/pan_tilt_config.hpp"
#include "coopnav/firmware/core/periodic.hpp"
#include "coopnav/firmware/core/protocol_io.hpp"
#include "coopnav/firmware/core/rx_counters.hpp"
#include "coopnav/firmware/hal/can.hpp"
#include "coopnav/firmware/hal/servo_output.hpp"
#include "coopnav/firmware/hal/watchdog.hpp"
#include "coopnav/shared/rate_limiter.hpp"

namespace coopnav::firmware {

struct PanTiltBoardHal {
  hal::CanPort& can;
  hal::ServoOutput& servos;
  hal::Watchdog& watchdog;
};

class PanTiltBoard : public BoardBase<PanTiltBoard> {
 public:
  static constexpr float kPeriodS = 0.001F;

  explicit PanTiltBoard(const PanTiltBoardHal& hal) noexcept;

  // As WheelBoard::configure(): an invalid configuration latches FAULT with
  // kInvalidConfig and the servos stay off.
  PanTiltConfigStatus configure(const PanTiltConfig& config, bool watchdog_reset) noexcept;

  // The stored configuration could not be read (corrupt record): FAULT with
  // kInvalidConfig under the default node id, outputs off, still reporting.
  void configure_failed(bool watchdog_reset) noexcept;

  // tick(), state(), error_flags(), rx_counters(), ticks(), tx_failures():
  // BoardBase (board_base.hpp).
  std::uint8_t node_id() const noexcept { return config_.node_id; }
  std::uint8_t flags() const noexcept { return flags_; }
  // Commanded (after limits) and current (after the slew limit) angles.
  float commanded_rad(std::size_t servo) const noexcept { return commanded_rad_[servo]; }
  float current_rad(std::size_t servo) const noexcept { return slew_[servo].value(); }
  bool outputs_enabled() const noexcept { return outputs_enabled_; }

 private:
  friend class BoardBase<PanTiltBoard>;
  // BoardBase's hooks.
  void update_inputs() noexcept {}
  void handle_command(const RxMessage& message) noexcept;
  void on_enter(BoardState, BoardState) noexcept {}
  void on_cleared() noexcept;
  void apply_output() noexcept;
  void send_status() noexcept;

  PanTiltBoardHal hal_;
  PanTiltConfig config_{};
  RateLimiter slew_[2];
  float commanded_rad_[2] = {0.0F, 0.0F};
  std::uint8_t flags_ = 0;
  std::uint8_t status_sequence_ = 0;
  bool outputs_enabled_ = false;
};

}  // namespace coopnav::firmware
