// Protocol receive gate (see protocol_rx_filter.hpp).
#include "coopnav/can/protocol_rx_filter.hpp"

#include <algorithm>

#include "monotonic_clock.hpp"

namespace coopnav::can {

std::span<const proto::MessageInfo> operating_messages() noexcept {
  const std::span<const proto::MessageInfo> all(proto::kMessages);
  const auto boot = std::lower_bound(all.begin(), all.end(), proto::kBootloaderIdMin,
                                     [](const proto::MessageInfo& m, std::uint32_t key) { return m.id < key; });
  // The bootloader's messages are the top of the table (test_protocol_rx_filter checks it).
  return all.first(static_cast<std::size_t>(boot - all.begin()));
}

ProtocolRxFilter::ProtocolRxFilter(std::span<const proto::MessageInfo> table) noexcept : table_(table) {
  valid_ = std::adjacent_find(table_.begin(), table_.end(),
                              [](const proto::MessageInfo& a, const proto::MessageInfo& b) { return a.id >= b.id; }) ==
           table_.end();
}

const proto::MessageInfo* ProtocolRxFilter::find(std::uint32_t id) const noexcept {
  if (!valid_) return nullptr;
  const auto it = std::lower_bound(table_.begin(), table_.end(), id,
                                   [](const proto::MessageInfo& m, std::uint32_t key) { return m.id < key; });
  return (it != table_.end() && it->id == id) ? &*it : nullptr;
}

RxVerdict ProtocolRxFilter::classify(const CanFrame& frame) noexcept {
  if (frame.is_error()) {
    ++counters_.error_frames;
    return RxVerdict::kErrorFrame;
  }
  if (frame.is_remote()) {
    ++counters_.remote_frames;
    return RxVerdict::kRemoteFrame;
  }
  if (frame.is_extended()) {
    ++counters_.extended_ids;
    return RxVerdict::kExtendedId;
  }
  const proto::MessageInfo* info = find(frame.id);
  if (info == nullptr) {
    ++counters_.unknown_id;
    return RxVerdict::kUnknownId;
  }
  if (frame.dlc != info->dlc) {
    ++counters_.wrong_dlc;
    return RxVerdict::kWrongDlc;
  }
  ++counters_.accepted;
  return RxVerdict::kAccepted;
}

std::size_t ProtocolRxFilter::kernel_filters(CanFilter* out, std::size_t capacity) const noexcept {
  if (!valid_ || out == nullptr || table_.size() > capacity) return 0;
  for (std::size_t i = 0; i < table_.size(); ++i) {
    out[i] = CanFilter{table_[i].id, CanFrame::kMaxStandardId, false};
  }
  return table_.size();
}

CanStatus receive_protocol_frame(CanPort& port, ProtocolRxFilter& filter, CanFrame& out,
                                 std::uint64_t timeout_ns) noexcept {
  const std::uint64_t deadline = detail::deadline_after(detail::monotonic_now_ns(), timeout_ns);
  for (;;) {
    const std::uint64_t now = detail::monotonic_now_ns();
    const std::uint64_t remaining = now >= deadline ? 0 : deadline - now;
    CanFrame frame;
    const CanStatus status = port.receive(frame, remaining);
    if (status != CanStatus::kOk) return status;
    if (filter.classify(frame) == RxVerdict::kAccepted) {
      out = frame;
      return CanStatus::kOk;
    }
  }
}

}  // namespace coopnav::can
