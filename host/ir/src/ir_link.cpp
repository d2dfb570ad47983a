#include "coopnav/ir/ir_link.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "coopnav/common/monotonic.hpp"
#include "coopnav/ir/irtrans_protocol.hpp"
#include "coopnav/ir/tcp.hpp"

namespace coopnav::ir {

IrLink::IrLink(IrLinkConfig config)
    : config_(std::move(config)), schedule_(config_.repeat_period_ns), backoff_ns_(config_.backoff_initial_ns) {
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  cancel_.fd[0] = wake_fd_;
}

IrLink::~IrLink() {
  stop();
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

bool IrLink::connect_once(int& error) noexcept {
  TcpResult r = tcp_connect(config_.host.c_str(), config_.port, config_.connect_timeout_ms, cancel_);
  if (!r.fd.valid()) {
    error = r.error;
    return false;
  }
  if (const IoStatus w = write_all(r.fd.get(), kAsciiModeHello, config_.reply_timeout_ms, cancel_);
      w != IoStatus::kOk) {
    error = w == IoStatus::kCancelled ? ECANCELED : EPIPE;
    return false;
  }
  fd_ = r.fd.release();
  connected_.store(true, std::memory_order_relaxed);
  return true;
}

void IrLink::start(int interrupt_fd) {
  // The operator's interrupt is watched during start-up only (afterwards the
  // final `stop` must not be cancelled by it).
  struct Watch {
    Cancel& c;
    ~Watch() { c.fd[1] = -1; }
  } watch{cancel_};
  cancel_.fd[1] = interrupt_fd;
  const auto interrupted = [&] {
    if (interrupt_fd < 0) return false;
    pollfd p{interrupt_fd, POLLIN, 0};
    return ::poll(&p, 1, 0) == 1;
  };
  int error = 0;
  if (!connect_once(error)) {
    if (error == ECANCELED || interrupted()) {
      throw std::runtime_error("connecting to the IRTrans server at " + config_.host + ":" +
                               std::to_string(config_.port) + ": interrupted");
    }
    throw std::runtime_error("cannot reach the IRTrans server at " + config_.host + ":" + std::to_string(config_.port) +
                             ": " + std::strerror(error) + " (is irserver running? check ir.host and ir.port)");
  }
  // The first exchange proves it speaks IRTrans: make the humanoid stand still.
  // Only a well-formed acknowledgement ("**NNNNN RESULT OK") will do.
  const SendOutcome first = send_command(HumanoidCommand::kStop);
  if (first != SendOutcome::kAcked) {
    const std::string where = "the server at " + config_.host + ":" + std::to_string(config_.port);
    if (fd_ >= 0) {
      ::close(fd_);
      fd_ = -1;
      connected_.store(false);
    }
    if (first == SendOutcome::kFailed && interrupted()) {
      throw std::runtime_error("waiting for " + where + " to acknowledge `stop`: interrupted");
    }
    if (first == SendOutcome::kFailed) {
      throw std::runtime_error(where + " did not answer an IRTrans ASCII request within " +
                               std::to_string(config_.reply_timeout_ms) + " ms");
    }
    throw std::runtime_error(where + " did not acknowledge `stop` (replied \"" + last_reply_printable() +
                             "\"; an IRTrans server replies \"**NNNNN RESULT OK\")");
  }
  stop_requested_.store(false);
  schedule_.request(HumanoidCommand::kStop);
  schedule_.sent(0);  // just sent; stepped time starts at 0, threaded time is set in run()
  if (config_.stepped) {
    thread_ = std::thread([this] { run_stepped(); });
  } else {
    thread_ = std::thread([this] { run(); });
  }
}

void IrLink::stop() noexcept {
  if (!thread_.joinable()) return;
  stop_requested_.store(true);
  if (wake_fd_ >= 0) {
    const std::uint64_t one = 1;
    [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);  // cancels the wait in flight
  }
  if (config_.stepped) {
    service_seq_.fetch_add(1, std::memory_order_release);  // wake the thread
    service_seq_.notify_one();
  }
  thread_.join();
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
  connected_.store(false);
}

IrLink::SendOutcome IrLink::send_command(HumanoidCommand command) noexcept {
  const IrCommandInfo& c = info(command);
  char line[kMaxLineBytes];
  const std::size_t n = format_send_request(c.irtrans_remote, c.irtrans_command, line, sizeof line);
  LineReader reader;
  std::string_view reply;
  if (n == 0 || write_all(fd_, std::string_view(line, n), config_.reply_timeout_ms, cancel_) != IoStatus::kOk ||
      reader.read_line(fd_, reply, config_.reply_timeout_ms, cancel_) != IoStatus::kOk) {
    failures_.fetch_add(1, std::memory_order_relaxed);
    ::close(fd_);
    fd_ = -1;
    connected_.store(false, std::memory_order_relaxed);
    return SendOutcome::kFailed;
  }
  last_reply_len_ = std::min(reply.size(), sizeof last_reply_);
  std::memcpy(last_reply_, reply.data(), last_reply_len_);
  const ParsedReply parsed = parse_reply(reply);
  if (parsed.kind == ReplyParse::kOk) {
    sent_.fetch_add(1, std::memory_order_relaxed);
    last_acked_stop_ = command == HumanoidCommand::kStop;
    return SendOutcome::kAcked;
  }
  refused_.fetch_add(1, std::memory_order_relaxed);
  return SendOutcome::kRefused;
}

void IrLink::service(std::int64_t now) noexcept {
  HumanoidCommand c;
  while (requests_.pop(c)) schedule_.request(c);
  if (fd_ < 0 && now >= next_connect_ns_) {
    int error = 0;
    if (connect_once(error)) {
      reconnects_.fetch_add(1, std::memory_order_relaxed);
      backoff_ns_ = config_.backoff_initial_ns;
      schedule_.failed();  // re-assert the wanted command on the new connection
    } else {
      last_errno_.store(error, std::memory_order_relaxed);
      next_connect_ns_ = now + backoff_ns_;
      backoff_ns_ = std::min(backoff_ns_ * 2, config_.backoff_max_ns);
    }
  }
  if (fd_ >= 0) {
    if (const auto due = schedule_.due(now)) {
      if (send_command(*due) == SendOutcome::kFailed) {
        schedule_.failed();
        next_connect_ns_ = now + backoff_ns_;
      } else {
        schedule_.sent(now);
      }
    }
  }
}

void IrLink::final_stop() noexcept {
  // The wake-up that cancelled the last wait must not cancel this exchange.
  if (wake_fd_ >= 0) {
    std::uint64_t count = 0;
    [[maybe_unused]] const ssize_t n = ::read(wake_fd_, &count, sizeof count);
  }
  // The mission ended or aborted: the humanoid must not walk on.
  if (fd_ < 0) {
    int error = 0;
    connect_once(error);
  }
  if (fd_ >= 0) send_command(HumanoidCommand::kStop);
}

void IrLink::run() noexcept {
  schedule_.sent(monotonic_ns());  // start() just sent `stop`
  while (!stop_requested_.load(std::memory_order_relaxed)) {
    service(monotonic_ns());
    sleep_ns(config_.poll_period_ns);
  }
  final_stop();
}

void IrLink::run_stepped() noexcept {
  std::uint32_t done = service_done_seq_.load(std::memory_order_relaxed);
  for (;;) {
    service_seq_.wait(done, std::memory_order_acquire);
    if (stop_requested_.load(std::memory_order_relaxed)) break;
    done = service_seq_.load(std::memory_order_acquire);
    service(service_now_ns_.load(std::memory_order_relaxed));
    service_done_seq_.store(done, std::memory_order_release);
  }
  // The driver had the humanoid stopped through service_at() already unless
  // the last acknowledged command was another one.
  if (!last_acked_stop_) final_stop();
}

void IrLink::service_at(std::int64_t now_ns) noexcept {
  service_now_ns_.store(now_ns, std::memory_order_relaxed);
  service_seq_.fetch_add(1, std::memory_order_release);
  service_seq_.notify_one();
}

std::string IrLink::last_reply_printable() const {
  std::string out;
  for (std::size_t i = 0; i < last_reply_len_ && out.size() < 80; ++i) {
    const unsigned char c = static_cast<unsigned char>(last_reply_[i]);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c >= 0x7f) {
      out += '?';
    } else {
      out += static_cast<char>(c);
    }
  }
  if (last_reply_len_ > 80) out += "...";
  return out;
}

IrLinkStatus IrLink::status() const noexcept {
  IrLinkStatus s;
  s.connected = connected_.load(std::memory_order_relaxed);
  s.commands_sent = sent_.load(std::memory_order_relaxed);
  s.commands_refused = refused_.load(std::memory_order_relaxed);
  s.send_failures = failures_.load(std::memory_order_relaxed);
  s.reconnects = reconnects_.load(std::memory_order_relaxed);
  s.requests_dropped = requests_.dropped();
  s.last_errno = last_errno_.load(std::memory_order_relaxed);
  return s;
}

}  // namespace coopnav::ir
