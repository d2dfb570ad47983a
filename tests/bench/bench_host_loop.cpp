// bench_host_loop: the host loop's cycle execution time at three camera
// resolutions: percentiles of the full loop's cycle execution time at
// 160x120, 320x240 and 640x480.
//
// Part 1, the full loop: for each resolution both cameras of the bundled
// straight5m scenario are set to it (scenario.camera_floor and
// world.camera_marker; the host configuration follows through
// sim::mission_host_config, which also scales the Hough vote threshold with
// loop::default_hough_votes), the mission is cut to one straight leg of
// --mission-m metres, and sim::run_mission runs the real host loop against
// the world simulator in lock-step with one seed. Its wall-clock execution
// time per cycle (record.summary.loop.exec_*) is printed with the mission's
// outcome, and each resolution's p99 as a ratio to the 160x120 p99. Most
// cycles carry no camera frame (frames every 100 ms, cycles every 20 ms):
// p50 is a frame-less cycle, p99 and above are the frame cycles.
//
// Part 2, the cost split: at each resolution, on frames rendered by the world
// at the start pose (the humanoid 1.2 m ahead, the head at pan 0):
//   floor step  = loop::FloorObserver::observe (threshold, Hough, refinement,
//                 conversion, EKF-SLAM updates), and our vision::HoughDetector
//                 alone, against the reference cv::HoughLines on the same
//                 binary image (same rho 1 px, theta 1°, vote threshold) in
//                 this process: ratios printed;
//   marker step = vision::RhombusDetector::detect + pose::solve_humanoid_pose.
// Times per call: wall clock (steady_clock: p50 / p99 / mean) and the thread's CPU
// time (p50 / mean; steadier on a shared machine; includes ~1 us of clock_gettime).
//
// Options (--help): --seed N (default 1), --mission-m D (default 1.0),
// --quick (a 0.3 m mission unless --mission-m is given, fewer step
// repetitions), --resolution WxH (only those), --camera both|floor|marker
// (only that camera takes the resolution), --progress. The mission's timeout
// is cut to 60 s + 30 s per metre (simulated), so a stuck run ends.
//
// Not a test: it prints figures (tools/bench runs it); it fails (exit 1) only
// when it cannot start (bad option, missing scenario or configuration).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/estimation/ekf_slam.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/loop/host_config.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/pose/humanoid_pose.hpp"
#include "coopnav/sim/mission_config.hpp"
#include "coopnav/sim/mission_run.hpp"
#include "coopnav/sim/world.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/hough.hpp"
#include "coopnav/vision/rhombus_detector.hpp"
#include "coopnav/vision/threshold.hpp"
#include "coopnav/vision/undistort_map.hpp"

