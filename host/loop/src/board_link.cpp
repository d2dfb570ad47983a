#include "coopnav/loop/board_link.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::loop {

namespace {
constexpr std::int64_t kCountModulus = std::int64_t{1} << 24;  // EncoderCount is 24 bits
}  // namespace

BoardLink::BoardLink(CanPort& port, int ticks_per_rev) noexcept
    : port_(port), rad_per_count_(ticks_per_rev > 0 ? 2.0 * kPi / ticks_per_rev : 0.0) {}

void BoardLink::on_odometry(std::uint8_t node, const proto::WheelOdometry& odo) noexcept {
  WheelTrack& w = wheels_[node == kWheelRightNode ? 1 : 0];
  ++counters_.odometry_frames;
  if (w.have_count) {
    std::int64_t delta = static_cast<std::int64_t>(odo.encoder_count) - w.last_count;
    delta = ((delta + kCountModulus / 2) % kCountModulus + kCountModulus) % kCountModulus - kCountModulus / 2;
    w.total_counts += delta;
    if (static_cast<std::uint8_t>(w.last_sequence + 1u) != odo.sequence) ++w.sequence_gaps;
  } else {
    w.have_count = true;
    w.total_counts = 0;
    w.taken_counts = 0;
  }
  w.last_count = odo.encoder_count;
  w.last_sequence = odo.sequence;
  w.measured_velocity_rad_s = static_cast<double>(odo.measured_velocity_rad_s);
}

void BoardLink::drain(std::int64_t now_ns) noexcept {
  CanFrame frame;
  int n = 0;
  for (; n < kMaxFramesPerDrain; ++n) {
    if (port_.receive(frame, 0) != CanStatus::kOk) break;
    ++counters_.frames_received;
    if (rx_filter_.classify(frame) != can::RxVerdict::kAccepted) {
      ++counters_.frames_rejected;
      continue;
    }
    std::uint8_t node = 0;
    proto::WheelOdometry odo;
    proto::Heartbeat hb;
    proto::PanTiltStatus pts;
    if (proto::decode(frame, odo, node) == proto::DecodeStatus::kOk) {
      on_odometry(node, odo);
    } else if (proto::decode(frame, hb, node) == proto::DecodeStatus::kOk) {
      BoardHealth& h = health_[index(node)];
      h.heard = true;
      h.last_heartbeat_ns = now_ns;
      h.state = hb.state;
      h.error_flags = hb.error_flags;
    } else if (proto::decode(frame, pts) == proto::DecodeStatus::kOk) {
      have_pan_tilt_ = true;
      pan_rad_ = static_cast<double>(pts.pan_current_rad);
      tilt_rad_ = static_cast<double>(pts.tilt_current_rad);
    }
  }
  if (n == kMaxFramesPerDrain) ++counters_.drain_limit_hits;
}

estimation::WheelIncrement BoardLink::take_increment() noexcept {
  WheelTrack& l = wheels_[0];
  WheelTrack& r = wheels_[1];
  if (!l.have_count || !r.have_count) return {};
  const estimation::WheelIncrement u{static_cast<double>(r.total_counts - r.taken_counts) * rad_per_count_,
                                     static_cast<double>(l.total_counts - l.taken_counts) * rad_per_count_};
  l.taken_counts = l.total_counts;
  r.taken_counts = r.total_counts;
  return u;
}

bool BoardLink::silent(std::uint8_t node, std::int64_t now_ns, std::int64_t since_ns,
                       std::int64_t timeout_ns) const noexcept {
  const BoardHealth& h = health_[index(node)];
  const std::int64_t last = h.heard ? h.last_heartbeat_ns : since_ns;
  return now_ns - last > timeout_ns;
}

bool BoardLink::send(const CanFrame& frame) noexcept {
  if (port_.send(frame, 0) == CanStatus::kOk) return true;
  ++counters_.send_failures;
  return false;
}

bool BoardLink::send_wheels(double left_rad_s, double right_rad_s) noexcept {
  bool ok = true;
  const double v[2] = {left_rad_s, right_rad_s};
  const std::uint8_t nodes[2] = {kWheelLeftNode, kWheelRightNode};
  for (int i = 0; i < 2; ++i) {
    proto::WheelVelocityCmd cmd;
    cmd.velocity_setpoint_rad_s = static_cast<float>(v[i]);
    cmd.counter = wheel_counter_[i]++;
    CanFrame frame;
    if (proto::encode(cmd, nodes[i], frame) != proto::EncodeStatus::kOk) {
      ++counters_.send_failures;
      ok = false;
      continue;
    }
    ok = send(frame) && ok;
  }
  return ok;
}

bool BoardLink::send_pan_tilt(double pan_rad, double tilt_rad) noexcept {
  proto::PanTiltCmd cmd;
  cmd.pan_angle_rad = static_cast<float>(pan_rad);
  cmd.tilt_angle_rad = static_cast<float>(tilt_rad);
  CanFrame frame;
  if (proto::encode(cmd, frame) != proto::EncodeStatus::kOk) {
    ++counters_.send_failures;
    return false;
  }
  return send(frame);
}

bool BoardLink::send_host_heartbeat(proto::HostState state) noexcept {
  proto::HostHeartbeat hb;
  hb.host_state = state;
  hb.counter = heartbeat_counter_++;
  CanFrame frame;
  if (proto::encode(hb, frame) != proto::EncodeStatus::kOk) return false;
  return send(frame);
}

bool BoardLink::send_emergency_stop(proto::StopReason reason) noexcept {
  proto::EmergencyStop e;
  e.reason = reason;
  CanFrame frame;
  if (proto::encode(e, frame) != proto::EncodeStatus::kOk) return false;
  return send(frame);
}

}  // namespace coopnav::loop
