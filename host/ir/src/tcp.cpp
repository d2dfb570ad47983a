#include "coopnav/ir/tcp.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <time.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <utility>

#include "coopnav/common/monotonic.hpp"

namespace coopnav::ir {

Fd& Fd::operator=(Fd&& other) noexcept {
  if (this != &other) {
    reset();
    fd_ = other.release();
  }
  return *this;
}

void Fd::reset() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

namespace {

// Every timeout is a deadline for the whole operation, fixed when it starts:
// a peer that drips one byte at a time, or signals that interrupt poll(),
// cannot stretch it.
std::int64_t monotonic_ms() noexcept { return coopnav::monotonic_ns() / 1'000'000; }

std::int64_t deadline_after(int timeout_ms) noexcept { return monotonic_ms() + (timeout_ms > 0 ? timeout_ms : 0); }

// Waits for `events` until the deadline: the revents, 0 at the deadline,
// -ECANCELED when a cancel descriptor became readable, -errno on error.
int wait_for(int fd, short events, std::int64_t deadline_ms, Cancel cancel) noexcept {
  pollfd p[3] = {{fd, events, 0}, {cancel.fd[0], POLLIN, 0}, {cancel.fd[1], POLLIN, 0}};  // fd < 0: ignored
  for (;;) {
    const std::int64_t left = deadline_ms - monotonic_ms();
    if (left <= 0) return 0;
    const int rc = ::poll(p, 3, static_cast<int>(left));
    if (rc < 0 && errno == EINTR) continue;
    if (rc < 0) return -errno;
    if (rc == 0) return 0;
    if (p[1].revents != 0 || p[2].revents != 0) return -ECANCELED;
    return p[0].revents;
  }
}

}  // namespace

TcpResult tcp_connect(const char* host, std::uint16_t port, int timeout_ms, Cancel cancel) noexcept {
  TcpResult result;
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* list = nullptr;
  char service[8];
  std::snprintf(service, sizeof service, "%u", static_cast<unsigned>(port));
  const int gai = ::getaddrinfo(host, service, &hints, &list);
  if (gai != 0) {
    result.error = EHOSTUNREACH;
    return result;
  }
  result.error = ECONNREFUSED;
  const std::int64_t deadline = deadline_after(timeout_ms);  // for all addresses together
  for (addrinfo* a = list; a != nullptr; a = a->ai_next) {
    Fd fd(::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol));
    if (!fd.valid()) {
      result.error = errno;
      continue;
    }
    int rc = ::connect(fd.get(), a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      const int ev = wait_for(fd.get(), POLLOUT, deadline, cancel);
      if (ev == -ECANCELED) {
        result.error = ECANCELED;
        break;
      }
      if (ev == 0) {
        result.error = ETIMEDOUT;
        continue;
      }
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(fd.get(), SOL_SOCKET, SO_ERROR, &err, &len);
      rc = err == 0 ? 0 : -1;
      errno = err;
    }
    if (rc != 0) {
      result.error = errno;
      continue;
    }
    const int one = 1;
    ::setsockopt(fd.get(), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    result.fd = std::move(fd);
    result.error = 0;
    break;
  }
  ::freeaddrinfo(list);
  return result;
}

TcpResult tcp_listen_loopback(std::uint16_t port, std::uint16_t& bound_port) noexcept {
  TcpResult result;
  Fd fd(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd.valid()) {
    result.error = errno;
    return result;
  }
  const int one = 1;
  ::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd.get(), 4) != 0) {
    result.error = errno;
    return result;
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&addr), &len);
  bound_port = ntohs(addr.sin_port);
  result.fd = std::move(fd);
  return result;
}

IoStatus write_all(int fd, std::string_view data, int timeout_ms, Cancel cancel) noexcept {
  const std::int64_t deadline = deadline_after(timeout_ms);
  while (!data.empty()) {
    const ssize_t n = ::send(fd, data.data(), data.size(), MSG_NOSIGNAL);
    if (n > 0) {
      data.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      const int ev = wait_for(fd, POLLOUT, deadline, cancel);
      if (ev == -ECANCELED) return IoStatus::kCancelled;
      if (ev == 0) return IoStatus::kTimeout;
      if (ev < 0 || (ev & (POLLERR | POLLHUP))) return IoStatus::kClosed;
      continue;
    }
    return (n < 0 && (errno == EPIPE || errno == ECONNRESET)) ? IoStatus::kClosed : IoStatus::kError;
  }
  return IoStatus::kOk;
}

void LineReader::compact() noexcept {
  if (consumed_ == 0) return;
  std::memmove(buffer_, buffer_ + consumed_, used_ - consumed_);
  used_ -= consumed_;
  consumed_ = 0;
}

IoStatus LineReader::fill(int fd, std::int64_t deadline_ms, Cancel cancel) noexcept {
  compact();
  if (used_ == kCapacity) return IoStatus::kTooLong;
  for (;;) {
    const ssize_t n = ::recv(fd, buffer_ + used_, kCapacity - used_, 0);
    if (n > 0) {
      used_ += static_cast<std::size_t>(n);
      return IoStatus::kOk;
    }
    if (n == 0) return IoStatus::kClosed;
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK) return IoStatus::kClosed;
    const int ev = wait_for(fd, POLLIN, deadline_ms, cancel);
    if (ev == -ECANCELED) return IoStatus::kCancelled;
    if (ev == 0) return IoStatus::kTimeout;
    if (ev < 0) return IoStatus::kError;
    // POLLIN or POLLHUP/POLLERR: recv tells which.
  }
}

IoStatus LineReader::read_line(int fd, std::string_view& line, int timeout_ms, Cancel cancel) noexcept {
  const std::int64_t deadline = deadline_after(timeout_ms);
  for (;;) {
    const char* begin = buffer_ + consumed_;
    const void* nl = std::memchr(begin, '\n', used_ - consumed_);
    if (nl != nullptr) {
      const std::size_t len = static_cast<std::size_t>(static_cast<const char*>(nl) - begin) + 1;
      line = std::string_view(begin, len);
      consumed_ += len;
      return IoStatus::kOk;
    }
    const IoStatus s = fill(fd, deadline, cancel);
    if (s == IoStatus::kTooLong) clear();
    if (s != IoStatus::kOk) return s;
  }
}

IoStatus LineReader::read_exact(int fd, std::size_t n, std::string_view& bytes, int timeout_ms,
                                Cancel cancel) noexcept {
  if (n > kCapacity) return IoStatus::kTooLong;
  const std::int64_t deadline = deadline_after(timeout_ms);
  while (used_ - consumed_ < n) {
    const IoStatus s = fill(fd, deadline, cancel);
    if (s != IoStatus::kOk) return s;
  }
  bytes = std::string_view(buffer_ + consumed_, n);
  consumed_ += n;
  return IoStatus::kOk;
}

}  // namespace coopnav::ir