namespace {

using namespace coopnav;
using Clock = std::chrono::steady_clock;

struct Resolution {
  int width_px, height_px;
};
constexpr Resolution kResolutions[] = {{160, 120}, {320, 240}, {640, 480}, {1280, 720}};
// The bench's mission timeout: the humanoid walks 0.08 m/s (straight5m), so a
// 1 m leg takes ~25 s with the start-up; a run that has not ended by then failed.
constexpr double kTimeoutBaseS = 60.0;
constexpr double kTimeoutPerMetreS = 30.0;

struct Options {
  std::uint32_t seed = 1;
  double mission_m = 1.0;
  bool mission_given = false;
  bool quick = false;
  bool progress = false;
  bool vary_floor = true, vary_marker = true;  // --camera: which cameras take the resolution
  std::string scenario = "straight5m";         // --scenario: a bundled straight mission (e.g. straight5m-lens)
  std::vector<Resolution> resolutions{std::begin(kResolutions), std::end(kResolutions)};
};

void usage(std::FILE* out) {
  std::fprintf(out,
               "usage: bench_host_loop [--seed N] [--mission-m D] [--quick] [--resolution WxH]... [--progress]\n"
               "                       [--camera both|floor|marker] [--scenario NAME]\n"
               "  The full host loop (run_mission, lock-step) on the straight5m scenario cut to one\n"
               "  straight leg of D metres (default 1.0), both cameras at 160x120, 320x240, 640x480 and\n"
               "  1280x720:\n"
               "  cycle execution time percentiles and the p99 ratio to 160x120; then the floor step\n"
               "  (FloorObserver vs cv::HoughLines) and the marker step (RhombusDetector + P4P) alone.\n"
               "  The mission times out after %.0f s + %.0f s per metre (simulated).\n"
               "  --seed N          world seed (default 1)\n"
               "  --quick           0.3 m mission unless --mission-m is given; fewer step repetitions\n"
               "  --resolution WxH  only this one (160x120, 320x240, 640x480 or 1280x720); repeatable\n"
               "  --scenario NAME   tools/scenarios/NAME.yaml instead of straight5m (e.g. straight5m-lens:\n"
               "                    part 2 then also times the undistortion against cv::remap)\n"
               "  --progress        the mission's progress once per simulated second, on stderr\n"
               "  --camera C        both (default), floor or marker: only that camera takes the resolution,\n"
               "                    the other keeps the scenario's (floor 160x120, marker 320x240)\n",
               kTimeoutBaseS, kTimeoutPerMetreS);
}

// Throws std::runtime_error on a bad argument (main prints it).
Options parse_options(int argc, char** argv) {
  Options o;
  bool resolutions_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage(stdout);
      std::exit(0);
    } else if (a == "--seed") {
      const std::string v = value();
      char* end = nullptr;
      const unsigned long s = std::strtoul(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || s > 0xFFFFFFFFUL)
        throw std::runtime_error("--seed: not a 32-bit unsigned integer: " + v);
      o.seed = static_cast<std::uint32_t>(s);
    } else if (a == "--mission-m") {
      const std::string v = value();
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(d > 0.0) || d > 5.0) {
        throw std::runtime_error("--mission-m: a length in metres in (0, 5] (the scenario's floor covers 5 m): " + v);
      }
      o.mission_m = d;
      o.mission_given = true;
    } else if (a == "--quick") {
      o.quick = true;
    } else if (a == "--camera") {
      const std::string v = value();
      if (v != "both" && v != "floor" && v != "marker")
        throw std::runtime_error("--camera: both, floor or marker: " + v);
      o.vary_floor = v != "marker";
      o.vary_marker = v != "floor";
    } else if (a == "--scenario") {
      o.scenario = value();
    } else if (a == "--progress") {
      o.progress = true;
    } else if (a == "--resolution") {
      const std::string v = value();
      bool known = false;
      for (const Resolution r : kResolutions) {
        if (v == std::to_string(r.width_px) + "x" + std::to_string(r.height_px)) {
          if (!resolutions_given) o.resolutions.clear();
          resolutions_given = known = true;
          o.resolutions.push_back(r);
        }
      }
      if (!known) throw std::runtime_error("--resolution: one of 160x120, 320x240, 640x480, 1280x720: " + v);
    } else {
      throw std::runtime_error("unknown option " + a + " (see --help)");
    }
  }
  if (o.quick && !o.mission_given) o.mission_m = 0.3;
  return o;
}

// The scenario at one resolution (both cameras unless --camera), with the shortened mission.
sim::WorldScenario scenario_at(const sim::WorldScenario& base, Resolution r, const Options& o) {
  sim::WorldScenario ws = base;
  if (o.vary_floor) {
    ws.scenario.camera_floor.width_px = r.width_px;
    ws.scenario.camera_floor.height_px = r.height_px;
  }
  if (o.vary_marker) {
    ws.world.camera_marker.width_px = r.width_px;
    ws.world.camera_marker.height_px = r.height_px;
  }
  ws.world.mission.clear();
  ws.world.mission.push_back({navigation::MissionLeg::Kind::kStraight, o.mission_m});
  return ws;
}

// ---------------------------------------------------------------- part 1

struct LoopRow {
  Resolution r{};
  bool ran = false;
  std::string failure;  // start-up failure (exception text), empty if it ran
  telemetry::MissionSummary summary;
  std::uint64_t frames_rendered = 0;  // both cameras, up to the last cycle's turn
  double wall_s = 0.0;
};

LoopRow run_full_loop(const sim::WorldScenario& base, const loop::HostConfig& config, Resolution r, const Options& o) {
  LoopRow row;
  row.r = r;
  const sim::WorldScenario ws = scenario_at(base, r, o);
  sim::MissionRunOptions mo;
  mo.scenario_name = o.scenario + " cut to " + std::to_string(o.mission_m) + " m";
  mo.seed = o.seed;
  mo.record_every_cycles = 10;
  mo.on_cycle = [&row](sim::SimWorld& world, double) { row.frames_rendered = world.frames_rendered(); };
  if (o.progress) {
    mo.progress = [r](const sim::MissionProgress& p) {
      std::fprintf(stderr, "  %dx%d t %6.1f s  progress %.2f / %.2f m  %s\n", r.width_px, r.height_px, p.sim_time_s,
                   p.path_progress_m, p.path_length_m, p.phase);
    };
  }
  const auto t0 = Clock::now();
  try {
    const telemetry::MissionRecord record = sim::run_mission(ws, config, mo);
    row.summary = record.summary;
    row.ran = true;
  } catch (const std::exception& e) {
    row.failure = e.what();
  }
  row.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return row;
}

