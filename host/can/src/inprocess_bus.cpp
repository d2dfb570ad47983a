// In-process CAN bus (see inprocess_bus.hpp).
#include "coopnav/can/inprocess_bus.hpp"

#include <algorithm>
#include <chrono>

#include "monotonic_clock.hpp"

namespace coopnav::can {
namespace {

bool valid_for_sending(const CanFrame& frame) noexcept {
  if (frame.dlc > CanFrame::kMaxDlc || frame.is_error()) return false;
  return frame.id <= (frame.is_extended() ? CanFrame::kMaxExtendedId : CanFrame::kMaxStandardId);
}

}  // namespace

// ------------------------------------------------------------------ node

CanStatus InProcessNode::send(const CanFrame& frame, std::uint64_t /*timeout_ns*/) noexcept {
  if (bus_ == nullptr) return CanStatus::kInterfaceDown;
  return bus_->send_from(*this, frame);
}

CanStatus InProcessNode::receive(CanFrame& out, std::uint64_t timeout_ns) noexcept {
  if (bus_ == nullptr) return CanStatus::kInterfaceDown;
  std::unique_lock lock(bus_->mutex_);
  const auto ready = [this] { return size_ != 0 || bus_->state_ == CanBusState::kDown; };
  if (!ready() && timeout_ns > 0) {
    // Clamp: a "for ever" timeout must not overflow steady_clock arithmetic.
    const std::uint64_t capped = std::min<std::uint64_t>(timeout_ns, 86'400'000'000'000ULL);
    bus_->arrived_.wait_for(lock, std::chrono::nanoseconds(static_cast<std::int64_t>(capped)), ready);
  }
  if (bus_->state_ == CanBusState::kDown) return CanStatus::kInterfaceDown;
  if (size_ == 0) return CanStatus::kTimeout;
  out = queue_[head_];
  head_ = (head_ + 1) % kQueueCapacity;
  --size_;
  ++counters_.rx_frames;
  return CanStatus::kOk;
}

CanStatus InProcessNode::set_filters(const CanFilter* filters, std::size_t count) noexcept {
  if (count > kMaxFilters || (count > 0 && filters == nullptr)) return CanStatus::kInvalidArgument;
  if (bus_ == nullptr) return CanStatus::kInterfaceDown;
  const std::lock_guard lock(bus_->mutex_);
  filters_.clear();
  for (std::size_t i = 0; i < count; ++i) filters_.push_back(filters[i]);  // count <= kMaxFilters
  return CanStatus::kOk;
}

CanBusState InProcessNode::bus_state() const noexcept { return bus_ == nullptr ? CanBusState::kDown : bus_->state(); }

CanCounters InProcessNode::counters() const noexcept {
  if (bus_ == nullptr) return counters_;
  const std::lock_guard lock(bus_->mutex_);
  return counters_;
}

std::size_t InProcessNode::queued() const noexcept {
  if (bus_ == nullptr) return 0;
  const std::lock_guard lock(bus_->mutex_);
  return size_;
}

bool InProcessNode::accepts(const CanFrame& frame) const noexcept {
  if (filters_.empty()) return true;
  for (const CanFilter& f : filters_) {
    if (f.matches(frame)) return true;
  }
  return false;
}

void InProcessNode::push(const CanFrame& frame) noexcept {
  if (size_ == kQueueCapacity) {
    ++counters_.rx_dropped;
    return;
  }
  queue_[(head_ + size_) % kQueueCapacity] = frame;
  ++size_;
}

// ------------------------------------------------------------------ bus

InProcessBus::InProcessBus(InProcessDelivery delivery) noexcept : delivery_(delivery) {}

InProcessNode* InProcessBus::add_node(const InProcessNodeConfig& config) noexcept {
  const std::lock_guard lock(mutex_);
  if (node_count_ == kMaxNodes) return nullptr;
  InProcessNode& node = nodes_[node_count_];
  node.bus_ = this;
  node.index_ = node_count_;
  node.config_ = config;
  ++node_count_;
  return &node;
}

CanStatus InProcessBus::send_from(InProcessNode& sender, const CanFrame& frame) noexcept {
  if (!valid_for_sending(frame)) return CanStatus::kInvalidArgument;
  {
    const std::lock_guard lock(mutex_);
    if (state_ == CanBusState::kBusOff || state_ == CanBusState::kDown) {
      ++sender.counters_.tx_dropped;
      return state_ == CanBusState::kBusOff ? CanStatus::kBusOff : CanStatus::kInterfaceDown;
    }
    if (delivery_ == InProcessDelivery::kStepped) {
      if (in_flight_count_ == kMaxInFlight) {
        ++sender.counters_.tx_dropped;
        return CanStatus::kQueueFull;
      }
      in_flight_[in_flight_count_++] = InFlight{frame, sender.index_};
      ++sender.counters_.tx_frames;
      return CanStatus::kOk;
    }
    distribute(frame, sender.index_);
    ++sender.counters_.tx_frames;
  }
  arrived_.notify_all();
  return CanStatus::kOk;
}

void InProcessBus::distribute(const CanFrame& frame, std::size_t sender) noexcept {
  CanFrame stamped = frame;
  stamped.timestamp_ns = now_ns();
  for (std::size_t i = 0; i < node_count_; ++i) {
    InProcessNode& node = nodes_[i];
    if (i == sender && !node.config_.receive_own_frames) continue;
    if (node.accepts(stamped)) node.push(stamped);
  }
}

std::size_t InProcessBus::deliver() noexcept {
  std::size_t delivered = 0;
  {
    const std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < in_flight_count_; ++i) {
      distribute(in_flight_[i].frame, in_flight_[i].sender);
    }
    delivered = in_flight_count_;
    in_flight_count_ = 0;
  }
  if (delivered > 0) arrived_.notify_all();
  return delivered;
}

std::size_t InProcessBus::in_flight() const noexcept {
  const std::lock_guard lock(mutex_);
  return in_flight_count_;
}

void InProcessBus::set_time_ns(std::uint64_t time_ns) noexcept {
  const std::lock_guard lock(mutex_);
  manual_clock_ = true;
  time_ns_ = time_ns;
}

void InProcessBus::set_state(CanBusState state) noexcept {
  {
    const std::lock_guard lock(mutex_);
    if (state != state_) {
      for (std::size_t i = 0; i < node_count_; ++i) {
        CanCounters& c = nodes_[i].counters_;
        if (state == CanBusState::kBusOff) ++c.bus_off_events;
        if (state == CanBusState::kErrorPassive) ++c.error_passive_events;
        if (state_ == CanBusState::kBusOff && state == CanBusState::kErrorActive) ++c.restarts;
        if (state_ == CanBusState::kDown) ++c.reopens;
      }
    }
    state_ = state;
  }
  arrived_.notify_all();  // receivers waiting on a bus that went down return
}

CanBusState InProcessBus::state() const noexcept {
  const std::lock_guard lock(mutex_);
  return state_;
}

std::uint64_t InProcessBus::now_ns() const noexcept { return manual_clock_ ? time_ns_ : detail::monotonic_now_ns(); }

}  // namespace coopnav::can
