// coopnav run --config FILE [--out DIR] — the main job on real hardware: the
// host loop (host/loop HostLoop) on a real-time thread against the wheel and
// pan-tilt boards on SocketCAN, the two V4L2 cameras (host/camera capture
// threads) and the IRTrans server (ir::IrLink), until the mission completes,
// aborts, or the operator stops it (SIGINT/SIGTERM). docs/run.md.
//
// Start-up (each failure is one line on stderr, exit status 2): first the
// configuration file (load_host_config) and the hardware keys
// (require_hardware_keys), then the output folder; these stop at the first
// error. Then every device is tried — camera_floor.device,
// camera_marker.device, the CAN interface, the IRTrans server — and every
// failure is printed (one line each) before exiting: the operator sees all
// that is missing at once, and each check is reachable on a machine without
// the hardware (tests/host/app/test_cmd_run.cpp). Last the loop's
// construction (HostLoop validates the mission and the floor camera).
//
// The loop is assembled and run by runner::MissionRunner, as in `coopnav sim`;
// this command passes it the robot's adapters (SocketCAN, the two capture
// threads' frame exchanges, the IRTrans client) and RobotEnvironment.
//
// Threads: the loop thread (rt set-up, PeriodicLoop on CLOCK_MONOTONIC), one
// capture thread per camera, the IR thread, and this (main) thread, which
// waits for signals, drains the telemetry ring into trajectory.csv and prints
// progress once a second. SIGINT/SIGTERM are blocked in every thread and
// taken by sigtimedwait() here, then passed on as HostLoop::request_stop().
#include <pthread.h>
#include <signal.h>
#include <sys/signalfd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "command.hpp"
#include "coopnav/camera/capture_thread.hpp"
#include "coopnav/camera/v4l2_source.hpp"
#include "coopnav/can/socketcan_open.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/common/file_replace.hpp"
#include "coopnav/common/monotonic.hpp"
#include "coopnav/ir/ir_link.hpp"
#include "coopnav/live/live_server.hpp"
#include "coopnav/live/mission_feed.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/navigation/mission_sequencer.hpp"
#include "coopnav/rt/frame_exchange.hpp"
#include "coopnav/runner/mission_runner.hpp"
#include "coopnav/runner/run_summary.hpp"
#include "coopnav/runner/trajectory_file.hpp"
#include "recording.hpp"

namespace {

using coopnav::app::UsageError;

namespace loop = coopnav::loop;
namespace camera = coopnav::camera;
namespace rt = coopnav::rt;

constexpr int kExitCompleted = 0;
constexpr int kExitAborted = 1;
constexpr int kExitStartup = 2;
constexpr long kSignalPollNs = 50'000'000;  // how often the main thread looks for signals and drains telemetry
constexpr std::int64_t kProgressEveryNs = 1'000'000'000;

constexpr const char* kHelp =
    "usage: coopnav run --config FILE [--out DIR] [--record FILE.mcap] [--foxglove [ADDR:]PORT] [--quiet]\n"
    "\n"
    "Runs the mission of the configuration on the real robot: the host loop on a real-time\n"
    "thread (the file's loop.rt settings; refused steps are printed, not fatal) against the\n"
    "wheel and pan-tilt boards on SocketCAN (can.interface), the floor and marker cameras\n"
    "(camera_floor.device, camera_marker.device, V4L2 at the configured width_px x height_px)\n"
    "and the IRTrans server (ir.host, ir.port), until the mission completes, aborts, or\n"
    "SIGINT/SIGTERM (Ctrl-C) stops it: the robot is commanded to stand, the humanoid `stop`.\n"
    "\n"
    "  --config FILE  host configuration (an example: config/robot.yaml; every key: docs/config.md)\n"
    "  --out DIR      output folder (created): trajectory.csv (one row per cycle: the loop's\n"
    "                 estimates and commands) and summary.json (outcome, loop timing, counters);\n"
    "                 without --out nothing is written\n"
    "  --record FILE  also record the run to FILE in MCAP (Foxglove, `mcap`): /robot/pose,\n"
    "                 /humanoid/pose, /tf, /state, /log, /map, /loop/timing, the camera images\n"
    "                 (JPEG, 10 Hz), on a thread of its own (docs/telemetry.md)\n"
    "  --foxglove [ADDR:]PORT  serve the live view on PORT (127.0.0.1 unless ADDR is given): the\n"
    "                 Foxglove WebSocket protocol and the operator page at http://ADDR:PORT/\n"
    "                 (STOP there stops as SIGINT does); docs/live.md. A port in use: exit 2\n"
    "  --quiet        no progress line\n"
    "\n"
    "Start-up checks, each failure one line: the file and its keys, then the output folder (these\n"
    "stop at the first error); then camera_floor.device, camera_marker.device, the CAN\n"
    "interface and the IRTrans server are all tried and every one that fails is printed.\n"
    "At the end the loop's timing is printed: wake-up latency and execution time (min, mean,\n"
    "p99, p99.9, max) and overruns.\n"
    "\n"
    "Exit status: 0 mission completed, 1 mission aborted (the reason is printed; also after\n"
    "SIGINT/SIGTERM), 2 bad usage or start-up error.\n";

struct Options {
  std::string config_path;
  std::string out_dir;
  std::string record_path;
  std::optional<coopnav::live::ListenAddress> foxglove;
  bool quiet = false;
};

Options parse_options(int argc, char** argv, bool& help) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(std::string(a) + " needs a value (see 'coopnav run --help')");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      help = true;
      return o;
    } else if (a == "--config") {
      o.config_path = value();
    } else if (a == "--out") {
      o.out_dir = value();
    } else if (a == "--record") {
      o.record_path = value();
    } else if (a == "--foxglove") {
      try {
        o.foxglove = coopnav::live::parse_listen_address(value());
      } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
      }
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      throw UsageError("unexpected argument '" + std::string(a) + "' (see 'coopnav run --help')");
    }
  }
  if (o.config_path.empty()) throw UsageError("--config FILE is required (see 'coopnav run --help')");
  return o;
}

