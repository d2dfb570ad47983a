// coopnav/can/socketcan_port.hpp — the project's one SocketCAN implementation
// of coopnav::CanPort (can0, vcan0, gs_usb/candleLight, slcan: any interface
// the kernel knows). Used by the host loop and by the firmware's POSIX port.
//
// One CAN_RAW socket, non-blocking, waited on with ppoll():
//   - kernel acceptance filters (CAN_RAW_FILTER) from set_filters();
//   - error frames enabled (CAN_RAW_ERR_FILTER, SocketCanConfig::error_mask):
//     they are delivered by receive() as frames with kFlagError and drive
//     bus_state() (error-warning/passive, bus-off, restarted) and counters;
//   - kernel receive timestamps (SO_TIMESTAMPNS) in CanFrame::timestamp_ns,
//     moved from the kernel's CLOCK_REALTIME to CLOCK_MONOTONIC (the loop's
//     clock) with the clocks' offset at receive time; the kernel's drop
//     counter (SO_RXQ_OVFL) added to counters().rx_dropped;
//   - own frames are not received back (CAN_RAW_RECV_OWN_MSGS off) unless
//     configured; other sockets of this machine do see them (CAN_RAW_LOOPBACK on);
//   - ENOBUFS/EAGAIN on send: bounded retry until the caller's timeout
//     (POLLOUT, at most kSendRetrySleepNs between attempts), then the frame is
//     dropped and counted (tx_dropped) — the loop never blocks longer than asked;
//   - while bus_state() is kBusOff (a bus-off error frame was received),
//     send() refuses with kBusOff (dropped, counted) instead of queueing
//     frames that would go out stale after the restart; a restarted error
//     frame (CAN_ERR_RESTARTED, e.g. from `restart-ms`) ends it. The state
//     is learned from received error frames, so keep calling receive();
//   - an interface that goes down or vanishes gives kInterfaceDown and
//     bus_state() == kDown, never a crash; the port reopens it (at most once
//     per reopen_interval_ns) when it is back and up, counting reopens.
//
// Memory: the object itself (~0.4 KB, filters and control-message buffer
// inline); no heap, ever. Not thread safe: one thread uses a port (two
// threads may use two ports on the same interface).
// Real time: send(), receive(), bus_state(), counters() are allocation free
// and bounded by their timeout; each is one to a few system calls (a reopen
// attempt adds a handful). open(), close() and set_filters() are for
// configuration time.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/shared/can_port.hpp"

namespace coopnav::can {

struct SocketCanConfig {
  bool receive_own_frames = false;                 // CAN_RAW_RECV_OWN_MSGS
  bool loopback = true;                            // CAN_RAW_LOOPBACK
  std::uint32_t error_mask = 0x1FFFFFFFu;          // CAN_RAW_ERR_FILTER (CAN_ERR_MASK: all classes)
  std::uint64_t reopen_interval_ns = 100'000'000;  // between reopen attempts while down
  // Socket receive buffer (SO_RCVBUFFORCE when privileged, else SO_RCVBUF,
  // capped by net.core.rmem_max; the kernel doubles the value); 0 = default.
  int receive_buffer_bytes = 0;
};

class SocketCanPort final : public CanPort {
 public:
  static constexpr std::size_t kMaxInterfaceName = 15;  // IFNAMSIZ - 1
  static constexpr std::uint64_t kSendRetrySleepNs = 100'000;

  SocketCanPort() noexcept = default;
  ~SocketCanPort();
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;

  // Opens `interface_name` (e.g. "can0", "vcan0"). Configuration time.
  // Returns kOk; kInterfaceDown when the interface is absent or down (the
  // port keeps the name and opens it as soon as it is there: send/receive
  // return kInterfaceDown meanwhile); kInvalidArgument for an empty or too
  // long name; kIoError when the kernel has no CAN_RAW (see last_errno()).
  CanStatus open(const char* interface_name, const SocketCanConfig& config = {}) noexcept;
  // Closes the socket; the port is unusable (kInterfaceDown) until open().
  void close() noexcept;

  CanStatus send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept override;
  CanStatus receive(CanFrame& out, std::uint64_t timeout_ns) noexcept override;
  CanStatus set_filters(const CanFilter* filters, std::size_t count) noexcept override;
  CanBusState bus_state() const noexcept override { return state_; }
  CanCounters counters() const noexcept override { return counters_; }

  // The socket (for an external poll loop), -1 while down.
  int native_handle() const noexcept { return fd_; }
  // errno of the last failed system call (0 if none), for start-up messages.
  int last_errno() const noexcept { return last_errno_; }
  const char* interface_name() const noexcept { return name_; }

 private:
  enum class OpenResult : std::uint8_t { kOpen, kAbsentOrDown, kFailed };
  OpenResult open_socket() noexcept;
  void apply_filters() noexcept;
  void mark_down() noexcept;
  bool ensure_open(std::uint64_t now_ns) noexcept;
  CanStatus read_one(CanFrame& out) noexcept;

  char name_[kMaxInterfaceName + 1] = {};
  SocketCanConfig config_{};
  CanFilter filters_[kMaxFilters] = {};
  std::size_t filter_count_ = 0;
  int fd_ = -1;
  bool configured_ = false;   // open() succeeded in recording a name
  bool ever_opened_ = false;  // a later successful open counts as a reopen
  std::uint64_t next_reopen_ns_ = 0;
  std::uint32_t last_kernel_drops_ = 0;
  int last_errno_ = 0;
  CanBusState state_ = CanBusState::kDown;
  CanCounters counters_{};
};

}  // namespace coopnav::can
