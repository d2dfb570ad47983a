// coopnav/firmware/core/rx_counters.hpp — per-class counters of received
// frames. Saturating 32-bit counters, 28 bytes, O(1), real-time safe.
#pragma once

#include <cstdint>

#include "coopnav/firmware/core/protocol_io.hpp"

namespace coopnav::firmware {

struct RxCounters {
  std::uint32_t accepted = 0;     // acted on
  std::uint32_t ignored = 0;      // valid, not for this board
  std::uint32_t not_classic = 0;  // RxKind::kBadNotClassic
  std::uint32_t unknown_id = 0;   // RxKind::kBadUnknownId
  std::uint32_t bad_dlc = 0;      // RxKind::kBadDlc
  std::uint32_t bad_value = 0;    // RxKind::kBadValue
  std::uint32_t bus_errors = 0;   // RxKind::kBusError (not bad frames)

  void count(RxKind kind) noexcept {
    switch (kind) {
      case RxKind::kIgnored: bump(ignored); break;
      case RxKind::kBadNotClassic: bump(not_classic); break;
      case RxKind::kBadUnknownId: bump(unknown_id); break;
      case RxKind::kBadDlc: bump(bad_dlc); break;
      case RxKind::kBadValue: bump(bad_value); break;
      case RxKind::kBusError: bump(bus_errors); break;
      default: bump(accepted); break;
    }
  }
  std::uint32_t bad_total() const noexcept {
    const std::uint64_t sum = std::uint64_t{not_classic} + unknown_id + bad_dlc + bad_value;
    return sum > UINT32_MAX ? UINT32_MAX : static_cast<std::uint32_t>(sum);
  }

 private:
  static void bump(std::uint32_t& counter) noexcept {
    if (counter < UINT32_MAX) ++counter;
  }
};

}  // namespace coopnav::firmware
