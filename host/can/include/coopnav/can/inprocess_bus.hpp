// coopnav/can/inprocess_bus.hpp — a CAN bus inside one process: several nodes
// (each a coopnav::CanPort) for unit tests, the one-command demo and the
// lock-step simulator, with SocketCAN's semantics:
//   - acceptance filters per node (CanFilter, 0 filters = accept all);
//   - own-frame echo off by default (InProcessNodeConfig::receive_own_frames);
//   - a bounded receive queue per node (kQueueCapacity); a frame arriving at
//     a full queue is dropped and counted in that node's rx_dropped, like the
//     kernel's socket queue (the sender is not told: on CAN nobody is);
//   - deterministic order: every node sees frames in the order they were
//     sent (one global order), receivers served in the order they were added.
//
// Delivery modes:
//   kImmediate  send() puts the frame in the receivers' queues at once.
//   kStepped    send() puts the frame in the bus's in-flight list
//               (kMaxInFlight, overflow = kQueueFull, counted in tx_dropped);
//               deliver() hands every in-flight frame to the receivers, in
//               send order. A lock-step simulator calls deliver() once per
//               step, so frames sent in step k are received in step k + 1.
//
// Timestamps: frames are stamped at delivery with the bus clock: the manual
// time set by set_time_ns() (simulation), or CLOCK_MONOTONIC until that is
// first called.
//
// Memory: everything inline, sizeof(InProcessBus) ≈ kMaxNodes * kQueueCapacity
// * 24 B + kMaxInFlight * 32 B ≈ 80 KB; no heap. Keep it static or in an
// object allocated at start-up.
// Threads: all calls are thread safe (one mutex per bus; receive() with a
// timeout waits on a condition variable). Real time: allocation free and
// bounded (send: O(kMaxNodes), receive: O(1), deliver: O(in-flight *
// kMaxNodes)); the mutex can cause priority inversion when threads of
// different priority share a bus, so it is meant for simulation and tests,
// not for a hard-real-time loop sharing the bus with non-RT threads.
#pragma once

#include <array>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>

#include "coopnav/shared/can_port.hpp"
#include "coopnav/shared/fixed_vector.hpp"

namespace coopnav::can {

class InProcessBus;

struct InProcessNodeConfig {
  bool receive_own_frames = false;  // like CAN_RAW_RECV_OWN_MSGS
};

class InProcessNode final : public CanPort {
 public:
  static constexpr std::size_t kQueueCapacity = 256;  // frames per node

  InProcessNode() noexcept = default;
  InProcessNode(const InProcessNode&) = delete;
  InProcessNode& operator=(const InProcessNode&) = delete;

  // kOk; kInvalidArgument (dlc > 8, id out of range, error flag); kBusOff or
  // kInterfaceDown when the bus is set to that state (dropped, counted);
  // kQueueFull in kStepped mode when the in-flight list is full (dropped,
  // counted). The timeout is not used: the bus never makes a sender wait.
  CanStatus send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept override;
  // kOk; kTimeout when the queue stays empty for timeout_ns; kInterfaceDown
  // when the bus is set to kDown.
  CanStatus receive(CanFrame& out, std::uint64_t timeout_ns) noexcept override;
  CanStatus set_filters(const CanFilter* filters, std::size_t count) noexcept override;
  CanBusState bus_state() const noexcept override;
  CanCounters counters() const noexcept override;

  // Frames waiting in this node's receive queue.
  std::size_t queued() const noexcept;

 private:
  friend class InProcessBus;
  bool accepts(const CanFrame& frame) const noexcept;  // bus mutex held
  void push(const CanFrame& frame) noexcept;           // bus mutex held

  InProcessBus* bus_ = nullptr;
  std::size_t index_ = 0;
  InProcessNodeConfig config_{};
  FixedVector<CanFilter, kMaxFilters> filters_;
  std::array<CanFrame, kQueueCapacity> queue_{};
  std::size_t head_ = 0;  // next to pop
  std::size_t size_ = 0;
  CanCounters counters_{};
};

enum class InProcessDelivery : std::uint8_t { kImmediate, kStepped };

class InProcessBus {
 public:
  static constexpr std::size_t kMaxNodes = 8;
  static constexpr std::size_t kMaxInFlight = 1024;  // kStepped: sent, not yet delivered

  explicit InProcessBus(InProcessDelivery delivery = InProcessDelivery::kImmediate) noexcept;
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  // Adds a node; nullptr when kMaxNodes nodes exist. The node lives as long
  // as the bus. Configuration time (allocation free nevertheless).
  InProcessNode* add_node(const InProcessNodeConfig& config = {}) noexcept;

  // kStepped: delivers every in-flight frame in send order; returns how many
  // frames were delivered (sent, not receptions). kImmediate: returns 0.
  std::size_t deliver() noexcept;
  std::size_t in_flight() const noexcept;

  // Sets the bus clock used for timestamps (simulated time, ns).
  void set_time_ns(std::uint64_t time_ns) noexcept;

  // Fault injection: every node reports `state`; kBusOff makes send() fail
  // with kBusOff, kDown makes send() and receive() fail with kInterfaceDown.
  // Both drop and count the frame. kErrorActive restores normal operation.
  // Each node counts the transition like a SocketCAN port would: entering
  // kBusOff -> bus_off_events, kErrorPassive -> error_passive_events,
  // kBusOff -> kErrorActive -> restarts, leaving kDown -> reopens.
  void set_state(CanBusState state) noexcept;
  CanBusState state() const noexcept;

  InProcessDelivery delivery() const noexcept { return delivery_; }

 private:
  friend class InProcessNode;
  struct InFlight {
    CanFrame frame;
    std::size_t sender = 0;
  };
  CanStatus send_from(InProcessNode& sender, const CanFrame& frame) noexcept;
  void distribute(const CanFrame& frame, std::size_t sender) noexcept;  // mutex held
  std::uint64_t now_ns() const noexcept;                                // mutex held

  mutable std::mutex mutex_;
  std::condition_variable arrived_;
  InProcessDelivery delivery_;
  std::array<InProcessNode, kMaxNodes> nodes_{};
  std::size_t node_count_ = 0;
  std::array<InFlight, kMaxInFlight> in_flight_{};
  std::size_t in_flight_count_ = 0;
  bool manual_clock_ = false;
  std::uint64_t time_ns_ = 0;
  CanBusState state_ = CanBusState::kErrorActive;
};

}  // namespace coopnav::can
