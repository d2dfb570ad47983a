// coopnav/firmware/core/encoder_tracker.hpp — extends a 16-bit hardware
// quadrature counter to a 64-bit position.
//
// Each update() adds the signed 16-bit difference to the last raw value, so no
// count is lost on wrap in either direction as long as the counter moves by
// less than 32768 counts between two updates (at 1 kHz: 32.7 M counts/s,
// far above any wheel). A 64-bit position does not wrap in practice
// (2^63 counts). Memory: 16 bytes. O(1), noexcept, real-time safe.
#pragma once

#include <cstdint>

namespace coopnav::firmware {

class EncoderTracker {
 public:
  // Sets the reference: the current raw value becomes position 0.
  void reset(std::uint16_t raw) noexcept {
    last_raw_ = raw;
    position_ = 0;
  }

  // Feeds one reading; returns the counts moved since the previous one.
  std::int32_t update(std::uint16_t raw) noexcept {
    const auto delta = static_cast<std::int16_t>(static_cast<std::uint16_t>(raw - last_raw_));
    last_raw_ = raw;
    position_ += delta;
    return delta;
  }

  std::int64_t position_counts() const noexcept { return position_; }

 private:
  std::int64_t position_ = 0;
  std::uint16_t last_raw_ = 0;
};

}  // namespace coopnav::firmware
