// coopnav/sim/locked_can_port.hpp — the world's in-process CAN node for a
// host loop on another thread in wall-clock (--realtime) simulation: every
// call takes a spin lock the world thread also holds while it steps the bus.
// Critical sections are one frame copy (host side) or one 1 ms world tick of
// a few microseconds (world side).
//
// All calls noexcept and allocation free; they may spin for one world tick.
#pragma once

#include <atomic>

#include "coopnav/shared/can_port.hpp"

namespace coopnav::sim {

class SpinLock {
 public:
  void lock() noexcept {
    while (flag_.test_and_set(std::memory_order_acquire)) flag_.wait(true, std::memory_order_relaxed);
  }
  void unlock() noexcept {
    flag_.clear(std::memory_order_release);
    flag_.notify_one();
  }

 private:
  std::atomic_flag flag_ = ATOMIC_FLAG_INIT;
};

class SpinLockGuard {
 public:
  explicit SpinLockGuard(SpinLock& l) noexcept : l_(l) { l_.lock(); }
  ~SpinLockGuard() { l_.unlock(); }
  SpinLockGuard(const SpinLockGuard&) = delete;
  SpinLockGuard& operator=(const SpinLockGuard&) = delete;

 private:
  SpinLock& l_;
};

class LockedCanPort final : public CanPort {
 public:
  LockedCanPort(CanPort& inner, SpinLock& lock) noexcept : inner_(inner), lock_(lock) {}
  CanStatus send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept override {
    SpinLockGuard g(lock_);
    (void)timeout_ns;  // never wait while holding the lock
    return inner_.send(frame, 0);
  }
  CanStatus receive(CanFrame& out, std::uint64_t) noexcept override {
    SpinLockGuard g(lock_);
    return inner_.receive(out, 0);
  }
  CanStatus set_filters(const CanFilter* filters, std::size_t count) noexcept override {
    SpinLockGuard g(lock_);
    return inner_.set_filters(filters, count);
  }
  CanBusState bus_state() const noexcept override { return inner_.bus_state(); }
  CanCounters counters() const noexcept override { return inner_.counters(); }

 private:
  CanPort& inner_;
  SpinLock& lock_;
};

}  // namespace coopnav::sim
