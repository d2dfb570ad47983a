#include "coopnav/ir/ir_link.hpp"

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "coopnav/ir/irtrans_protocol.hpp"
#include "coopnav/ir/tcp.hpp"

namespace coopnav::ir {
namespace {

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleep_ns(std::int64_t ns) noexcept {
  timespec ts{static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
  while (nanosleep(&ts, &ts) != 0) {
  }
}

}  // namespace

IrLink::IrLink(IrLinkConfig config) : config_(std::move(config)) {}

IrLink::~IrLink() { stop(); }

bool IrLink::connect_once(int& error) noexcept {
  TcpResult r = tcp_connect(config_.host.c_str(), config_.port, config_.connect_timeout_ms);
  if (!r.fd.valid()) {
    error = r.error;
    return false;
  }
  if (write_all(r.fd.get(), kAsciiModeHello, config_.reply_timeout_ms) != IoStatus::kOk) {
    error = EPIPE;
    return false;
  }
  fd_ = r.fd.release();
  connected_.store(true, std::memory_order_relaxed);
  return true;
}

void IrLink::start() {
  int error = 0;
  if (!connect_once(error)) {
    throw std::runtime_error("cannot reach the IRTrans server at " + config_.host + ":" +
                             std::to_string(config_.port) + ": " + std::strerror(error) +
                             " (is irserver running? check ir.host and ir.port)");
  }
  // The first exchange proves it speaks IRTrans: make the humanoid stand still.
  if (send_command(HumanoidCommand::kStop) == SendOutcome::kFailed) {
    throw std::runtime_error("the server at " + config_.host + ":" + std::to_string(config_.port) +
                             " did not answer an IRTrans ASCII request");
  }
  stop_requested_.store(false);
  thread_ = std::thread([this] { run(); });
}

void IrLink::stop() noexcept {
  if (!thread_.joinable()) return;
  stop_requested_.store(true);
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
  if (n == 0 || write_all(fd_, std::string_view(line, n), config_.reply_timeout_ms) != IoStatus::kOk ||
      reader.read_line(fd_, reply, config_.reply_timeout_ms) != IoStatus::kOk) {
    failures_.fetch_add(1, std::memory_order_relaxed);
    ::close(fd_);
    fd_ = -1;
    connected_.store(false, std::memory_order_relaxed);
    return SendOutcome::kFailed;
  }
  const ParsedReply parsed = parse_reply(reply);
  if (parsed.kind == ReplyParse::kOk) {
    sent_.fetch_add(1, std::memory_order_relaxed);
    return SendOutcome::kAcked;
  }
  refused_.fetch_add(1, std::memory_order_relaxed);
  return SendOutcome::kRefused;
}

void IrLink::run() noexcept {
  RepeatScheduler schedule(config_.repeat_period_ns);
  schedule.request(HumanoidCommand::kStop);
  schedule.sent(monotonic_ns());  // start() just sent it
  std::int64_t backoff_ns = config_.backoff_initial_ns;
  std::int64_t next_connect_ns = 0;

  while (!stop_requested_.load(std::memory_order_relaxed)) {
    HumanoidCommand c;
    while (requests_.pop(c)) schedule.request(c);
    const std::int64_t now = monotonic_ns();

    if (fd_ < 0) {
      if (now >= next_connect_ns) {
        int error = 0;
        if (connect_once(error)) {
          reconnects_.fetch_add(1, std::memory_order_relaxed);
          backoff_ns = config_.backoff_initial_ns;
          schedule.failed();  // re-assert the wanted command on the new connection
        } else {
          last_errno_.store(error, std::memory_order_relaxed);
          next_connect_ns = now + backoff_ns;
          backoff_ns = std::min(backoff_ns * 2, config_.backoff_max_ns);
        }
      }
    }
    if (fd_ >= 0) {
      if (const auto due = schedule.due(now)) {
        if (send_command(*due) == SendOutcome::kFailed) {
          schedule.failed();
          next_connect_ns = now + backoff_ns;
        } else {
          schedule.sent(now);
        }
      }
    }
    sleep_ns(config_.poll_period_ns);
  }

  // The mission ended or aborted: the humanoid must not walk on.
  if (fd_ < 0) {
    int error = 0;
    connect_once(error);
  }
  if (fd_ >= 0) send_command(HumanoidCommand::kStop);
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
