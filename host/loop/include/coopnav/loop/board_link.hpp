// coopnav/loop/board_link.hpp — the host loop's side of the CAN bus: steps 1
// and 6 of the cycle (docs/mission.md). It drains every frame the boards sent since
// the last cycle (wheel odometry, pan-tilt status, heartbeats), turns the
// wheels' 24-bit encoder counts into wheel-angle increments for the EKF's
// prediction, watches each board's heartbeat, and sends the cycle's commands
// (wheel velocities, pan-tilt angles, the host heartbeat, an emergency stop).
//
// Nodes: wheel left 1, wheel right 2, pan-tilt 3 (protocols/coopnav.dbc).
// Encoder counts wrap at 24 bits; a jump is taken modulo 2^24 into
// [-2^23, 2^23), so increments are exact as long as a wheel turns less than
// 2^23 counts between two odometry frames. Odometry sequence gaps (lost
// frames) are counted; their travel is not lost, because the counts are
// absolute.
//
// Memory: a few scalars per board, no heap. drain() reads at most
// kMaxFramesPerDrain frames (bounded), every call is noexcept, allocation
// free and non-blocking (CanPort with timeout 0): real-time safe.
#pragma once

#include <array>
#include <cstdint>

#include "coopnav/can/protocol_rx_filter.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::loop {

inline constexpr std::uint8_t kWheelLeftNode = 1;
inline constexpr std::uint8_t kWheelRightNode = 2;
inline constexpr std::uint8_t kPanTiltNode = 3;
inline constexpr int kMaxFramesPerDrain = 256;

struct BoardHealth {
  bool heard = false;                  // any heartbeat yet
  std::int64_t last_heartbeat_ns = 0;  // cycle time of the last heartbeat
  proto::BoardState state = proto::BoardState::kBoot;
  std::uint8_t error_flags = 0;
};

struct WheelTrack {
  bool have_count = false;
  std::int32_t last_count = 0;    // raw 24-bit value
  std::int64_t total_counts = 0;  // extended
  std::int64_t taken_counts = 0;  // handed to the EKF so far
  std::uint8_t last_sequence = 0;
  std::uint64_t sequence_gaps = 0;
  double measured_velocity_rad_s = 0.0;
};

struct BoardLinkCounters {
  std::uint64_t frames_received = 0;
  std::uint64_t frames_rejected = 0;  // unknown id, wrong DLC, error frames (ProtocolRxFilter)
  std::uint64_t odometry_frames = 0;
  std::uint64_t send_failures = 0;
  std::uint64_t drain_limit_hits = 0;  // more than kMaxFramesPerDrain frames waiting
};

class BoardLink {
 public:
  BoardLink(CanPort& port, int ticks_per_rev) noexcept;

  // Step 1: reads every waiting frame (at most kMaxFramesPerDrain). `now_ns`
  // stamps the heartbeats.
  void drain(std::int64_t now_ns) noexcept;

  // The wheel rotation since the last call (radians at the wheel, positive =
  // forward), for EkfSlam::predict. Zero until both wheels reported once.
  estimation::WheelIncrement take_increment() noexcept;

  // True when `node` (1, 2 or 3) has sent no heartbeat for more than
  // timeout_ns (counting from `since_ns` if it never did).
  bool silent(std::uint8_t node, std::int64_t now_ns, std::int64_t since_ns, std::int64_t timeout_ns) const noexcept;

  // Step 6. Values outside the DBC's range are refused by the codec (never
  // saturated): the caller clamps to the boards' limits first.
  bool send_wheels(double left_rad_s, double right_rad_s) noexcept;
  bool send_pan_tilt(double pan_rad, double tilt_rad) noexcept;
  bool send_host_heartbeat(proto::HostState state) noexcept;
  bool send_emergency_stop(proto::StopReason reason) noexcept;

  const BoardHealth& health(std::uint8_t node) const noexcept { return health_[index(node)]; }
  const WheelTrack& wheel(std::uint8_t node) const noexcept { return wheels_[node == kWheelRightNode ? 1 : 0]; }
  bool have_pan_tilt() const noexcept { return have_pan_tilt_; }
  double pan_rad() const noexcept { return pan_rad_; }  // the head's current angles (PAN_TILT_STATUS)
  double tilt_rad() const noexcept { return tilt_rad_; }
  const BoardLinkCounters& counters() const noexcept { return counters_; }

 private:
  static std::size_t index(std::uint8_t node) noexcept { return node >= 1 && node <= 3 ? node - 1u : 0u; }
  bool send(const CanFrame& frame) noexcept;
  void on_odometry(std::uint8_t node, const proto::WheelOdometry& odo) noexcept;

  CanPort& port_;
  double rad_per_count_;
  can::ProtocolRxFilter rx_filter_{can::operating_messages()};  // the bootloader range is not the loop's
  std::array<BoardHealth, 3> health_{};
  std::array<WheelTrack, 2> wheels_{};  // left, right
  bool have_pan_tilt_ = false;
  double pan_rad_ = 0.0, tilt_rad_ = 0.0;
  std::uint8_t wheel_counter_[2] = {0, 0};
  std::uint8_t heartbeat_counter_ = 0;
  BoardLinkCounters counters_;
};

}  // namespace coopnav::loop
