// CaptureThread on a scripted FrameSource: good frames are converted in place
// into the FrameExchange and published with a CLOCK_MONOTONIC stamp; a frame
// of the wrong size is counted and dropped (never published, no crash); a
// failed read is counted and retried; stop() joins.
#include <CppUTest/TestHarness.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "coopnav/camera/capture_thread.hpp"
#include "coopnav/rt/periodic_loop.hpp"

using namespace coopnav;
using namespace coopnav::camera;

namespace {

constexpr int kRows = 24;
constexpr int kCols = 32;

// One scripted step: a frame (BGR, filled with `value`, of the given size) or
// a failed read. After the script: failed reads.
struct Step {
  bool ok;
  int rows, cols, value;
};

class ScriptedSource final : public FrameSource {
 public:
  explicit ScriptedSource(std::vector<Step> script) : script_(std::move(script)) {}
  bool read(cv::Mat& raw) override {
    const std::size_t i = next_.load();
    if (i >= script_.size()) {
      exhausted_reads_.fetch_add(1);
      return false;
    }
    const Step& s = script_[i];
    if (s.ok) {
      raw.create(s.rows, s.cols, CV_8UC3);
      raw.setTo(cv::Scalar(s.value, s.value, s.value));
    }
    next_.store(i + 1);
    return s.ok;
  }
  bool finished() const { return next_.load() >= script_.size() && exhausted_reads_.load() > 0; }

 private:
  std::vector<Step> script_;
  std::atomic<std::size_t> next_{0};
  std::atomic<int> exhausted_reads_{0};
};

bool wait_for(const ScriptedSource& s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!s.finished()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

}  // namespace

TEST_GROUP(CaptureThread){};

TEST(CaptureThread, PublishesGoodFramesAndCountsWrongSizeAndFailedReads) {
  ScriptedSource source({{true, kRows, kCols, 10},
                         {true, kRows * 2, kCols * 2, 20},  // wrong size: dropped
                         {false, 0, 0, 0},                  // failed read
                         {true, kRows, kCols, 30},
                         {true, kRows, kCols + 1, 40}});  // wrong size: dropped
  rt::FrameExchange exchange(kRows, kCols, CV_8UC1);
  std::vector<const uchar*> buffers;
  for (int i = 0; i < 3; ++i) {
    buffers.push_back(exchange.back().image.data);
    exchange.publish(0);  // cycle the three slots once to learn their buffers
    CHECK(exchange.acquire() != nullptr);
  }
  const std::uint64_t published_before = exchange.frames_published();
  const rt::MonotonicClock clock;
  const std::int64_t t_before = clock.now_ns();
  CaptureThread capture(source, PixelFormat::kGray, exchange);
  capture.start();
  CHECK(wait_for(source));
  capture.stop();
  const std::int64_t t_after = clock.now_ns();

  const CaptureStats s = capture.stats();
  LONGS_EQUAL(2, s.frames_published);
  LONGS_EQUAL(2, s.convert_errors);
  CHECK(s.last_error == ConvertResult::kWrongSize);
  CHECK(s.read_failures >= 2);  // the scripted one and at least one after the script
  LONGS_EQUAL(published_before + 2, exchange.frames_published());

  const rt::CameraFrame* f = exchange.acquire();
  CHECK(f != nullptr);
  LONGS_EQUAL(kRows, f->image.rows);
  LONGS_EQUAL(kCols, f->image.cols);
  LONGS_EQUAL(CV_8UC1, f->image.type());
  // The newest good frame (30), converted to gray in place in one of the slots.
  LONGS_EQUAL(30, f->image.at<uchar>(0, 0));
  LONGS_EQUAL(30, f->image.at<uchar>(kRows - 1, kCols - 1));
  CHECK(f->image.data == buffers[0] || f->image.data == buffers[1] || f->image.data == buffers[2]);
  CHECK(f->stamp_ns >= t_before && f->stamp_ns <= t_after);
  POINTERS_EQUAL(nullptr, exchange.acquire());    // nothing newer
  LONGS_EQUAL(1, exchange.frames_overwritten());  // frame 10 was overwritten by 30 unread
}

TEST(CaptureThread, StopWithoutStartAndTwiceIsSafe) {
  ScriptedSource source({});
  rt::FrameExchange exchange(kRows, kCols, CV_8UC3);
  CaptureThread capture(source, PixelFormat::kBgr, exchange);
  capture.stop();
  capture.start();
  CHECK(wait_for(source));
  capture.stop();
  capture.stop();
  LONGS_EQUAL(0, capture.stats().frames_published);
  CHECK(capture.stats().read_failures >= 1);
  POINTERS_EQUAL(nullptr, exchange.acquire());
}
