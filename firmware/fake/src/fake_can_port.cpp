// In-memory CAN port; see fake_can_port.hpp.
#include "coopnav/firmware/fake/fake_can_port.hpp"

namespace coopnav::firmware::fake {

bool FakeCanPort::Ring::push(const CanFrame& frame) noexcept {
  if (size == kCapacity) return false;
  frames[(head + size) % kCapacity] = frame;
  ++size;
  return true;
}

bool FakeCanPort::Ring::pop(CanFrame& out) noexcept {
  if (size == 0) return false;
  out = frames[head];
  head = (head + 1) % kCapacity;
  --size;
  return true;
}

CanStatus FakeCanPort::send(const CanFrame& frame, std::uint64_t /*timeout_ns*/) noexcept {
  if (frame.dlc > CanFrame::kMaxDlc) return CanStatus::kInvalidArgument;
  if (bus_state_ == CanBusState::kBusOff) return CanStatus::kBusOff;
  if (tx_blocked_ || !tx_.push(frame)) {
    ++counters_.tx_dropped;
    return CanStatus::kQueueFull;
  }
  ++counters_.tx_frames;
  return CanStatus::kOk;
}

CanStatus FakeCanPort::receive(CanFrame& out, std::uint64_t /*timeout_ns*/) noexcept {
  if (!rx_.pop(out)) return CanStatus::kTimeout;
  ++counters_.rx_frames;
  return CanStatus::kOk;
}

CanStatus FakeCanPort::set_filters(const CanFilter* filters, std::size_t count) noexcept {
  if (count > kMaxFilters || (count > 0 && filters == nullptr)) return CanStatus::kInvalidArgument;
  filters_.clear();
  for (std::size_t i = 0; i < count; ++i) filters_.push_back(filters[i]);  // count <= kMaxFilters
  return CanStatus::kOk;
}

bool FakeCanPort::passes_filters(const CanFrame& frame) const noexcept {
  // Error frames bypass the id filters, as on SocketCAN (CAN_RAW_ERR_FILTER).
  if (filters_.empty() || frame.is_error()) return true;
  for (const CanFilter& f : filters_) {
    // Id and mask only, whatever the frame format: extended and remote frames
    // reach the board, whose protocol code must count and drop them.
    if ((frame.id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

bool FakeCanPort::inject(const CanFrame& frame) noexcept {
  if (!passes_filters(frame)) return false;
  if (!rx_.push(frame)) {
    ++counters_.rx_dropped;
    return false;
  }
  return true;
}

bool FakeCanPort::pop_sent(CanFrame& out) noexcept { return tx_.pop(out); }

void FakeCanPort::clear() noexcept {
  rx_.head = rx_.size = 0;
  tx_.head = tx_.size = 0;
  filters_.clear();
  counters_ = CanCounters{};
  bus_state_ = CanBusState::kErrorActive;
  tx_blocked_ = false;
}

}  // namespace coopnav::firmware::fake
