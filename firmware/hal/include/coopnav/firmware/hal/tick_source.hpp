// coopnav/firmware/hal/tick_source.hpp — the monotonic 1 kHz control tick.
//
// Only ports use it (the board cores are stepped: one tick() per period, no
// clock of their own). wait_next() blocks until the next absolute deadline;
// it is the only blocking call of a board's main loop. noexcept, no heap.
#pragma once

#include <cstdint>

namespace coopnav::firmware::hal {

enum class TickStatus : unsigned char {
  kOk = 0,   // woke at the deadline
  kOverrun,  // one or more deadlines had already passed (see missed_ticks())
  kStopped,  // the port asked the loop to end (POSIX: SIGINT/SIGTERM)
};

class TickSource {
 public:
  static constexpr std::uint32_t kTickHz = 1000;

  virtual TickStatus wait_next() noexcept = 0;
  // Ticks elapsed since start (monotonic, counts missed deadlines too).
  virtual std::uint64_t ticks() const noexcept = 0;
  // Deadlines missed since start.
  virtual std::uint64_t missed_ticks() const noexcept = 0;

 protected:
  TickSource() = default;
  ~TickSource() = default;
  TickSource(const TickSource&) = default;
  TickSource& operator=(const TickSource&) = default;
};

}  // namespace coopnav::firmware::hal