void print_loop_table(const std::vector<LoopRow>& rows, const loop::HostConfig& config, const Options& o) {
  const double frame_period_s = static_cast<double>(config.camera_floor.frame_period_ns) * 1e-9;
  std::printf("\nbench_host_loop part 1: full host loop, lock-step, %s, seed %u, one straight leg of %.2f m, %s\n",
              o.scenario.c_str(), o.seed, o.mission_m,
              o.vary_floor && o.vary_marker ? "both cameras at the resolution"
              : o.vary_floor                ? "floor camera at the resolution, marker camera 320x240"
                                            : "marker camera at the resolution, floor camera 160x120");
  std::printf(
      "(cycle period %.0f ms; floor and marker frames every %.0f / %.0f ms; mission timeout %.0f s simulated;\n"
      " exec = wall-clock time of HostLoop::cycle; frames = rendered per camera up to the last cycle's turn;\n"
      " >20ms = cycles whose wall-clock execution exceeded the period)\n",
      static_cast<double>(config.loop.period_ns) * 1e-6, frame_period_s * 1e3,
      static_cast<double>(config.camera_marker.frame_period_ns) * 1e-6,
      static_cast<double>(config.mission.timeout_ns) * 1e-9);
  std::printf("%-9s %7s %7s %9s %9s %9s %9s %9s %8s %6s %7s %s\n", "camera", "cycles", "frames", "p50 us", "p99 us",
              "p99.9 us", "max us", "mean us", "p99/160", ">20ms", "wall s", "mission");
  double p99_160 = 0.0;
  for (const LoopRow& row : rows) {
    char res[16];
    std::snprintf(res, sizeof res, "%dx%d", row.r.width_px, row.r.height_px);
    if (!row.ran) {
      std::printf("%-9s did not run: %s\n", res, row.failure.c_str());
      continue;
    }
    const telemetry::LoopTiming& t = row.summary.loop;
    if (row.r.width_px == 160) p99_160 = t.exec_p99_us;
    const std::string outcome =
        row.summary.mission_completed
            ? "completed (" + std::to_string(row.summary.duration_s).substr(0, 5) + " s simulated, final error " +
                  std::to_string(row.summary.humanoid_final_position_error_m).substr(0, 5) + " m, map rho error max " +
                  std::to_string(row.summary.max_rho_error_m).substr(0, 6) + " m, " +
                  std::to_string(row.summary.landmarks) + " landmarks)"
            : "NOT completed: " + row.summary.abort_reason + " after " +
                  std::to_string(row.summary.duration_s).substr(0, 5) + " s simulated";
    char ratio[16] = "-";
    if (p99_160 > 0.0) std::snprintf(ratio, sizeof ratio, "%.2f", t.exec_p99_us / p99_160);
    std::printf("%-9s %7llu %7llu %9.0f %9.0f %9.0f %9.0f %9.1f %8s %6llu %7.1f %s\n", res,
                static_cast<unsigned long long>(t.cycles), static_cast<unsigned long long>(row.frames_rendered / 2),
                t.exec_p50_us, t.exec_p99_us, t.exec_p999_us, t.exec_max_us, t.exec_mean_us, ratio,
                static_cast<unsigned long long>(t.wall_cycles_over_period), row.wall_s, outcome.c_str());
  }
}

// ---------------------------------------------------------------- part 2

struct Percentiles {
  double p50_us = 0.0, p99_us = 0.0, mean_us = 0.0;
};

Percentiles summarise(std::vector<double> us) {
  Percentiles t;
  if (us.empty()) return t;
  std::sort(us.begin(), us.end());
  auto at = [&](double q) {
    return us[std::min(us.size() - 1, static_cast<std::size_t>(q * static_cast<double>(us.size())))];
  };
  t.p50_us = at(0.50);
  t.p99_us = at(0.99);
  double sum = 0.0;
  for (const double v : us) sum += v;
  t.mean_us = sum / static_cast<double>(us.size());
  return t;
}

