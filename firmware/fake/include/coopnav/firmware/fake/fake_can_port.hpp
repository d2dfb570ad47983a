// coopnav/firmware/fake/fake_can_port.hpp — an in-memory CanPort: frames the
// test (or simulator) injects are received by the board, frames the board
// sends are kept for inspection. Filters are applied as SocketCAN does
// (error frames pass them).
//
// Memory: two inline rings of kCapacity frames (~12 KiB), no heap. Every call
// is O(1) (set_filters O(count)), noexcept, real-time safe. Single-threaded.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/firmware/hal/can.hpp"
#include "coopnav/shared/fixed_vector.hpp"

namespace coopnav::firmware::fake {

class FakeCanPort final : public CanPort {
 public:
  static constexpr std::size_t kCapacity = 256;

  CanStatus send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept override;
  CanStatus receive(CanFrame& out, std::uint64_t timeout_ns) noexcept override;
  CanStatus set_filters(const CanFilter* filters, std::size_t count) noexcept override;
  CanBusState bus_state() const noexcept override { return bus_state_; }
  CanCounters counters() const noexcept override { return counters_; }

  // Test side. inject(): a frame arrives from the bus. Returns true if it was
  // queued; false if the filters rejected it or the queue was full (then it
  // is counted in rx_dropped).
  bool inject(const CanFrame& frame) noexcept;
  // Pops the oldest frame the board sent; false when none.
  bool pop_sent(CanFrame& out) noexcept;
  std::size_t sent_pending() const noexcept { return tx_.size; }
  std::size_t received_pending() const noexcept { return rx_.size; }
  std::size_t filter_count() const noexcept { return filters_.size(); }
  const CanFilter& filter(std::size_t i) const noexcept { return filters_[i]; }
  void set_bus_state(CanBusState state) noexcept { bus_state_ = state; }
  void count_bus_off() noexcept { ++counters_.bus_off_events; }
  // Make send() fail with kQueueFull (a saturated bus).
  void set_tx_blocked(bool blocked) noexcept { tx_blocked_ = blocked; }
  void clear() noexcept;

 private:
  struct Ring {
    CanFrame frames[kCapacity];
    std::size_t head = 0;
    std::size_t size = 0;
    bool push(const CanFrame& frame) noexcept;
    bool pop(CanFrame& out) noexcept;
  };
  bool passes_filters(const CanFrame& frame) const noexcept;

  Ring rx_;
  Ring tx_;
  FixedVector<CanFilter, kMaxFilters> filters_;
  CanCounters counters_{};
  CanBusState bus_state_ = CanBusState::kErrorActive;
  bool tx_blocked_ = false;
};

}  // namespace coopnav::firmware::fake
