// coopnav/camera/capture_thread.hpp — one camera's capture thread: reads
// frames from a FrameSource, converts each in place into the FrameExchange's
// back() image (gray or BGR, convert_frame()) and publishes it with the
// CLOCK_MONOTONIC time at which read() returned (the loop's clock; it lags the
// exposure by the driver's latency, at most about one frame period).
//
// A frame of the wrong size or type is counted (stats().convert_errors, and
// the last error kept) and dropped, never published; a failed read is counted
// (stats().read_failures) and retried after kReadRetryDelayNs. Neither ends
// the thread. stop() asks the thread to end and joins it (it returns after the
// source's current read(), at most the source's timeout).
//
// Memory: the raw frame (reused by the source), the thread; nothing per frame
// once the raw buffer has its size. stats() is lock-free, any thread. Not
// real-time code itself; its only contact with the loop is the FrameExchange
// (lock-free, the loop never waits).
#pragma once

#include <atomic>
#include <cstdint>
#include <thread>

#include <opencv2/core.hpp>

#include "coopnav/camera/frame_convert.hpp"
#include "coopnav/camera/frame_source.hpp"
#include "coopnav/rt/frame_exchange.hpp"

namespace coopnav::camera {

inline constexpr std::int64_t kReadRetryDelayNs = 10'000'000;  // after a failed read

struct CaptureStats {
  std::uint64_t frames_published = 0;
  std::uint64_t read_failures = 0;
  std::uint64_t convert_errors = 0;  // wrong size / type: dropped
  ConvertResult last_error = ConvertResult::kOk;
};

class CaptureThread {
 public:
  // `source` and `out` must outlive the thread. out's images have the
  // configured size and cv_type_of(format) (FrameExchange allocates them).
  CaptureThread(FrameSource& source, PixelFormat format, rt::FrameExchange& out) noexcept
      : source_(source), format_(format), out_(out) {}
  ~CaptureThread() { stop(); }
  CaptureThread(const CaptureThread&) = delete;
  CaptureThread& operator=(const CaptureThread&) = delete;

  void start();          // launches the thread (std::system_error if it cannot)
  void stop() noexcept;  // idempotent; joins

  CaptureStats stats() const noexcept;

 private:
  void run() noexcept;

  FrameSource& source_;
  PixelFormat format_;
  rt::FrameExchange& out_;
  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<std::uint64_t> published_{0}, read_failures_{0}, convert_errors_{0};
  std::atomic<ConvertResult> last_error_{ConvertResult::kOk};
};

}  // namespace coopnav::camera
