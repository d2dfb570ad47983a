// POSIX tick and watchdog; see posix_devices.hpp.
#include "coopnav/firmware/posix/posix_devices.hpp"

#include <unistd.h>
#include <cerrno>
#include <csignal>
#include <cstdlib>

namespace coopnav::firmware::posix {
namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;

std::int64_t to_ns(const timespec& t) noexcept { return std::int64_t{t.tv_sec} * kNsPerS + t.tv_nsec; }

timespec from_ns(std::int64_t ns) noexcept {
  timespec t{};
  t.tv_sec = static_cast<time_t>(ns / kNsPerS);
  t.tv_nsec = static_cast<long>(ns % kNsPerS);
  return t;
}

void on_watchdog_expired(int) {
  static const char kMessage[] = "coopnav-board: watchdog expired (a tick hung), aborting\n";
  const ssize_t ignored = write(STDERR_FILENO, kMessage, sizeof(kMessage) - 1);
  (void)ignored;
  std::abort();
}

}  // namespace

std::int64_t monotonic_ns() noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return to_ns(now);
}

PosixTickSource::PosixTickSource() noexcept { restart(); }

void PosixTickSource::restart() noexcept {
  deadline_ = from_ns(monotonic_ns());
  catch_up_ = 0;
}

hal::TickStatus PosixTickSource::wait_next() noexcept {
  if (stop_.load(std::memory_order_relaxed)) return hal::TickStatus::kStopped;
  std::int64_t deadline = to_ns(deadline_) + kPeriodNs;
  std::int64_t now = monotonic_ns();
  hal::TickStatus status = hal::TickStatus::kOk;
  if (now >= deadline + kPeriodNs) {  // at least one whole period late
    if (catch_up_ < kMaxCatchUpTicks) {
      ++catch_up_;  // run this tick at once, keep the schedule
    } else {
      const std::int64_t behind = (now - deadline) / kPeriodNs;  // skip what cannot be caught up
      missed_ += static_cast<std::uint64_t>(behind);
      ticks_ += static_cast<std::uint64_t>(behind);
      deadline += behind * kPeriodNs;
      catch_up_ = 0;
    }
    status = hal::TickStatus::kOverrun;
  } else {
    catch_up_ = 0;
    const timespec target = from_ns(deadline);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &target, nullptr) == EINTR) {
      if (stop_.load(std::memory_order_relaxed)) return hal::TickStatus::kStopped;
    }
    now = monotonic_ns();
  }
  lateness_ns_ = now - deadline;
  deadline_ = from_ns(deadline);
  ++ticks_;
  return status;
}

PosixWatchdog::~PosixWatchdog() {
  if (active_) timer_delete(timer_);
}

void PosixWatchdog::start(std::uint32_t timeout_ms) noexcept {
  if (active_ || timeout_ms == 0) return;
  struct sigaction action {};
  action.sa_handler = on_watchdog_expired;
  sigemptyset(&action.sa_mask);
  sigaction(SIGALRM, &action, nullptr);
  sigevent event{};
  event.sigev_notify = SIGEV_SIGNAL;
  event.sigev_signo = SIGALRM;
  if (timer_create(CLOCK_MONOTONIC, &event, &timer_) != 0) return;
  interval_.it_value = from_ns(std::int64_t{timeout_ms} * 1'000'000);
  active_ = true;
  kick();
}

void PosixWatchdog::disarm() noexcept {
  if (!active_) return;
  const itimerspec off{};
  timer_settime(timer_, 0, &off, nullptr);
}

void PosixWatchdog::kick() noexcept {
  if (!active_) return;
  if (kicks_++ % kKickDivider == 0) timer_settime(timer_, 0, &interval_, nullptr);
}

}  // namespace coopnav::firmware::posix
