// coopnav/can/socketcan_frame.hpp — conversion between coopnav::CanFrame and
// the kernel's struct can_frame, and the effect of a SocketCAN error frame
// (linux/can/error.h) on the bus state and counters.
//
// Pure functions: no system calls, no allocation, O(1), real-time safe.
#pragma once

#include <linux/can.h>

#include <cstdint>

#include "coopnav/shared/can_frame.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::can {

// Kernel frame -> CanFrame. Flag bits of can_id become CanFrame::flags; an
// error frame keeps its error class (CAN_ERR_* bits) in id. Lengths above 8
// are clamped to 8 (classic CAN only). timestamp_ns is left 0.
CanFrame from_kernel(const ::can_frame& in) noexcept;

// CanFrame -> kernel frame. Returns false (and leaves `out` unspecified) when
// the frame cannot be sent: dlc > 8, id too large for its format, or the
// error flag set (error frames are reported by controllers, never sent).
bool to_kernel(const CanFrame& in, ::can_frame& out) noexcept;

// The error classes a SocketCanPort asks the kernel for by default
// (CAN_RAW_ERR_FILTER): controller state changes, bus-off, restarts, lost
// arbitration, protocol and transceiver errors, missing ACK, bus errors.
inline constexpr std::uint32_t kDefaultErrorMask = CAN_ERR_MASK;

// Applies one received error frame (frame.is_error()) to `state` and
// `counters`:
//   CAN_ERR_BUSOFF                      -> kBusOff, bus_off_events + 1 (on entering)
//   CAN_ERR_RESTARTED                   -> kErrorActive, restarts + 1
//   CAN_ERR_CRTL, data[1] RX/TX_PASSIVE -> kErrorPassive, error_passive_events + 1
//                                          (only when entering the state)
//   CAN_ERR_CRTL, data[1] RX/TX_WARNING -> kErrorWarning
//   CAN_ERR_CRTL, data[1] ACTIVE        -> kErrorActive
//   CAN_ERR_CRTL, data[1] RX_OVERFLOW   -> rx_dropped + 1 (controller overrun)
// and always error_frames + 1. A state change to kDown never comes from here.
// Returns the new state. Non-error frames leave everything unchanged.
CanBusState apply_error_frame(const CanFrame& frame, CanBusState state, CanCounters& counters) noexcept;

}  // namespace coopnav::can
