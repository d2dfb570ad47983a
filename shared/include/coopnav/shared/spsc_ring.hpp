// coopnav/shared/spsc_ring.hpp — lock-free single-producer/single-consumer ring.
//
// One thread (or ISR) pushes, one other thread pops; neither ever waits on
// the other. Used between the host's real-time loop and its non-real-time
// threads (camera capture, IR sender, telemetry), and on the MCU between an
// ISR and the main loop.
//
// Memory: Capacity * sizeof(T) inline plus two indices on separate cache
// lines; no heap. Capacity must be a power of two; the ring holds Capacity
// elements. push/pop/size are O(1), wait-free, noexcept, real-time safe (ISR
// safe on the MCU where 32-bit atomics are lock-free). T must be trivially
// copyable so a push or pop is a plain copy.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace coopnav {

template <typename T, std::size_t Capacity>
class SpscRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");
  static_assert(std::is_trivially_copyable_v<T>, "SpscRing holds trivially copyable elements");
  static_assert(Capacity <= (std::size_t{1} << 31), "indices are 32-bit");

 public:
  static constexpr std::size_t kCapacity = Capacity;

  // Producer side. Returns false (and counts a drop) when the ring is full.
  bool push(const T& value) noexcept {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    const std::uint32_t tail = tail_.load(std::memory_order_acquire);
    if (static_cast<std::uint32_t>(head - tail) == Capacity) {
      dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
      return false;
    }
    slots_[head & kMask] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Returns false when empty.
  bool pop(T& out) noexcept {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    const std::uint32_t head = head_.load(std::memory_order_acquire);
    if (head == tail) return false;
    out = slots_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Either side; a snapshot that may be stale by the time it is read.
  std::size_t size() const noexcept {
    return static_cast<std::uint32_t>(head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire));
  }
  bool empty() const noexcept { return size() == 0; }
  // Pushes refused because the ring was full (written by the producer only).
  std::uint32_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint32_t kMask = static_cast<std::uint32_t>(Capacity - 1);

  alignas(64) std::atomic<std::uint32_t> head_{0};  // next slot to write (producer)
  std::atomic<std::uint32_t> dropped_{0};
  alignas(64) std::atomic<std::uint32_t> tail_{0};  // next slot to read (consumer)
  alignas(64) T slots_[Capacity] = {};
};

}  // namespace coopnav
