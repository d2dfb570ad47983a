// coopnav/ir/tcp.hpp — the few TCP operations the IR link and the simulated
// IRTrans server need: connect with a timeout, listen on loopback, read a line
// with a timeout into a fixed buffer, write all bytes with a timeout.
//
// Not real-time code (system calls that wait); used on the IR thread and in
// the simulator. No allocation after construction; errors are returned, never
// thrown (except where noted). SIGPIPE is never raised (MSG_NOSIGNAL).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace coopnav::ir {

// An owned file descriptor, closed on destruction.
class Fd {
 public:
  Fd() noexcept = default;
  explicit Fd(int fd) noexcept : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(other.release()) {}
  Fd& operator=(Fd&& other) noexcept;
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() { reset(); }

  int get() const noexcept { return fd_; }
  bool valid() const noexcept { return fd_ >= 0; }
  int release() noexcept {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  void reset() noexcept;

 private:
  int fd_ = -1;
};

// Up to two descriptors that cancel a wait as soon as one is readable (an
// eventfd a stop() writes, a signalfd of the operator's Ctrl-C); -1: none.
struct Cancel {
  int fd[2] = {-1, -1};
};

struct TcpResult {
  Fd fd;
  int error = 0;  // errno on failure (ETIMEDOUT for a timeout); 0 on success
};

// Connects to host:port (numeric IPv4/IPv6 or a name) within timeout_ms;
// error ECANCELED when `cancel` fired first.
TcpResult tcp_connect(const char* host, std::uint16_t port, int timeout_ms, Cancel cancel = {}) noexcept;

// Listens on 127.0.0.1:port (0 = any free port); `bound_port` receives the port.
TcpResult tcp_listen_loopback(std::uint16_t port, std::uint16_t& bound_port) noexcept;

enum class IoStatus { kOk, kTimeout, kClosed, kTooLong, kError, kCancelled };  // kCancelled: `cancel` fired

// Writes all of `data` within timeout_ms. Every timeout in this file is a
// deadline for the whole call (a peer trickling bytes cannot extend it).
IoStatus write_all(int fd, std::string_view data, int timeout_ms, Cancel cancel = {}) noexcept;

// Reads bytes from a stream and hands out complete lines. Capacity is fixed.
class LineReader {
 public:
  static constexpr std::size_t kCapacity = 512;

  // Waits at most timeout_ms in all for one complete line (newline included) and
  // sets `line` to it (valid until the next call). kTooLong: a line longer
  // than kCapacity; the buffer is then discarded.
  IoStatus read_line(int fd, std::string_view& line, int timeout_ms, Cancel cancel = {}) noexcept;
  // Reads exactly n bytes (n <= kCapacity), e.g. the "ASCI" hello.
  IoStatus read_exact(int fd, std::size_t n, std::string_view& bytes, int timeout_ms, Cancel cancel = {}) noexcept;
  void clear() noexcept { used_ = consumed_ = 0; }

 private:
  IoStatus fill(int fd, std::int64_t deadline_ms, Cancel cancel) noexcept;  // CLOCK_MONOTONIC ms
  void compact() noexcept;

  char buffer_[kCapacity] = {};
  std::size_t used_ = 0;      // bytes in buffer_
  std::size_t consumed_ = 0;  // bytes already handed out
};

}  // namespace coopnav::ir
