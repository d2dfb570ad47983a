// Benchmark: one full floor-frame step — threshold, Hough, line refinement,
// conversion to the robot frame, association and EKF updates — at 320x240
// with 40 landmarks in the state (thesis: 300 ms per 160x120 frame on 2008
// hardware). Reference in the same process: OpenCV's cv::threshold +
// cv::HoughLines on the same images (detection only; it does no SLAM).
#include <chrono>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/slam_experiment.hpp"

using namespace coopnav;
using Clock = std::chrono::steady_clock;

int main() {
  sim::Scenario s = sim::load_scenario(std::string(COOPNAV_SCENARIO_DIR) + "/thesis-3.5.yaml");
  s.camera_floor.width_px = 320;
  s.camera_floor.height_px = 240;
  sim::SlamExperiment e(s, sim::FloorImageMode::kFloorTexture);
  // Frames at the start pose (the filter's origin), with different pixel noise.
  std::vector<cv::Mat> frames;
  sim::FloorCamera camera(s, sim::FloorImageMode::kRayCast);
  for (std::uint32_t i = 0; i < 20; ++i) {
    cv::Mat g;
    camera.render(s.robot.start, i + 1, g);
    frames.push_back(g);
  }
  // 38 distant landmarks (never in view; association still compares against all of them),
  // then the lines in view make it 40.
  e.reset_filter();
  estimation::EkfSlam& filter = e.mutable_filter();
  filter.begin_frame();
  const Eigen::Matrix2d Q = Eigen::Vector2d(1e-6, 1e-5).asDiagonal();
  for (int i = 0; i < 38; ++i) filter.process_line({{10.0 + 0.5 * (i / 2), (i % 2) * kPi / 2}, Q});
  sim::ExperimentResult r;
  e.observe(frames.front(), r);
  std::printf("landmarks in the state: %d\n", e.filter().landmark_count());

  constexpr int kRepeats = 20;
  int lines = 0;
  const auto t0 = Clock::now();
  for (int k = 0; k < kRepeats; ++k)
    for (const cv::Mat& f : frames) lines += e.observe(f, r);
  const auto t1 = Clock::now();
  cv::Mat binary;
  std::vector<cv::Vec2f> cv_lines;
  std::size_t cv_count = 0;
  for (int k = 0; k < kRepeats; ++k)
    for (const cv::Mat& f : frames) {
      cv::threshold(f, binary, s.camera_floor.threshold, 255, cv::THRESH_BINARY_INV);
      cv::HoughLines(binary, cv_lines, 1.0, kPi / 180.0, 80);
      cv_count += cv_lines.size();
    }
  const auto t2 = Clock::now();
  const double n = static_cast<double>(kRepeats * frames.size());
  const double ours_ms = std::chrono::duration<double, std::milli>(t1 - t0).count() / n;
  const double ref_ms = std::chrono::duration<double, std::milli>(t2 - t1).count() / n;
  std::printf("bench_slam_frame 320x240, %d landmarks in the state\n", e.filter().landmark_count());
  std::printf("  full step (threshold+Hough+refine+convert+associate+update): %.3f ms/frame, %.2f lines/frame\n",
              ours_ms, lines / n);
  std::printf("  OpenCV cv::threshold + cv::HoughLines only:                  %.3f ms/frame, %.2f lines/frame\n",
              ref_ms, static_cast<double>(cv_count) / n);
  std::printf("  ratio full step / OpenCV detection: %.2f (thesis: 300 ms per 160x120 frame)\n", ours_ms / ref_ms);
  return 0;
}
