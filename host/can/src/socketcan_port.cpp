// SocketCAN implementation of coopnav::CanPort (see socketcan_port.hpp).
#include "coopnav/can/socketcan_port.hpp"

#include <errno.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "coopnav/can/socketcan_frame.hpp"
#include "coopnav/common/monotonic.hpp"
#include "monotonic_clock.hpp"

namespace coopnav::can {
namespace {

using detail::deadline_after;
using detail::monotonic_now_ns;
using detail::to_timespec;

bool is_gone_errno(int err) noexcept { return err == ENETDOWN || err == ENODEV || err == ENXIO; }

bool set_int_option(int fd, int level, int name, int value) noexcept {
  return setsockopt(fd, level, name, &value, sizeof(value)) == 0;
}

// Waits for `events` on fd for at most duration_ns. EINTR counts as "woke up".
void wait_fd(int fd, short events, std::uint64_t duration_ns) noexcept {
  pollfd pfd{fd, events, 0};
  const timespec ts = to_timespec(duration_ns);
  (void)ppoll(&pfd, 1, &ts, nullptr);
}

}  // namespace

SocketCanPort::~SocketCanPort() { close(); }

CanStatus SocketCanPort::open(const char* interface_name, const SocketCanConfig& config) noexcept {
  close();
  if (interface_name == nullptr) return CanStatus::kInvalidArgument;
  const std::size_t len = std::strlen(interface_name);
  if (len == 0 || len > kMaxInterfaceName) return CanStatus::kInvalidArgument;
  std::memcpy(name_, interface_name, len + 1);
  config_ = config;
  configured_ = true;
  ever_opened_ = false;
  next_reopen_ns_ = 0;
  switch (open_socket()) {
    case OpenResult::kOpen: return CanStatus::kOk;
    case OpenResult::kAbsentOrDown: return CanStatus::kInterfaceDown;
    case OpenResult::kFailed: break;
  }
  configured_ = false;
  return CanStatus::kIoError;
}

void SocketCanPort::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  configured_ = false;
  state_ = CanBusState::kDown;
}

SocketCanPort::OpenResult SocketCanPort::open_socket() noexcept {
  const unsigned int ifindex = if_nametoindex(name_);
  if (ifindex == 0) {
    last_errno_ = errno;
    return OpenResult::kAbsentOrDown;
  }
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    last_errno_ = errno;
    return OpenResult::kFailed;
  }
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, name_, sizeof(name_));
  if (ioctl(fd, SIOCGIFFLAGS, &ifr) != 0 || (ifr.ifr_flags & IFF_UP) == 0) {
    last_errno_ = errno;
    ::close(fd);
    return OpenResult::kAbsentOrDown;
  }
  const std::uint32_t err_mask = config_.error_mask & CAN_ERR_MASK;
  bool ok = set_int_option(fd, SOL_CAN_RAW, CAN_RAW_RECV_OWN_MSGS, config_.receive_own_frames ? 1 : 0) &&
            set_int_option(fd, SOL_CAN_RAW, CAN_RAW_LOOPBACK, config_.loopback ? 1 : 0) &&
            setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof(err_mask)) == 0 &&
            set_int_option(fd, SOL_SOCKET, SO_TIMESTAMPNS, 1) && set_int_option(fd, SOL_SOCKET, SO_RXQ_OVFL, 1);
  if (ok && config_.receive_buffer_bytes > 0) {
    // SO_RCVBUFFORCE (CAP_NET_ADMIN) may exceed net.core.rmem_max; else SO_RCVBUF, capped by it.
    ok = set_int_option(fd, SOL_SOCKET, SO_RCVBUFFORCE, config_.receive_buffer_bytes) ||
         set_int_option(fd, SOL_SOCKET, SO_RCVBUF, config_.receive_buffer_bytes);
  }
  if (!ok) {
    last_errno_ = errno;
    ::close(fd);
    return OpenResult::kFailed;
  }
  const int previous_fd = fd_;
  fd_ = fd;
  apply_filters();
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(ifindex);
  if (bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    last_errno_ = errno;
    ::close(fd);
    fd_ = previous_fd;
    return is_gone_errno(last_errno_) ? OpenResult::kAbsentOrDown : OpenResult::kFailed;
  }
  last_kernel_drops_ = 0;
  state_ = CanBusState::kErrorActive;
  if (ever_opened_) ++counters_.reopens;
  ever_opened_ = true;
  return OpenResult::kOpen;
}

void SocketCanPort::apply_filters() noexcept {
  if (fd_ < 0) return;
  ::can_filter kernel[kMaxFilters] = {};
  std::size_t n = filter_count_;
  if (n == 0) {  // accept every data/remote frame (the kernel's default filter)
    kernel[0].can_id = 0;
    kernel[0].can_mask = 0;
    n = 1;
  }
  for (std::size_t i = 0; i < filter_count_; ++i) {
    const CanFilter& f = filters_[i];
    const std::uint32_t id_mask = f.extended ? CAN_EFF_MASK : CAN_SFF_MASK;
    kernel[i].can_id = (f.id & id_mask) | (f.extended ? CAN_EFF_FLAG : 0U);
    kernel[i].can_mask = (f.mask & id_mask) | CAN_EFF_FLAG;  // RTR not in the mask: data and remote pass
  }
  if (setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, kernel, static_cast<socklen_t>(n * sizeof(::can_filter))) != 0) {
    last_errno_ = errno;
  }
}

