// coopnav/ir/ir_link.hpp — the humanoid's IR link: an IRTrans client on its
// own (non-real-time) thread, fed by the real-time loop through a lock-free
// ring.
//
// The loop calls request(command) each cycle (real-time safe: one push into an
// SPSC ring, no system call). The IR thread keeps the latest requested command
// and sends it to the IRTrans server ("Asnd robosapien,<command>"): at once
// when it changes, and again every repeat period while it stays the same, so
// that an IR code lost on its way to the humanoid is made good. Lost
// connections are retried with exponential backoff; stop() sends `stop` to the
// humanoid before it closes. The thread never blocks the loop.
//
// Two clocks. Threaded (the default, `coopnav run`, `coopnav sim --realtime`):
// the thread looks at the ring every poll period and times repeats and
// backoff on CLOCK_MONOTONIC. Stepped (`IrLinkConfig::stepped`, lock-step
// simulation): the thread acts only when the driver calls service_at(t) with
// the loop's time t, so repeats, backoff and reconnects happen at the same
// loop times whatever the machine's or the build's speed; the driver waits for
// service_done() (serving the IRTrans server meanwhile when it is in the same
// thread). Socket timeouts stay wall-clock guards in both modes.
//
// Memory: fixed after construction (a 64-entry ring, one line buffer).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>

#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/ir/repeat_scheduler.hpp"
#include "coopnav/ir/tcp.hpp"
#include "coopnav/shared/spsc_ring.hpp"

namespace coopnav::ir {

struct IrLinkConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 21000;
  std::int64_t repeat_period_ns = 1'000'000'000;  // re-send an unchanged command this often
  int connect_timeout_ms = 1000;
  int reply_timeout_ms = 1000;
  std::int64_t backoff_initial_ns = 100'000'000;  // first retry after a lost connection
  std::int64_t backoff_max_ns = 2'000'000'000;
  std::int64_t poll_period_ns = 5'000'000;  // how often the thread looks at the ring (threaded)
  bool stepped = false;                     // lock-step: time comes from service_at()
};

// Snapshot of the link, readable from any thread.
struct IrLinkStatus {
  bool connected = false;
  std::uint64_t commands_sent = 0;     // acknowledged "RESULT OK" by the server
  std::uint64_t commands_refused = 0;  // "RESULT ERROR" from the server
  std::uint64_t send_failures = 0;     // write/reply failures (connection dropped)
  std::uint64_t reconnects = 0;        // successful connects after the first
  std::uint32_t requests_dropped = 0;  // ring full (the loop outran the thread)
  int last_errno = 0;
};

class IrLink {
 public:
  explicit IrLink(IrLinkConfig config);
  ~IrLink();
  IrLink(const IrLink&) = delete;
  IrLink& operator=(const IrLink&) = delete;

  // Start-up (not real-time): connects once, sends `stop` and starts the
  // thread. Throws std::runtime_error naming the server and the reason when it
  // cannot be reached or does not acknowledge that `stop` with a well-formed
  // IRTrans reply ("**NNNNN RESULT OK"; an HTTP server, "RESULT ERROR" or a
  // wrong length field is refused), so a wrong address is a clear error at
  // start, not a silent retry. Takes at most connect_timeout_ms plus two
  // reply_timeout_ms (deadlines, whatever the server trickles).
  // `interrupt_fd` (optional; e.g. a signalfd of SIGINT/SIGTERM): readable
  // means the operator gave up, and start() throws "interrupted" at once
  // instead of waiting out the deadlines.
  void start(int interrupt_fd = -1);
  // Ends the thread: an exchange in flight (a silent or trickling server) is
  // cancelled at once, then `stop` is sent to the humanoid (best effort, one
  // exchange within its deadlines; stepped: unless `stop` was the last
  // command acknowledged). Returns within connect_timeout_ms + 3 x
  // reply_timeout_ms whatever the server does. Idempotent.
  void stop() noexcept;

  // Stepped mode only: one service pass (take the ring's requests, reconnect
  // when the backoff has run out, send what is due) at loop time now_ns, on
  // the IR thread. Returns at once; service_done() turns true when the pass
  // has finished. Call again only after that. Real-time safe (atomics).
  void service_at(std::int64_t now_ns) noexcept;
  bool service_done() const noexcept {
    return service_done_seq_.load(std::memory_order_acquire) == service_seq_.load(std::memory_order_relaxed);
  }

  // Real-time safe: hands the latest command to the IR thread (latest wins).
  // Returns false when the ring was full (counted in requests_dropped).
  bool request(HumanoidCommand command) noexcept { return requests_.push(command); }

  IrLinkStatus status() const noexcept;
  std::uint16_t port() const noexcept { return config_.port; }

 private:
  enum class SendOutcome { kAcked, kRefused, kFailed };

  void run() noexcept;
  void run_stepped() noexcept;
  // One pass of the link's logic at time now_ns (either clock).
  void service(std::int64_t now_ns) noexcept;
  void final_stop() noexcept;
  bool connect_once(int& error) noexcept;
  SendOutcome send_command(HumanoidCommand command) noexcept;
  std::string last_reply_printable() const;

  IrLinkConfig config_;
  RepeatScheduler schedule_;
  std::int64_t backoff_ns_ = 0;
  std::int64_t next_connect_ns_ = 0;
  bool last_acked_stop_ = false;
  char last_reply_[96] = {};  // the start of the last reply line, for start()'s message
  std::size_t last_reply_len_ = 0;
  std::atomic<std::int64_t> service_now_ns_{0};
  std::atomic<std::uint32_t> service_seq_{0}, service_done_seq_{0};
  SpscRing<HumanoidCommand, 64> requests_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  int fd_ = -1;
  // eventfd: stop() makes it readable to cancel the thread's wait (-1 if the
  // kernel refused one: stop() then waits out the deadlines).
  int wake_fd_ = -1;
  Cancel cancel_{};  // what the waits of connect_once/send_command watch

  std::atomic<bool> connected_{false};
  std::atomic<std::uint64_t> sent_{0}, refused_{0}, failures_{0}, reconnects_{0};
  std::atomic<int> last_errno_{0};
};

}  // namespace coopnav::ir
