// Conversion between CanFrame and struct can_frame; error-frame decoding.
#include "coopnav/can/socketcan_frame.hpp"

#include <linux/can/error.h>

#include <cstring>

namespace coopnav::can {

CanFrame from_kernel(const ::can_frame& in) noexcept {
  CanFrame out;
  if ((in.can_id & CAN_ERR_FLAG) != 0) {
    out.flags = CanFrame::kFlagError;
    out.id = in.can_id & CAN_ERR_MASK;
  } else if ((in.can_id & CAN_EFF_FLAG) != 0) {
    out.flags = CanFrame::kFlagExtended;
    out.id = in.can_id & CAN_EFF_MASK;
  } else {
    out.id = in.can_id & CAN_SFF_MASK;
  }
  if ((in.can_id & CAN_RTR_FLAG) != 0) {
    out.flags = static_cast<std::uint8_t>(out.flags | CanFrame::kFlagRemote);
  }
  out.dlc = in.len > CanFrame::kMaxDlc ? CanFrame::kMaxDlc : in.len;
  std::memcpy(out.data, in.data, CanFrame::kMaxDlc);
  return out;
}

bool to_kernel(const CanFrame& in, ::can_frame& out) noexcept {
  if (in.dlc > CanFrame::kMaxDlc || in.is_error()) return false;
  std::memset(&out, 0, sizeof(out));
  if (in.is_extended()) {
    if (in.id > CanFrame::kMaxExtendedId) return false;
    out.can_id = in.id | CAN_EFF_FLAG;
  } else {
    if (in.id > CanFrame::kMaxStandardId) return false;
    out.can_id = in.id;
  }
  if (in.is_remote()) out.can_id |= CAN_RTR_FLAG;
  out.len = in.dlc;
  if (!in.is_remote()) std::memcpy(out.data, in.data, in.dlc);
  return true;
}

CanBusState apply_error_frame(const CanFrame& frame, CanBusState state, CanCounters& counters) noexcept {
  if (!frame.is_error()) return state;
  ++counters.error_frames;
  CanBusState next = state;
  if ((frame.id & CAN_ERR_CRTL) != 0) {
    const std::uint8_t ctrl = frame.data[1];
    if ((ctrl & (CAN_ERR_CRTL_RX_OVERFLOW | CAN_ERR_CRTL_TX_OVERFLOW)) != 0) ++counters.rx_dropped;
    if ((ctrl & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      next = CanBusState::kErrorPassive;
    } else if ((ctrl & (CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) {
      next = CanBusState::kErrorWarning;
    } else if ((ctrl & CAN_ERR_CRTL_ACTIVE) != 0) {
      next = CanBusState::kErrorActive;
    }
  }
  if ((frame.id & CAN_ERR_RESTARTED) != 0) {
    next = CanBusState::kErrorActive;
    ++counters.restarts;
  }
  if ((frame.id & CAN_ERR_BUSOFF) != 0) next = CanBusState::kBusOff;
  if (next != state) {
    if (next == CanBusState::kBusOff) ++counters.bus_off_events;
    if (next == CanBusState::kErrorPassive) ++counters.error_passive_events;
  }
  return next;
}

}  // namespace coopnav::can
