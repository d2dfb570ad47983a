// coopnav/can/protocol_rx_filter.hpp — the gate between a CAN port and the
// protocol layer: only classic data frames whose id and length the protocol
// defines pass; everything else (unknown id, wrong DLC, remote frames, error
// frames, 29-bit ids) is counted by reason and never handed on.
//
// The message table is the generated codec's (coopnav::proto::kMessages from
// protocols/coopnav.dbc), or any table sorted by id (tests).
//
// Memory: a pointer to the table and the counters (~64 B). classify() and
// receive_protocol_frame() are allocation free, exception free and real-time
// safe: classify is O(log kMessageCount) (binary search); receive loops over
// rejected frames without waiting longer than its timeout in total.
// kernel_filters() is O(messages), for configuration time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "coopnav/protocol.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::can {

enum class RxVerdict : std::uint8_t {
  kAccepted = 0,
  kUnknownId,    // standard data frame, id not in the table
  kWrongDlc,     // known id, data length differs from the table's
  kRemoteFrame,  // RTR: the protocol uses none
  kErrorFrame,   // controller error report (kFlagError)
  kExtendedId,   // 29-bit id: the protocol uses 11-bit ids only
};

struct RxRejectCounters {
  std::uint64_t accepted = 0;
  std::uint64_t unknown_id = 0;
  std::uint64_t wrong_dlc = 0;
  std::uint64_t remote_frames = 0;
  std::uint64_t error_frames = 0;
  std::uint64_t extended_ids = 0;

  constexpr std::uint64_t rejected() const noexcept {
    return unknown_id + wrong_dlc + remote_frames + error_frames + extended_ids;
  }
};

// The messages of the running system: the protocol's table without the
// bootloader's range (proto::kBootloaderIdMin..kBootloaderIdMax), which only
// the bootloaders and `coopnav boards|flash|board-config` use. The loop's gate
// (BoardLink) takes these: a bootloader frame during a mission is counted as
// unknown. O(log kMessageCount), allocation free.
std::span<const proto::MessageInfo> operating_messages() noexcept;

class ProtocolRxFilter {
 public:
  // The project's protocol (coopnav/protocol.hpp).
  ProtocolRxFilter() noexcept : ProtocolRxFilter(std::span<const proto::MessageInfo>(proto::kMessages)) {}
  // Any table; it must be sorted by id with no duplicates (is_valid() says).
  explicit ProtocolRxFilter(std::span<const proto::MessageInfo> table) noexcept;

  // False when the table is not strictly sorted by id: then every frame is
  // rejected as kUnknownId (a configuration error, caught by is_valid()).
  bool is_valid() const noexcept { return valid_; }

  // Classifies one frame and counts the verdict.
  RxVerdict classify(const CanFrame& frame) noexcept;
  // The table row of an accepted frame's id, or nullptr.
  const proto::MessageInfo* find(std::uint32_t id) const noexcept;

  const RxRejectCounters& counters() const noexcept { return counters_; }

  // One exact-match 11-bit filter per message, for CanPort::set_filters()
  // (kernel filtering on SocketCAN). Writes min(messages, capacity) filters
  // and returns how many it wrote; returns 0 and writes nothing when the
  // table does not fit in `capacity` (then use no kernel filter: the
  // protocol layer still rejects, this filter counts).
  std::size_t kernel_filters(CanFilter* out, std::size_t capacity) const noexcept;

 private:
  std::span<const proto::MessageInfo> table_;
  bool valid_ = false;
  RxRejectCounters counters_{};
};

// Receives from `port` until a frame passes `filter` (returned in `out`) or
// timeout_ns has passed in total; rejected frames are counted and dropped.
// Returns kOk with an accepted frame, or the port's kTimeout /
// kInterfaceDown / kIoError.
CanStatus receive_protocol_frame(CanPort& port, ProtocolRxFilter& filter, CanFrame& out,
                                 std::uint64_t timeout_ns) noexcept;

}  // namespace coopnav::can