// Beside the loop on the robot: the boards and the capture threads run by
// themselves; this thread takes SIGINT/SIGTERM (blocked everywhere, taken by
// sigtimedwait) and prints progress once a second.
class RobotEnvironment final : public coopnav::runner::Environment {
 public:
  RobotEnvironment(const sigset_t& signals, std::atomic<bool>& stop, const coopnav::runner::MissionRunner& mission,
                   const camera::CaptureThread& floor, const camera::CaptureThread& marker, bool quiet)
      : signals_(signals), stop_(stop), mission_(mission), floor_(floor), marker_(marker), quiet_(quiet) {}

  void keep_pace(std::int64_t elapsed_ns) override {
    const timespec poll_timeout{0, kSignalPollNs};
    const int sig = sigtimedwait(&signals_, nullptr, &poll_timeout);
    if (sig == SIGINT || sig == SIGTERM) {
      if (!stop_.load(std::memory_order_relaxed)) {
        std::fprintf(stderr, "\ncoopnav run: %s: stopping (robot stands, humanoid `stop`)\n", strsignal(sig));
      }
      stop_.store(true, std::memory_order_relaxed);
    }
    const loop::CycleSnapshot& last = mission_.last_snapshot();
    if (quiet_ || last.cycle == 0 || elapsed_ns < next_progress_ns_) return;
    next_progress_ns_ = elapsed_ns + kProgressEveryNs;
    const camera::CaptureStats fs = floor_.stats(), ms = marker_.stats();
    std::fprintf(stderr,
                 "\r  t = %6.1f s  robot (%6.2f, %6.2f, %6.1f deg)  %s  landmarks %d  frames %llu/%llu  IR %s        ",
                 static_cast<double>(elapsed_ns) * 1e-9, last.robot.x_m, last.robot.y_m,
                 coopnav::rad_to_deg(last.robot.yaw_rad), coopnav::navigation::phase_name(last.phase), last.landmarks,
                 static_cast<unsigned long long>(fs.frames_published),
                 static_cast<unsigned long long>(ms.frames_published), last.ir_connected ? "up" : "DOWN");
    std::fflush(stderr);
  }

 private:
  const sigset_t& signals_;
  std::atomic<bool>& stop_;
  const coopnav::runner::MissionRunner& mission_;
  const camera::CaptureThread& floor_;
  const camera::CaptureThread& marker_;
  bool quiet_;
  std::int64_t next_progress_ns_ = kProgressEveryNs;
};

