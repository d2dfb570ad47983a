#include "freestanding_probe.hpp"

#include "coopnav/protocol.hpp"

namespace coopnav::proto::test {
namespace {

bool same(const CanFrame& a, const CanFrame& b) noexcept {
  if (a.id != b.id || a.dlc != b.dlc || a.flags != b.flags) return false;
  for (unsigned i = 0; i < CanFrame::kMaxDlc; ++i) {
    if (a.data[i] != b.data[i]) return false;
  }
  return true;
}

// Decode a frame, encode the result again: the frame must come back bit for bit.
template <typename Msg>
bool frame_round_trip(const CanFrame& frame) noexcept {
  Msg msg{};
  CanFrame again{};
  if constexpr (requires { Msg::kIds; }) {
    std::uint8_t node = kNoNode;
    if (decode(frame, msg, node) != DecodeStatus::kOk) return false;
    if (encode(msg, node, again) != EncodeStatus::kOk) return false;
  } else {
    if (decode(frame, msg) != DecodeStatus::kOk) return false;
    if (encode(msg, again) != EncodeStatus::kOk) return false;
  }
  return same(frame, again);
}

template <typename... Ts>
bool any_round_trip(TypeList<Ts...> /*types*/, const CanFrame& frame) noexcept {
  return (frame_round_trip<Ts>(frame) || ...);
}

}  // namespace

std::uint32_t freestanding_round_trips() noexcept {
  std::uint32_t ok = 0;
  for (const MessageInfo& info : kMessages) {
    // A payload with every signal at raw_max: valid for every signal of the DBC.
    CanFrame frame{};
    frame.id = info.id;
    frame.dlc = info.dlc;
    std::uint64_t bits = 0;
    for (std::size_t s = 0; s < info.signal_count; ++s) {
      const SignalInfo& sig = info.signals[s];
      const std::uint64_t mask = sig.length >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << sig.length) - 1u;
      bits |= (static_cast<std::uint64_t>(sig.raw_max) & mask) << sig.start_bit;
    }
    for (unsigned i = 0; i < CanFrame::kMaxDlc; ++i) frame.data[i] = static_cast<std::uint8_t>(bits >> (8u * i));
    if (any_round_trip(AllMessageTypes{}, frame)) ++ok;
  }
  return ok;
}

}  // namespace coopnav::proto::test
