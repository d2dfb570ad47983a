#include "coopnav/camera/capture_thread.hpp"

#include <exception>

#include "coopnav/rt/periodic_loop.hpp"

namespace coopnav::camera {

void CaptureThread::start() {
  if (thread_.joinable()) return;
  stop_requested_.store(false, std::memory_order_relaxed);
  thread_ = std::thread([this] { run(); });
}

void CaptureThread::stop() noexcept {
  stop_requested_.store(true, std::memory_order_relaxed);
  if (thread_.joinable()) thread_.join();
}

CaptureStats CaptureThread::stats() const noexcept {
  CaptureStats s;
  s.frames_published = published_.load(std::memory_order_relaxed);
  s.read_failures = read_failures_.load(std::memory_order_relaxed);
  s.convert_errors = convert_errors_.load(std::memory_order_relaxed);
  s.last_error = last_error_.load(std::memory_order_relaxed);
  return s;
}

std::int64_t frame_stamp_ns(std::int64_t exposure_ns, std::int64_t now_ns) noexcept {
  return (exposure_ns > 0 && exposure_ns <= now_ns && now_ns - exposure_ns <= kMaxExposureAgeNs) ? exposure_ns : now_ns;
}

void CaptureThread::run() noexcept {
  const rt::MonotonicClock clock;
  cv::Mat raw;
  while (!stop_requested_.load(std::memory_order_relaxed)) {
    bool got = false;
    try {
      got = source_.read(raw);
    } catch (const std::exception&) {
      got = false;  // an OpenCV exception from the backend: a failed read
    }
    if (!got) {
      read_failures_.fetch_add(1, std::memory_order_relaxed);
      clock.sleep_until(clock.now_ns() + kReadRetryDelayNs);
      continue;
    }
    const std::int64_t stamp_ns = frame_stamp_ns(source_.exposure_ns(), clock.now_ns());
    const ConvertResult r = convert_frame(raw, format_, out_.back().image);
    if (r != ConvertResult::kOk) {
      convert_errors_.fetch_add(1, std::memory_order_relaxed);
      last_error_.store(r, std::memory_order_relaxed);
      continue;
    }
    out_.publish(stamp_ns);
    published_.fetch_add(1, std::memory_order_relaxed);
  }
}

}  // namespace coopnav::camera
