// coopnav/rt/lockstep_clock.hpp — the clock of a lock-step simulation, for
// rt::PeriodicLoop: simulated time, and sleep_until(deadline) hands the turn
// to the world thread, which advances the world to the deadline and hands it
// back. Exactly one of the two threads runs at a time, so whatever they share
// (the in-process CAN bus, the frame exchanges' producer side) is handed over
// with the turn (release/acquire on the turn flag).
//
// The wait is std::atomic<int>::wait (a futex): no allocation, no lock.
// sleep_until() blocks the loop thread by design — that is the simulated
// passage of time.
#pragma once

#include <atomic>
#include <cstdint>

namespace coopnav::rt {

class LockStepClock {
 public:
  // Loop thread (rt::PeriodicLoop's clock interface).
  std::int64_t now_ns() const noexcept { return t_ns_; }
  void sleep_until(std::int64_t deadline_ns) noexcept {
    if (deadline_ns <= t_ns_) return;
    deadline_ns_ = deadline_ns;
    turn_.store(kWorld, std::memory_order_release);
    turn_.notify_one();
    turn_.wait(kWorld, std::memory_order_acquire);
    t_ns_ = deadline_ns;
  }
  // Loop thread, once, when its loop has ended.
  void finish() noexcept {
    turn_.store(kFinished, std::memory_order_release);
    turn_.notify_one();
  }

  // World thread: waits for the loop's next sleep; false when the loop finished.
  bool world_wait_turn(std::int64_t& deadline_ns) noexcept {
    int t = turn_.load(std::memory_order_acquire);
    while (t == kLoop) {
      turn_.wait(kLoop, std::memory_order_acquire);
      t = turn_.load(std::memory_order_acquire);
    }
    if (t == kFinished) return false;
    deadline_ns = deadline_ns_;
    return true;
  }
  void world_give_turn() noexcept {
    turn_.store(kLoop, std::memory_order_release);
    turn_.notify_one();
  }

 private:
  static constexpr int kLoop = 0, kWorld = 1, kFinished = 2;
  std::atomic<int> turn_{kLoop};
  std::int64_t t_ns_ = 0;         // loop thread
  std::int64_t deadline_ns_ = 0;  // written by the loop before handing over
};

}  // namespace coopnav::rt
