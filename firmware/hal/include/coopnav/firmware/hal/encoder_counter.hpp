// coopnav/firmware/hal/encoder_counter.hpp — a free-running 16-bit quadrature
// counter (x4 decoding), as an STM32 timer in encoder mode provides.
//
// The core extends it to 64 bits (firmware/core encoder_tracker.hpp); it must
// be read at least once per 32767 counts of travel. count() is noexcept, O(1),
// allocation free and real-time safe.
#pragma once

#include <cstdint>

namespace coopnav::firmware::hal {

class EncoderCounter {
 public:
  // Raw counter value; wraps modulo 2^16 in both directions.
  virtual std::uint16_t count() const noexcept = 0;

 protected:
  EncoderCounter() = default;
  ~EncoderCounter() = default;
  EncoderCounter(const EncoderCounter&) = default;
  EncoderCounter& operator=(const EncoderCounter&) = default;
};

}  // namespace coopnav::firmware::hal