CanStatus SocketCanPort::set_filters(const CanFilter* filters, std::size_t count) noexcept {
  if (count > kMaxFilters || (count > 0 && filters == nullptr)) return CanStatus::kInvalidArgument;
  std::copy(filters, filters + count, filters_);
  filter_count_ = count;
  if (fd_ < 0) return CanStatus::kOk;  // applied when the interface is (re)opened
  last_errno_ = 0;
  apply_filters();
  return last_errno_ == 0 ? CanStatus::kOk : CanStatus::kIoError;
}

void SocketCanPort::mark_down() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  state_ = CanBusState::kDown;
  next_reopen_ns_ = 0;  // the first reopen attempt may come at once
}

bool SocketCanPort::ensure_open(std::uint64_t now_ns) noexcept {
  if (fd_ >= 0) return true;
  if (!configured_ || now_ns < next_reopen_ns_) return false;
  next_reopen_ns_ = deadline_after(now_ns, config_.reopen_interval_ns);
  return open_socket() == OpenResult::kOpen;
}

CanStatus SocketCanPort::send(const CanFrame& frame, std::uint64_t timeout_ns) noexcept {
  ::can_frame kernel{};
  if (!to_kernel(frame, kernel)) return CanStatus::kInvalidArgument;
  if (state_ == CanBusState::kBusOff) {  // left on CAN_ERR_RESTARTED (see receive())
    ++counters_.tx_dropped;
    return CanStatus::kBusOff;
  }
  std::uint64_t now = monotonic_now_ns();
  if (!ensure_open(now)) {
    ++counters_.tx_dropped;
    return CanStatus::kInterfaceDown;
  }
  const std::uint64_t deadline = deadline_after(now, timeout_ns);
  for (;;) {
    const ssize_t n = ::write(fd_, &kernel, sizeof(kernel));
    if (n == static_cast<ssize_t>(sizeof(kernel))) {
      ++counters_.tx_frames;
      return CanStatus::kOk;
    }
    const int err = n < 0 ? errno : EIO;
    if (err == EINTR) continue;
    if (err == EAGAIN || err == ENOBUFS) {
      now = monotonic_now_ns();
      if (now >= deadline) {
        ++counters_.tx_dropped;
        return CanStatus::kQueueFull;
      }
      const std::uint64_t wait = std::min(deadline - now, kSendRetrySleepNs);
      // EAGAIN: the socket's send buffer is full, POLLOUT says when it drains.
      // ENOBUFS: the device queue is full, which POLLOUT does not track: sleep.
      if (err == EAGAIN) {
        wait_fd(fd_, POLLOUT, wait);
      } else {
        coopnav::sleep_ns(static_cast<std::int64_t>(wait));
      }
      continue;
    }
    last_errno_ = err;
    ++counters_.tx_dropped;
    if (is_gone_errno(err)) {
      mark_down();
      return CanStatus::kInterfaceDown;
    }
    return err == EINVAL ? CanStatus::kInvalidArgument : CanStatus::kIoError;
  }
}

CanStatus SocketCanPort::read_one(CanFrame& out) noexcept {
  ::can_frame kernel{};
  iovec iov{&kernel, sizeof(kernel)};
  alignas(cmsghdr) unsigned char control[CMSG_SPACE(sizeof(timespec)) + CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof(control);
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_DONTWAIT);
  if (n < 0) {
    const int err = errno;
    if (err == EAGAIN || err == EINTR) return CanStatus::kTimeout;
    last_errno_ = err;
    if (is_gone_errno(err)) {
      mark_down();
      return CanStatus::kInterfaceDown;
    }
    return CanStatus::kIoError;
  }
  if (n != static_cast<ssize_t>(sizeof(kernel))) return CanStatus::kTimeout;  // not a classic frame: skip
  out = from_kernel(kernel);
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SO_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof(ts));
      out.timestamp_ns = detail::realtime_stamp_to_monotonic_ns(
          static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec));
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::uint32_t drops = 0;
      std::memcpy(&drops, CMSG_DATA(c), sizeof(drops));
      counters_.rx_dropped += static_cast<std::uint32_t>(drops - last_kernel_drops_);
      last_kernel_drops_ = drops;
    }
  }
  if (out.is_error()) {
    state_ = apply_error_frame(out, state_, counters_);
  } else {
    ++counters_.rx_frames;
  }
  return CanStatus::kOk;
}

CanStatus SocketCanPort::receive(CanFrame& out, std::uint64_t timeout_ns) noexcept {
  const std::uint64_t deadline = deadline_after(monotonic_now_ns(), timeout_ns);
  for (;;) {
    std::uint64_t now = monotonic_now_ns();
    if (!ensure_open(now)) {
      if (now >= deadline || !configured_) return CanStatus::kInterfaceDown;
      coopnav::sleep_ns(static_cast<std::int64_t>(std::min(deadline, std::max(next_reopen_ns_, now + 1)) - now));
      continue;
    }
    const CanStatus status = read_one(out);
    if (status == CanStatus::kOk || status == CanStatus::kIoError) return status;
    now = monotonic_now_ns();
    if (now >= deadline) return status;  // kTimeout or kInterfaceDown
    if (status == CanStatus::kTimeout) wait_fd(fd_, POLLIN, deadline - now);
  }
}

}  // namespace coopnav::can
