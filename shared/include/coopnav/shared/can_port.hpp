// coopnav/shared/can_port.hpp — the one CAN port interface of the project.
//
// Implemented by the STM32 bxCAN driver (firmware/ports/stm32f1), by SocketCAN
// (host/can, also used by the firmware's POSIX port) and by the in-process bus
// (host/can). Modelled on libcyphal's CAN media interface: narrow, noexcept,
// caller-owned buffers.
//
// Every method is noexcept, does not allocate, and is real-time safe unless its
// comment says otherwise. Timeouts are in nanoseconds; 0 means "do not wait".
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/shared/can_frame.hpp"

namespace coopnav {

enum class CanStatus : std::uint8_t {
  kOk = 0,
  kTimeout,        // nothing to receive / could not send within the timeout
  kQueueFull,      // send: transmit queue full; the frame was dropped and counted
  kBusOff,         // controller is bus-off; frame not sent
  kInterfaceDown,  // interface down or gone; the port tries to reopen it
  kInvalidArgument,
  kIoError,
};

enum class CanBusState : std::uint8_t {
  kErrorActive = 0,
  kErrorWarning,
  kErrorPassive,
  kBusOff,
  kDown,  // interface down or absent
};

struct CanCounters {
  std::uint64_t tx_frames = 0;
  std::uint64_t rx_frames = 0;
  std::uint64_t tx_dropped = 0;    // queue full / ENOBUFS after bounded retry
  std::uint64_t rx_dropped = 0;    // kernel (SO_RXQ_OVFL) or port queue overflow
  std::uint64_t error_frames = 0;  // error frames received
  std::uint64_t bus_off_events = 0;
  std::uint64_t error_passive_events = 0;
  std::uint64_t restarts = 0;  // controller restarted after bus-off
  std::uint64_t reopens = 0;   // interface reopened after it went down
};

// One acceptance filter: a data or remote frame passes when
// (frame.id & mask) == (id & mask) and its identifier format (11/29 bit)
// equals `extended`. Error frames are not subject to filters (SocketCAN:
// CAN_RAW_ERR_FILTER decides). `extended` was added after the first draft;
// `CanFilter{id, mask}` still means an 11-bit filter.
struct CanFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0;
  bool extended = false;

  constexpr bool matches(const CanFrame& frame) const noexcept {
    return frame.is_extended() == extended && (frame.id & mask) == (id & mask);
  }
};

class CanPort {
 public:
  static constexpr std::size_t kMaxFilters = 16;

  // Queue one frame for transmission, waiting at most timeout_ns for room.
  // Returns kOk (queued), kQueueFull (no room within the timeout: dropped and
  // counted in tx_dropped), kBusOff, kInterfaceDown (the port reopens the
  // interface when it returns), kInvalidArgument (dlc > 8, id out of range,
  // error flag set), kIoError (anything else).
  virtual CanStatus send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept = 0;
  // Receive one frame into `out`, waiting at most timeout_ns. Error frames
  // (kFlagError) are delivered too, and update bus_state(). Returns kOk,
  // kTimeout (nothing within the timeout), kInterfaceDown, kIoError.
  virtual CanStatus receive(CanFrame& out, std::uint64_t timeout_ns) noexcept = 0;
  // Replace the acceptance filters (count <= kMaxFilters; 0 = accept everything).
  // Returns kOk or kInvalidArgument (count > kMaxFilters, filters null with count > 0).
  // Not real-time safe on SocketCAN (a syscall); call at configuration time.
  virtual CanStatus set_filters(const CanFilter* filters, std::size_t count) noexcept = 0;
  virtual CanBusState bus_state() const noexcept = 0;
  virtual CanCounters counters() const noexcept = 0;

 protected:
  CanPort() = default;
  ~CanPort() = default;  // not owned through this interface
  CanPort(const CanPort&) = default;
  CanPort& operator=(const CanPort&) = default;
};

}  // namespace coopnav