int run(int argc, char** argv) {
  bool help = false;
  const Options o = parse_options(argc, argv, help);
  if (help) {
    std::fputs(kHelp, stdout);
    return kExitCompleted;
  }

  // Signals: blocked here before any thread starts, so every thread inherits
  // the mask and only sigtimedwait() below takes them.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  if (const int e = pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr); e != 0) {
    throw std::runtime_error(std::string("cannot block SIGINT/SIGTERM: ") + std::strerror(e));
  }

  // 1. Configuration.
  const loop::HostConfig config = loop::load_host_config(o.config_path);
  loop::require_hardware_keys(config, o.config_path);

  // 2. Output folder (the files are opened once the devices are up).
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) throw std::runtime_error("--out '" + o.out_dir + "': cannot create the folder: " + ec.message());
  }

  // 3.-5. The devices: every one is tried, each failure is one line, so the
  // operator sees everything that is missing at once.
  const coopnav::CameraIntrinsics& kf = config.camera_floor.intrinsics;
  const coopnav::CameraIntrinsics& km = config.camera_marker.intrinsics;
  std::vector<std::string> errors;
  auto attempt = [&errors](auto&& step) {
    try {
      step();
    } catch (const std::exception& e) {
      errors.emplace_back(e.what());
    }
  };
  std::unique_ptr<camera::V4l2Source> floor_camera, marker_camera;
  attempt([&] {
    floor_camera = std::make_unique<camera::V4l2Source>(
        camera::V4l2Spec{"camera_floor.device", config.camera_floor.device, kf.width_px, kf.height_px});
  });
  attempt([&] {
    marker_camera = std::make_unique<camera::V4l2Source>(
        camera::V4l2Spec{"camera_marker.device", config.camera_marker.device, km.width_px, km.height_px});
  });
  std::unique_ptr<coopnav::can::SocketCanPort> can_port;
  attempt([&] { can_port = coopnav::can::open_socketcan(config.can.interface); });
  // The IRTrans server: start() connects and has the first `stop` acknowledged.
  coopnav::ir::IrLinkConfig ir_config;
  ir_config.host = config.ir.host;
  ir_config.port = config.ir.port;
  ir_config.repeat_period_ns = config.ir.repeat_period_ns;
  coopnav::ir::IrLink ir_link(ir_config);
  // A Ctrl-C while waiting for the server ends that wait at once: the blocked
  // signals make this signalfd readable (it does not take them).
  coopnav::ir::Fd stop_signal_fd(::signalfd(-1, &stop_signals, SFD_CLOEXEC | SFD_NONBLOCK));
  attempt([&] { ir_link.start(stop_signal_fd.get()); });
  // A Ctrl-C while the devices were being opened (the signals are blocked,
  // so it is pending): do not start.
  sigset_t pending;
  sigemptyset(&pending);
  if (sigpending(&pending) == 0 && (sigismember(&pending, SIGINT) == 1 || sigismember(&pending, SIGTERM) == 1)) {
    errors.emplace_back("interrupted (SIGINT/SIGTERM) during start-up: not started");
  }
  if (!errors.empty()) {
    ir_link.stop();
    for (const std::string& e : errors) std::fprintf(stderr, "coopnav run: error: %s\n", e.c_str());
    return kExitStartup;
  }
  std::unique_ptr<coopnav::runner::TrajectoryFile> trajectory;
  if (!o.out_dir.empty()) {
    trajectory = std::make_unique<coopnav::runner::TrajectoryFile>(o.out_dir + "/trajectory.csv", false);
  }

  // 6. The loop and its frame exchanges (everything allocated here).
  rt::FrameExchange floor_frames(kf.height_px, kf.width_px, CV_8UC1);
  rt::FrameExchange marker_frames(km.height_px, km.width_px, CV_8UC3);
  coopnav::runner::MissionRunner mission(config, {*can_port, floor_frames, marker_frames, ir_link});

  camera::CaptureThread floor_capture(*floor_camera, camera::PixelFormat::kGray, floor_frames);
  camera::CaptureThread marker_capture(*marker_camera, camera::PixelFormat::kBgr, marker_frames);

  std::printf(
      "coopnav run %s: CAN %s, floor camera %s %dx%d, marker camera %s %dx%d, IRTrans %s:%u, period %.1f ms%s%s\n",
      o.config_path.c_str(), config.can.interface.c_str(), config.camera_floor.device.c_str(), kf.width_px,
      kf.height_px, config.camera_marker.device.c_str(), km.width_px, km.height_px, config.ir.host.c_str(),
      static_cast<unsigned>(config.ir.port), static_cast<double>(config.loop.period_ns) * 1e-6,
      o.out_dir.empty() ? "" : " -> ", o.out_dir.c_str());
  std::fflush(stdout);

  // The recording and the live view (opened now: a file that cannot be
  // written or a port in use is a start-up error). The STOP of the operator
  // page sets the same flag as SIGINT.
  std::atomic<bool> stop{false};
  coopnav::app::LiveView view;
  if (!o.record_path.empty() || o.foxglove) {
    coopnav::live::FeedOptions fo;
    fo.record_path = o.record_path;
    fo.pan_tilt = config.camera_marker.pan_tilt;
    fo.period_ms = static_cast<double>(config.loop.period_ns) * 1e-6;
    fo.ideal_path = coopnav::live::ideal_path_of(config);
    fo.floor_width_px = kf.width_px;
    fo.floor_height_px = kf.height_px;
    fo.marker_width_px = km.width_px;
    fo.marker_height_px = km.height_px;
    fo.floor_detector = loop::floor_observer_config(config);
    view = coopnav::app::start_live_view(fo, o.foxglove, [&stop] {
      if (!stop.exchange(true, std::memory_order_relaxed))
        std::fprintf(stderr, "\ncoopnav run: STOP from the operator page: stopping (robot stands, humanoid `stop`)\n");
    });
    view.feed->log(coopnav::monotonic_ns(), coopnav::live::LogLevel::kInfo, "coopnav run " + o.config_path);
    floor_frames.set_tap(view.feed->floor_tap());
    marker_frames.set_tap(view.feed->marker_tap());
  }

  floor_capture.start();  // after set_tap()
  marker_capture.start();

  // 7. The loop (real time), this thread beside it until the mission ends.
  RobotEnvironment environment(stop_signals, stop, mission, floor_capture, marker_capture, o.quiet);
  coopnav::runner::RunOptions run_options;
  run_options.stop_requested = &stop;
  run_options.trajectory = trajectory.get();
  view.attach(run_options);
  const coopnav::runner::RunReport report = mission.run(environment, run_options);
  const std::int64_t end_ns = coopnav::monotonic_ns();
  floor_capture.stop();
  marker_capture.stop();
  if (!o.quiet) std::fputs("\n", stderr);

  // 8. Report.
  coopnav::runner::print_run_report(report, stdout);
  coopnav::runner::print_path_figures(report.path, "estimate", stdout);
  const camera::CaptureStats fs = floor_capture.stats(), ms = marker_capture.stats();
  std::printf("  cameras: floor %llu frames (%llu read failures, %llu bad frames), marker %llu frames (%llu, %llu)\n",
              static_cast<unsigned long long>(fs.frames_published), static_cast<unsigned long long>(fs.read_failures),
              static_cast<unsigned long long>(fs.convert_errors), static_cast<unsigned long long>(ms.frames_published),
              static_cast<unsigned long long>(ms.read_failures), static_cast<unsigned long long>(ms.convert_errors));
  std::string summary;  // recorded as /run/summary too (coopnav replay)
  if (trajectory) {
    trajectory->close();
    const std::string summary_path = o.out_dir + "/summary.json";
    summary = coopnav::runner::summary_json({"run",
                                             o.config_path,
                                             report,
                                             mission.host(),
                                             {fs, floor_frames.frames_overwritten()},
                                             {ms, marker_frames.frames_overwritten()},
                                             trajectory->rows()});
    coopnav::replace_file_contents(summary_path, summary);
    std::printf("wrote: %s %s\n", trajectory->path().c_str(), summary_path.c_str());
  }
  coopnav::app::finish_live_view(view, report, end_ns, summary);
  return report.outcome == loop::MissionOutcome::kCompleted ? kExitCompleted : kExitAborted;
}

int run_main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "coopnav run: %s\n", e.what());
    return kExitStartup;
  } catch (const std::exception& e) {
    // Start-up errors: the file, a key, the output folder, a camera, the CAN
    // interface, the IRTrans server; each message names the thing.
    std::fprintf(stderr, "coopnav run: error: %s\n", e.what());
    return kExitStartup;
  }
}

const coopnav::app::CommandRegistration kRegistration{
    {"run", "run the mission on the real robot (SocketCAN, two V4L2 cameras, IRTrans server)", &run_main}};

}  // namespace
