// coopnav/rt/frame_exchange.hpp — a lock-free triple buffer of camera
// frames between one producer (a capture thread, or the simulator) and the
// real-time loop (one consumer).
//
// Three preallocated frames: the producer fills back(), publish() swaps it
// with the middle one and marks it fresh; the loop's acquire() swaps the
// middle one into the front when it is fresh and returns it, else nullptr.
// Neither side ever waits for the other; a frame the loop did not take in
// time is overwritten by the next one (counted: frames_overwritten()). The
// front frame stays valid and untouched until the next acquire().
//
// Memory: three cv::Mat of the given size and type, allocated by the
// constructor; nothing after. back()/publish()/acquire() are O(1), noexcept,
// allocation free, one atomic exchange each: real-time safe. The producer
// must write into back().image in place (same size and type: cv::Mat keeps the
// buffer), never assign a new Mat to it.
//
// A tap (set_tap(), before the producer starts) sees every frame on the
// producer's thread as publish() hands it over: the live view's camera
// channels (host/live FrameTap) copy one now and then from there, so the loop
// side is untouched.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>

#include <opencv2/core.hpp>

namespace coopnav::rt {

struct CameraFrame {
  cv::Mat image;
  std::int64_t stamp_ns = 0;   // capture time (CLOCK_MONOTONIC or simulated)
  std::uint64_t sequence = 0;  // 1, 2, ... in publish order
};

// A second reader of the frames on the producer's thread: offer() gets the
// frame publish() is about to hand over. It must return at once (copy it or
// skip it) and keep no reference to it.
class FrameTap {
 public:
  virtual void offer(const CameraFrame& frame) noexcept = 0;

 protected:
  ~FrameTap() = default;
};

class FrameExchange {
 public:
  FrameExchange(int rows, int cols, int cv_type) {
    for (CameraFrame& f : frames_) f.image.create(rows, cols, cv_type);
  }
  FrameExchange(const FrameExchange&) = delete;
  FrameExchange& operator=(const FrameExchange&) = delete;

  // Producer side.
  CameraFrame& back() noexcept { return frames_[back_]; }
  void publish(std::int64_t stamp_ns) noexcept {
    CameraFrame& f = frames_[back_];
    f.stamp_ns = stamp_ns;
    f.sequence = ++published_;
    if (tap_ != nullptr) tap_->offer(f);
    const std::uint32_t old = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    if ((old & kFresh) != 0) overwritten_.fetch_add(1, std::memory_order_relaxed);
    back_ = old & kIndexMask;
  }

  // Consumer side: the newest frame if one was published since the last call.
  const CameraFrame* acquire() noexcept {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return nullptr;
    const std::uint32_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndexMask;
    return &frames_[front_];
  }

  std::uint64_t frames_published() const noexcept { return published_; }  // producer thread only
  std::uint64_t frames_overwritten() const noexcept { return overwritten_.load(std::memory_order_relaxed); }

  // Before the producer starts; null: none.
  void set_tap(FrameTap* tap) noexcept { tap_ = tap; }

 private:
  static constexpr std::uint32_t kFresh = 4;
  static constexpr std::uint32_t kIndexMask = 3;
  std::array<CameraFrame, 3> frames_;
  std::uint32_t back_ = 0;                // producer's
  std::atomic<std::uint32_t> middle_{1};  // shared: index | kFresh
  std::uint32_t front_ = 2;               // consumer's
  std::uint64_t published_ = 0;
  FrameTap* tap_ = nullptr;
  std::atomic<std::uint64_t> overwritten_{0};
};

}  // namespace coopnav::rt
