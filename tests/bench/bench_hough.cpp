// bench_hough — our Hough transform (coopnav::vision::HoughDetector) against
// cv::HoughLines on the same binary images, in one process: rendered floors
// of the thesis's geometry at 160x120, 320x240 and 640x480, thresholded.
// Prints per-call times (median of 15 interleaved batches), the ratio, the lines
// found, and the heap allocations counted during our detect() calls and
// during cv::HoughLines (malloc-family hook, see below).
#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "coopnav/vision/hough.hpp"
#include "coopnav/vision/threshold.hpp"
#include "floor_test_scenes.hpp"

// Allocations are counted with tests/support/allocation_counter (every
// malloc-family call and operator new of this thread).
#include "allocation_counter.hpp"

namespace {

using Clock = std::chrono::steady_clock;

struct Case {
  int width_px, height_px;
  std::vector<cv::Mat> binaries;
};

// Robot poses along the thesis path area, each seeing one or more lines.
constexpr double kPoses[][3] = {{1.5, 0.7, 30.0},  {2.0, 1.7, 80.0}, {3.0, 2.6, -110.0},
                                {2.5, 2.1, 200.0}, {1.0, 1.2, 10.0}, {3.1, 2.8, -95.0}};

Case make_case(int w, int h) {
  Case c{w, h, {}};
  const coopnav::CameraIntrinsics k = floor_test::floor_camera(w, h);
  coopnav::vision::ThresholdConfig tc;
  tc.threshold = 120;
  for (const auto& p : kPoses) {
    const cv::Mat gray =
        floor_test::render_floor_gray(k, floor_test::T_world_robot(p[0], p[1], p[2]), floor_test::thesis_floor_lines(),
                                      floor_test::thesis_floor_appearance(), 2.0);
    cv::Mat binary(gray.size(), CV_8UC1);
    coopnav::vision::binarize(gray, tc, binary);
    c.binaries.push_back(binary);
  }
  return c;
}

// Per-call times of `ours` and `theirs`, batches interleaved (ours, theirs,
// ours, ...) so that load from other processes hits both alike; medians.
// Heap allocations are counted during the calls of each, and only then.
struct Timing {
  double ours_us, theirs_us;
  std::size_t our_allocations, their_allocations;
};

template <typename F, typename G>
Timing time_interleaved(int batches, int calls_per_batch, F&& ours, G&& theirs) {
  std::vector<double> a, b;
  a.reserve(static_cast<std::size_t>(batches));
  b.reserve(static_cast<std::size_t>(batches));
  Timing t{0, 0, 0, 0};
  for (int k = 0; k < batches; ++k) {
    coopnav::test::start_counting_allocations();
    auto t0 = Clock::now();
    for (int i = 0; i < calls_per_batch; ++i) ours(i);
    auto t1 = Clock::now();
    t.our_allocations += coopnav::test::stop_counting_allocations().allocations;
    a.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / calls_per_batch);
    coopnav::test::start_counting_allocations();
    t0 = Clock::now();
    for (int i = 0; i < calls_per_batch; ++i) theirs(i);
    t1 = Clock::now();
    t.their_allocations += coopnav::test::stop_counting_allocations().allocations;
    b.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / calls_per_batch);
  }
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  t.ours_us = a[a.size() / 2];
  t.theirs_us = b[b.size() / 2];
  return t;
}

}  // namespace

int main() {
  std::printf("bench_hough: coopnav HoughDetector vs cv::HoughLines (OpenCV %s), same binary images\n", CV_VERSION);
  std::printf(
      "rho 1 px, theta 1 deg, threshold = width / 4; %zu rendered floor frames per size; "
      "allocation counting: %s\n\n",
      std::size(kPoses), coopnav::test::allocation_counting_available() ? "on" : "OFF");
  std::printf("%-9s %9s %11s %11s %7s %10s %10s %10s %10s\n", "size", "set_px", "ours_us", "opencv_us", "ratio",
              "our_lines", "cv_lines", "our_alloc", "cv_alloc");
  bool all_zero = true;
  for (const auto& size : {std::pair{160, 120}, std::pair{320, 240}, std::pair{640, 480}}) {
    const Case c = make_case(size.first, size.second);
    coopnav::vision::HoughConfig hc;
    hc.width_px = c.width_px;
    hc.height_px = c.height_px;
    hc.vote_threshold = c.width_px / 4;
    coopnav::vision::HoughDetector detector(hc);
    coopnav::vision::HoughLines lines;
    std::vector<cv::Vec2f> cv_lines;
    const std::size_t frames = c.binaries.size();
    const int calls = std::max(6, 6 * (160 * 120 * 40) / (c.width_px * c.height_px));

    // Warm up both (OpenCV's first call initialises its internals).
    for (const cv::Mat& b : c.binaries) {
      detector.detect(b, lines);
      cv::HoughLines(b, cv_lines, 1.0, CV_PI / 180, hc.vote_threshold);
    }
    std::size_t our_lines = 0, their_lines = 0, set_pixels = 0;
    for (const cv::Mat& b : c.binaries) {
      detector.detect(b, lines);
      our_lines += lines.lines.size();
      set_pixels += detector.set_pixel_count();
      cv::HoughLines(b, cv_lines, 1.0, CV_PI / 180, hc.vote_threshold);
      their_lines += cv_lines.size();
    }
    const Timing t = time_interleaved(
        15, calls, [&](int i) { detector.detect(c.binaries[static_cast<std::size_t>(i) % frames], lines); },
        [&](int i) {
          cv::HoughLines(c.binaries[static_cast<std::size_t>(i) % frames], cv_lines, 1.0, CV_PI / 180,
                         hc.vote_threshold);
        });
    const double ours_us = t.ours_us, cv_us = t.theirs_us;
    const std::size_t our_allocations = t.our_allocations, cv_allocations = t.their_allocations;
    all_zero = all_zero && our_allocations == 0;
    char label[16];
    std::snprintf(label, sizeof label, "%dx%d", c.width_px, c.height_px);
    std::printf("%-9s %9.0f %11.1f %11.1f %6.2fx %10.1f %10.1f %10zu %10zu\n", label,
                static_cast<double>(set_pixels) / static_cast<double>(frames), ours_us, cv_us, cv_us / ours_us,
                static_cast<double>(our_lines) / static_cast<double>(frames),
                static_cast<double>(their_lines) / static_cast<double>(frames), our_allocations, cv_allocations);
  }
  std::printf(
      "\nratio = opencv_us / ours_us (> 1: ours faster). set_px, *_lines: mean per frame. "
      "*_alloc: heap allocations during all timed calls (%s).\n",
      all_zero ? "ours: zero" : "ours: NOT zero");
  std::printf("our_lines are after non-maximum suppression; cv_lines include OpenCV's near-duplicate local maxima.\n");
  return all_zero ? 0 : 1;
}
