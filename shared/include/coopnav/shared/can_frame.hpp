// coopnav/shared/can_frame.hpp — one classic CAN frame, as every layer sees it.
//
// Memory: 24 bytes, trivially copyable, no heap. Real-time safe everywhere
// (MCU ISR, firmware tick, host loop).
#pragma once

#include <cstdint>

namespace coopnav {

struct CanFrame {
  static constexpr std::uint8_t kMaxDlc = 8;

  // Flags (bit set).
  static constexpr std::uint8_t kFlagExtended = 0x01;  // 29-bit identifier
  static constexpr std::uint8_t kFlagRemote = 0x02;    // RTR frame (no data)
  static constexpr std::uint8_t kFlagError = 0x04;     // error frame (SocketCAN CAN_ERR_FLAG)

  static constexpr std::uint32_t kMaxStandardId = 0x7FFu;       // 11 bit
  static constexpr std::uint32_t kMaxExtendedId = 0x1FFFFFFFu;  // 29 bit

  // 11-bit (or 29-bit with kFlagExtended) identifier, no flag bits. For an
  // error frame: the error class bits (SocketCAN CAN_ERR_* of can_id).
  std::uint32_t id = 0;
  std::uint8_t dlc = 0;    // 0..8
  std::uint8_t flags = 0;  // kFlag* bits
  std::uint8_t data[kMaxDlc] = {};
  // Receive time, CLOCK_MONOTONIC ns on the host (SocketCAN: the kernel's
  // reception stamp; in-process bus: delivery time, or its manual simulation
  // clock); the MCU's own tick clock on the boards; 0 when unknown.
  std::uint64_t timestamp_ns = 0;

  constexpr bool is_extended() const noexcept { return (flags & kFlagExtended) != 0; }
  constexpr bool is_remote() const noexcept { return (flags & kFlagRemote) != 0; }
  constexpr bool is_error() const noexcept { return (flags & kFlagError) != 0; }
  // A classic data frame with an 11-bit id: the only kind the protocol layer accepts.
  constexpr bool is_standard_data() const noexcept { return flags == 0 && id <= kMaxStandardId && dlc <= kMaxDlc; }
};

}  // namespace coopnav
