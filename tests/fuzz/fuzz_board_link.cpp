// Fuzz target: the host loop's CAN side (host/loop board_link) fed arbitrary
// frame sequences, drained in arbitrary batches, as the cycle does
// (docs/mission.md, steps 1 and 6).
//
// Invariants (a model of board_link.hpp's rules, written out again here):
//  - frames_received counts every frame read; frames_rejected those the
//    protocol gate refuses; at most kMaxFramesPerDrain frames per drain();
//  - the wheel increment is finite and equals, for each wheel, the sum of the
//    24-bit count jumps taken modulo 2^24 into [-2^23, 2^23), times 2 pi /
//    ticks_per_rev; zero until both wheels reported;
//  - sequence gaps are the odometry frames whose sequence is not the last + 1;
//  - a heartbeat marks its node heard with the drain's time and its state;
//  - pan/tilt angles are finite and inside the DBC range;
//  - what BoardLink sends always decodes with the codec (fuzz_support.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coopnav/common/angles.hpp"
#include "coopnav/loop/board_link.hpp"
#include "fuzz_support.hpp"
#include "scripted_can_port.hpp"

using namespace coopnav;
using coopnav::fuzz::Bytes;

namespace {

struct WheelModel {
  bool have = false;
  std::int32_t last = 0;
  std::uint8_t sequence = 0;
  std::int64_t total = 0;
  std::int64_t taken = 0;
  std::uint64_t gaps = 0;
};

std::int64_t wrap24(std::int64_t delta) {
  constexpr std::int64_t m = std::int64_t{1} << 24;
  delta %= m;
  if (delta < -m / 2) delta += m;
  if (delta >= m / 2) delta -= m;
  return delta;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(data, size);
  const int ticks_per_rev = 1 + in.u16();
  const double rad_per_count = 2.0 * kPi / ticks_per_rev;
  fuzz::ScriptedCanPort port;
  loop::BoardLink link(port, ticks_per_rev);
  can::ProtocolRxFilter gate{can::operating_messages()};  // the loop's gate, as BoardLink's
  WheelModel wheels[2];
  std::uint64_t received = 0, rejected = 0, odometry = 0;
  std::int64_t now_ns = 0;

  while (!in.empty()) {
    // One cycle: a batch of frames (0..300, so the drain limit is reached), one drain.
    const std::uint8_t op = in.u8();
    const int batch = (op & 0x80u) != 0 ? 256 + (op & 0x3F) : (op & 0x0F);
    port.incoming.clear();
    port.next = 0;
    for (int i = 0; i < batch && !in.empty(); ++i) port.incoming.push_back(fuzz::frame_from(in));
    now_ns += 1'000'000 + static_cast<std::int64_t>(in.u8()) * 1000;
    link.drain(now_ns);
    const std::size_t read = port.next;
    FUZZ_CHECK(read == std::min<std::size_t>(port.incoming.size(), loop::kMaxFramesPerDrain),
               "drain read " + std::to_string(read) + " of " + std::to_string(port.incoming.size()));
    // The model, over the frames that were read.
    for (std::size_t i = 0; i < read; ++i) {
      const CanFrame& f = port.incoming[i];
      ++received;
      if (gate.classify(f) != can::RxVerdict::kAccepted) {
        ++rejected;
        continue;
      }
      fuzz::check_codec_round_trip(f);
      proto::WheelOdometry odo;
      proto::Heartbeat hb;
      std::uint8_t node = 0;
      if (decode(f, odo, node) == proto::DecodeStatus::kOk) {
        ++odometry;
        WheelModel& w = wheels[node == loop::kWheelRightNode ? 1 : 0];
        if (w.have) {
          w.total += wrap24(static_cast<std::int64_t>(odo.encoder_count) - w.last);
          if (static_cast<std::uint8_t>(w.sequence + 1u) != odo.sequence) ++w.gaps;
        } else {
          w.have = true;
          w.total = w.taken = 0;
        }
        w.last = odo.encoder_count;
        w.sequence = odo.sequence;
      } else if (decode(f, hb, node) == proto::DecodeStatus::kOk) {
        const loop::BoardHealth& h = link.health(node);
        FUZZ_CHECK(h.heard && h.last_heartbeat_ns == now_ns, "a heartbeat was not recorded");
      }
    }
    const loop::BoardLinkCounters& c = link.counters();
    FUZZ_CHECK(c.frames_received == received, "frames_received");
    FUZZ_CHECK(c.frames_rejected == rejected, "frames_rejected");
    FUZZ_CHECK(c.odometry_frames == odometry, "odometry_frames");
    for (std::uint8_t node : {loop::kWheelLeftNode, loop::kWheelRightNode}) {
      const WheelModel& w = wheels[node == loop::kWheelRightNode ? 1 : 0];
      const loop::WheelTrack& t = link.wheel(node);
      FUZZ_CHECK(t.have_count == w.have, "have_count");
      if (w.have) {
        FUZZ_CHECK(t.total_counts == w.total,
                   "total_counts " + std::to_string(t.total_counts) + " != model " + std::to_string(w.total));
        FUZZ_CHECK(t.sequence_gaps == w.gaps, "sequence_gaps");
        FUZZ_CHECK(std::isfinite(t.measured_velocity_rad_s), "measured velocity not finite");
      }
    }
    if (link.have_pan_tilt()) {
      const double limit = proto::PanTiltStatus::kSignals[0].maximum + 1e-6;
      FUZZ_CHECK(std::isfinite(link.pan_rad()) && std::fabs(link.pan_rad()) <= limit, "pan out of range");
      FUZZ_CHECK(std::isfinite(link.tilt_rad()) && std::fabs(link.tilt_rad()) <= limit, "tilt out of range");
    }
    // Every other cycle the EKF takes the increment.
    if ((op & 0x40u) != 0) {
      const estimation::WheelIncrement u = link.take_increment();
      FUZZ_CHECK(std::isfinite(u.left_rad) && std::isfinite(u.right_rad), "increment not finite");
      if (wheels[0].have && wheels[1].have) {
        const double want_left = static_cast<double>(wheels[0].total - wheels[0].taken) * rad_per_count;
        const double want_right = static_cast<double>(wheels[1].total - wheels[1].taken) * rad_per_count;
        FUZZ_CHECK(u.left_rad == want_left && u.right_rad == want_right, "increment differs from the model");
        wheels[0].taken = wheels[0].total;
        wheels[1].taken = wheels[1].total;
      } else {
        FUZZ_CHECK(u.left_rad == 0.0 && u.right_rad == 0.0, "an increment before both wheels reported");
      }
    }
    // Step 6 with values from the input: refused or sent as decodable frames.
    if ((op & 0x20u) != 0) {
      port.sent.clear();
      link.send_wheels(static_cast<double>(in.f32()), static_cast<double>(in.f32()));
      link.send_pan_tilt(static_cast<double>(in.f32()), static_cast<double>(in.f32()));
      link.send_host_heartbeat(static_cast<proto::HostState>(in.u8() & 7u));
      link.send_emergency_stop(static_cast<proto::StopReason>(in.u8() & 7u));
      for (const CanFrame& f : port.sent) {
        FUZZ_CHECK(fuzz::check_codec_round_trip(f) == 1,
                   "BoardLink sent a frame the codec refuses: " + fuzz::describe(f));
      }
    }
  }
  return 0;
}