// Per call: wall clock, and this thread's CPU time (CLOCK_THREAD_CPUTIME_ID:
// not counting the time other processes hold the core, the steadier figure on
// a shared machine).
struct Timing {
  Percentiles wall, cpu;
};

double thread_cpu_us() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e6 + static_cast<double>(ts.tv_nsec) * 1e-3;
}

// Calls f(i) once per frame i for `repeats` passes.
template <typename F>
Timing time_calls(std::size_t frames, int repeats, F&& f) {
  std::vector<double> wall_us, cpu_us;
  wall_us.reserve(frames * static_cast<std::size_t>(repeats));
  cpu_us.reserve(frames * static_cast<std::size_t>(repeats));
  for (int k = 0; k < repeats; ++k) {
    for (std::size_t i = 0; i < frames; ++i) {
      const double c0 = thread_cpu_us();
      const auto t0 = Clock::now();
      f(i);
      const auto t1 = Clock::now();
      cpu_us.push_back(thread_cpu_us() - c0);
      wall_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  return {summarise(std::move(wall_us)), summarise(std::move(cpu_us))};
}

void print_timing(const char* what, const Timing& t, const std::string& note) {
  std::printf("  %-36s wall p50 %8.1f p99 %8.1f mean %8.1f | CPU p50 %8.1f mean %8.1f us  %s\n", what, t.wall.p50_us,
              t.wall.p99_us, t.wall.mean_us, t.cpu.p50_us, t.cpu.mean_us, note.c_str());
}

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// The floor camera's lens: the two ways of removing the distortion, each
// against its OpenCV reference in this process.
//  (a) the frame: vision::UndistortMap::apply (what FloorObserver does) vs
//      cv::remap with cv::initUndistortRectifyMap's CV_16SC2 maps (both built
//      once, outside the timing); max / mean gray difference printed;
//  (b) the points: the set pixels of the distorted binary frame (what a fit on
//      undistorted edge points would take) through coopnav::unproject, the
//      loop's point undistortion, vs cv::undistortPoints on the same points.
void time_undistortion(const loop::FloorObserverConfig& fc, const std::vector<cv::Mat>& frames,
                       const std::vector<cv::Mat>& distorted_binary, std::size_t n_frames, int repeats) {
  CameraIntrinsics k = fc.lens;
  k.width_px = fc.width_px;
  k.height_px = fc.height_px;
  const vision::UndistortMap map(k, 255);
  cv::Mat ours(fc.height_px, fc.width_px, CV_8UC1), ref(fc.height_px, fc.width_px, CV_8UC1);
  const Timing t_ours = time_calls(n_frames, repeats, [&](std::size_t i) { map.apply(frames[i], ours); });
  const cv::Matx33d K(k.fx, k.skew, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0);
  const std::vector<double> D{k.k1, k.k2, k.p1, k.p2, k.k3};
  cv::Mat map1, map2;
  cv::initUndistortRectifyMap(K, D, cv::Mat(), K, cv::Size(fc.width_px, fc.height_px), CV_16SC2, map1, map2);
  const Timing t_ref = time_calls(n_frames, repeats, [&](std::size_t i) {
    cv::remap(frames[i], ref, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(255));
  });
  map.apply(frames[0], ours);
  cv::remap(frames[0], ref, map1, map2, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::Mat diff;
  cv::absdiff(ours, ref, diff);
  double max_diff = 0.0;
  cv::minMaxLoc(diff, nullptr, &max_diff);
  std::printf("  lens k1 %.3f k2 %.3f p1 %.4f p2 %.4f k3 %.3f: undistortion of the floor frame\n", k.k1, k.k2, k.p1,
              k.p2, k.k3);
  print_timing("  (a) our UndistortMap::apply", t_ours,
               format("vs cv::remap: max diff %.0f, mean %.4f gray", max_diff, cv::mean(diff)[0]));
  print_timing("      reference cv::remap (16SC2)", t_ref, "");
  std::printf("         ratio ours / cv::remap (CPU p50, CPU mean): %.2f, %.2f\n", t_ours.cpu.p50_us / t_ref.cpu.p50_us,
              t_ours.cpu.mean_us / t_ref.cpu.mean_us);
  std::vector<std::vector<cv::Point2f>> points(n_frames);
  for (std::size_t i = 0; i < n_frames; ++i) {
    cv::Mat nz;
    cv::findNonZero(distorted_binary[i], nz);
    for (int j = 0; j < nz.rows; ++j) points[i].emplace_back(nz.at<cv::Point>(j));
  }
  std::vector<Eigen::Vector2d> out(points[0].size() * 4 + 16);
  const Timing p_ours = time_calls(n_frames, repeats, [&](std::size_t i) {
    for (std::size_t j = 0; j < points[i].size() && j < out.size(); ++j) {
      out[j] = unproject(k, {static_cast<double>(points[i][j].x), static_cast<double>(points[i][j].y)}).head<2>();
    }
  });
  std::vector<cv::Point2f> cv_out;
  cv_out.reserve(out.size());
  const Timing p_ref = time_calls(n_frames, repeats, [&](std::size_t i) {
    if (!points[i].empty()) cv::undistortPoints(points[i], cv_out, K, D);
  });
  std::printf("  (b) point undistortion of the set pixels of the distorted binary frame (%.0f points/frame)\n",
              static_cast<double>(points[0].size()));
  print_timing("      our coopnav::unproject per point", p_ours, "");
  print_timing("      reference cv::undistortPoints", p_ref, "");
  std::printf("         ratio ours / cv::undistortPoints (CPU p50, CPU mean): %.2f, %.2f\n",
              p_ours.cpu.p50_us / p_ref.cpu.p50_us, p_ours.cpu.mean_us / p_ref.cpu.mean_us);
}

void run_steps(const sim::WorldScenario& base, const loop::HostConfig& base_config, Resolution r, const Options& o) {
  const sim::WorldScenario ws = scenario_at(base, r, o);
  const loop::HostConfig config = sim::mission_host_config(ws, base_config, 0);
  sim::SimWorldOptions wo;
  wo.irtrans = false;
  sim::SimWorld world(ws, o.seed, wo);
  const std::size_t kFrames = o.quick ? 4 : 10;
  const int repeats = o.quick ? 3 : 10;

  std::vector<cv::Mat> floor_frames(kFrames), marker_frames(kFrames);
  for (std::size_t i = 0; i < kFrames; ++i) {  // same pose, new pixel noise each frame
    world.render_floor(floor_frames[i]);
    world.render_marker(marker_frames[i]);
  }

  // Floor step: the loop's observer into the loop's filter.
  const loop::FloorObserverConfig fc = loop::floor_observer_config(config);
  loop::FloorObserver observer(fc);
  auto filter = std::make_unique<estimation::EkfSlam>(loop::ekf_slam_config(config));
  long lines_used = 0;
  const Timing observe = time_calls(
      kFrames, repeats, [&](std::size_t i) { lines_used += observer.observe(floor_frames[i], *filter).lines_used; });
  // The same binary images for our Hough alone and the reference.
  std::vector<cv::Mat> binary(kFrames);
  vision::ThresholdConfig tc;
  tc.threshold = fc.threshold;
  tc.polarity = vision::Polarity::kDarkIsSet;
  for (std::size_t i = 0; i < kFrames; ++i) {
    binary[i].create(fc.height_px, fc.width_px, CV_8UC1);
    if (vision::binarize(floor_frames[i], tc, binary[i]) != vision::ThresholdStatus::kOk) {
      throw std::runtime_error("binarize failed on a rendered floor frame");
    }
  }
  const vision::HoughConfig hc = loop::floor_hough_config(fc);  // as FloorObserver configures it
  vision::HoughDetector hough(hc);
  vision::HoughLines ours{};
  long our_lines = 0;
  const Timing our_hough = time_calls(kFrames, repeats, [&](std::size_t i) {
    if (hough.detect(binary[i], ours) == vision::HoughStatus::kOk) our_lines += static_cast<long>(ours.lines.size());
  });
  // Diagnostic: the same detector without its contrast test (lines only, not timed).
  vision::HoughConfig hc_no_contrast = hc;
  hc_no_contrast.min_contrast = 0.0;
  vision::HoughDetector hough_no_contrast(hc_no_contrast);
  long no_contrast_lines = 0;
  for (std::size_t i = 0; i < kFrames; ++i) {
    if (hough_no_contrast.detect(binary[i], ours) == vision::HoughStatus::kOk) {
      no_contrast_lines += static_cast<long>(ours.lines.size());
    }
  }
  std::vector<cv::Vec2f> cv_lines;
  cv_lines.reserve(4096);
  long ref_lines = 0;
  const Timing reference = time_calls(kFrames, repeats, [&](std::size_t i) {
    cv::HoughLines(binary[i], cv_lines, 1.0, kPi / 180.0, fc.hough_votes);
    ref_lines += static_cast<long>(cv_lines.size());
  });

  // Marker step: detector + P4P with the world's head angles and the robot's start pose.
  vision::RhombusDetector detector;
  const pose::HumanoidPoseSetup ps = loop::humanoid_pose_setup(config);
  const coopnav::Pose2D robot = config.robot.start;
  long found = 0, poses = 0;
  double yaw_err_sum_sq = 0.0;
  const double true_yaw = world.T_world_humanoid().yaw_rad;
  const Timing marker = time_calls(kFrames, repeats, [&](std::size_t i) {
    vision::RhombusDetection d;
    if (detector.detect(marker_frames[i], d) != vision::RhombusStatus::kFound) return;
    ++found;
    pose::HumanoidPoseEstimate est;
    if (pose::solve_humanoid_pose(ps, d.vertices_px, robot, world.pan_rad(), world.tilt_rad(), est) ==
        pose::HumanoidPoseStatus::kOk) {
      ++poses;
      const double e = wrap_angle(est.world_humanoid.yaw_rad - true_yaw);
      yaw_err_sum_sq += e * e;
    }
  });

  const double n = static_cast<double>(kFrames) * repeats;
  std::printf("floor camera %dx%d (Hough votes %d), marker camera %dx%d; %zu frames x %d passes\n", fc.width_px,
              fc.height_px, fc.hough_votes, config.camera_marker.intrinsics.width_px,
              config.camera_marker.intrinsics.height_px, kFrames, repeats);
  print_timing(
      "floor: FloorObserver::observe", observe,
      format("%.1f lines used/frame, %.0f landmarks", static_cast<double>(lines_used) / n, filter->landmark_count()));
  print_timing("       our HoughDetector::detect", our_hough,
               format("%.1f lines/frame", static_cast<double>(our_lines) / n));
  print_timing("       reference cv::HoughLines", reference,
               format("%.1f lines/frame (no NMS: a thick joint gives several)", static_cast<double>(ref_lines) / n));
  std::printf("         ratio to cv::HoughLines (CPU p50, CPU mean): observe %.2f, %.2f; our Hough %.2f, %.2f\n",
              observe.cpu.p50_us / reference.cpu.p50_us, observe.cpu.mean_us / reference.cpu.mean_us,
              our_hough.cpu.p50_us / reference.cpu.p50_us, our_hough.cpu.mean_us / reference.cpu.mean_us);
  std::printf("         (diagnostic: our Hough with min_contrast 0 finds %.1f lines/frame; contrast offset %d bins)\n",
              static_cast<double>(no_contrast_lines) / static_cast<double>(kFrames), hc.contrast_offset_rho_bins);
  print_timing("marker: detect + solve_humanoid_pose", marker,
               format("found %.0f%%, pose %.0f%%", 100.0 * static_cast<double>(found) / n,
                      100.0 * static_cast<double>(poses) / n) +
                   format(", yaw rms %.2f deg",
                          poses > 0 ? rad_to_deg(std::sqrt(yaw_err_sum_sq / static_cast<double>(poses))) : 0.0));
  if (vision::has_lens_distortion(fc.lens)) time_undistortion(fc, floor_frames, binary, kFrames, repeats);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    const sim::WorldScenario base =
        sim::load_world_scenario(std::string(COOPNAV_SCENARIO_DIR) + "/" + o.scenario + ".yaml");
    loop::HostConfig config = loop::load_host_config(std::string(COOPNAV_CONFIG_DIR) + "/sim.yaml");
    config.mission.timeout_ns = static_cast<std::int64_t>((kTimeoutBaseS + kTimeoutPerMetreS * o.mission_m) * 1e9);

    std::vector<LoopRow> rows;
    for (const Resolution r : o.resolutions) {
      std::fprintf(stderr, "bench_host_loop: full loop at %dx%d ...\n", r.width_px, r.height_px);
      rows.push_back(run_full_loop(base, config, r, o));
    }
    print_loop_table(rows, config, o);

    std::printf(
        "\nbench_host_loop part 2: the two frame steps alone (wall clock and thread CPU time per call), world frames "
        "at the start pose\n");
    for (const Resolution r : o.resolutions) run_steps(base, config, r, o);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_host_loop: %s\n", e.what());
    return 1;
  }
}
