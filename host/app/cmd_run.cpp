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
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "command.hpp"
#include "coopnav/camera/capture_thread.hpp"
#include "coopnav/camera/v4l2_source.hpp"
#include "coopnav/can/socketcan_open.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/ir/ir_link.hpp"
#include "coopnav/loop/frame_exchange.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/loop/ir_channel.hpp"
#include "coopnav/rt/periodic_loop.hpp"
#include "coopnav/rt/rt_setup.hpp"
#include "coopnav/telemetry/csv_writer.hpp"
#include "coopnav/telemetry/json_writer.hpp"

namespace {

using coopnav::app::UsageError;

namespace loop = coopnav::loop;
namespace rt = coopnav::rt;
namespace camera = coopnav::camera;

constexpr int kExitCompleted = 0;
constexpr int kExitAborted = 1;
constexpr int kExitStartup = 2;
constexpr long kSignalPollNs = 50'000'000;  // how often the main thread drains telemetry
constexpr std::int64_t kProgressEveryNs = 1'000'000'000;

constexpr const char* kHelp =
    "usage: coopnav run --config FILE [--out DIR] [--quiet]\n"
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
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      throw UsageError("unexpected argument '" + std::string(a) + "' (see 'coopnav run --help')");
    }
  }
  if (o.config_path.empty()) throw UsageError("--config FILE is required (see 'coopnav run --help')");
  return o;
}

// trajectory.csv, streamed: one row per cycle snapshot.
class TrajectoryFile {
 public:
  explicit TrajectoryFile(const std::string& path) : path_(path), file_(std::fopen(path.c_str(), "w")) {
    if (file_ == nullptr) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    std::fputs(
        "t_s,cycle,robot_x_m,robot_y_m,robot_yaw_rad,humanoid_x_m,humanoid_y_m,humanoid_yaw_rad,humanoid_valid,"
        "marker_seen_recently,pan_rad,tilt_rad,humanoid_command,follower_mode,mission_phase,outcome,ir_connected,"
        "landmarks,floor_lines,left_cmd_rad_s,right_cmd_rad_s\n",
        file_);
  }
  ~TrajectoryFile() {
    if (file_ != nullptr) std::fclose(file_);
  }
  TrajectoryFile(const TrajectoryFile&) = delete;
  TrajectoryFile& operator=(const TrajectoryFile&) = delete;

  void add(const loop::CycleSnapshot& s) {
    std::fprintf(file_,
                 "%.9f,%llu,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%d,%.10g,%.10g,%d,%d,%d,%d,%d,%d,%d,%.10g,%.10g\n",
                 static_cast<double>(s.t_ns) * 1e-9, static_cast<unsigned long long>(s.cycle), s.robot.x_m, s.robot.y_m,
                 s.robot.yaw_rad, s.humanoid.x_m, s.humanoid.y_m, s.humanoid.yaw_rad, s.humanoid_valid ? 1 : 0,
                 s.marker_seen_recently ? 1 : 0, s.pan_rad, s.tilt_rad, static_cast<int>(s.command),
                 static_cast<int>(s.follower), static_cast<int>(s.phase), static_cast<int>(s.outcome),
                 s.ir_connected ? 1 : 0, s.landmarks, s.floor_lines, s.left_cmd_rad_s, s.right_cmd_rad_s);
    ++rows_;
  }
  // Throws when a write failed (disk full ...).
  void close() {
    const bool bad = std::ferror(file_) != 0;
    const bool close_failed = std::fclose(file_) != 0;
    file_ = nullptr;
    if (bad || close_failed) throw std::runtime_error("writing " + path_ + " failed");
  }
  std::uint64_t rows() const noexcept { return rows_; }

 private:
  std::string path_;
  std::FILE* file_;
  std::uint64_t rows_ = 0;
};

const char* outcome_name(loop::MissionOutcome o) noexcept {
  switch (o) {
    case loop::MissionOutcome::kRunning: return "running";
    case loop::MissionOutcome::kCompleted: return "completed";
    case loop::MissionOutcome::kAborted: return "aborted";
  }
  return "";
}

double us(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-3; }

void print_histogram(const char* name, const rt::LatencyHistogram& h) {
  std::printf("  %-10s min %8.1f  mean %8.1f  p99 %8.1f  p99.9 %8.1f  max %8.1f us\n", name, us(h.min_ns()),
              h.mean_ns() * 1e-3, us(h.percentile_ns(0.99)), us(h.percentile_ns(0.999)), us(h.max_ns()));
}

void write_histogram(coopnav::telemetry::JsonWriter& j, const char* name, const rt::LatencyHistogram& h) {
  j.key(name).begin_object();
  j.key("samples").value(static_cast<long long>(h.count()));
  j.key("min_us").value(us(h.min_ns()));
  j.key("mean_us").value(h.mean_ns() * 1e-3);
  j.key("p99_us").value(us(h.percentile_ns(0.99)));
  j.key("p999_us").value(us(h.percentile_ns(0.999)));
  j.key("max_us").value(us(h.max_ns()));
  j.end_object();
}

void write_camera(coopnav::telemetry::JsonWriter& j, const char* name, const camera::CaptureStats& s,
                  const loop::FrameExchange& x) {
  j.key(name).begin_object();
  j.key("frames_published").value(static_cast<long long>(s.frames_published));
  j.key("frames_overwritten").value(static_cast<long long>(x.frames_overwritten()));
  j.key("read_failures").value(static_cast<long long>(s.read_failures));
  j.key("convert_errors").value(static_cast<long long>(s.convert_errors));
  j.key("last_error").value(camera::to_string(s.last_error));
  j.end_object();
}

struct RunResult {
  loop::MissionOutcome outcome = loop::MissionOutcome::kRunning;
  loop::AbortReason abort = loop::AbortReason::kNone;
  double duration_s = 0.0;
  bool operator_stop_signal = false;
};

std::string summary_json(const Options& o, const loop::HostConfig& config, const loop::HostLoop& host,
                         const RunResult& r, const rt::LoopStats& stats, const rt::RtSetupReport& rt_report,
                         const camera::CaptureStats& floor_stats, const loop::FrameExchange& floor_x,
                         const camera::CaptureStats& marker_stats, const loop::FrameExchange& marker_x,
                         const coopnav::ir::IrLinkStatus& ir, std::uint64_t trajectory_rows) {
  coopnav::telemetry::JsonWriter j;
  j.begin_object();
  j.key("command").value("run");
  j.key("config").value(o.config_path);
  j.key("outcome").value(outcome_name(r.outcome));
  j.key("mission_completed").value(r.outcome == loop::MissionOutcome::kCompleted);
  j.key("abort_reason").value(r.outcome == loop::MissionOutcome::kAborted ? loop::to_string(r.abort) : "");
  j.key("duration_s").value(r.duration_s);
  const coopnav::Pose2D R = host.slam().pose();
  j.key("robot_final_estimate").begin_object();
  j.key("x_m").value(R.x_m).key("y_m").value(R.y_m).key("yaw_deg").value(coopnav::rad_to_deg(R.yaw_rad));
  j.end_object();
  j.key("landmarks").value(host.slam().landmark_count());
  j.key("loop").begin_object();
  j.key("period_ms").value(static_cast<double>(config.loop.period_ns) * 1e-6);
  j.key("cycles").value(static_cast<long long>(stats.cycles));
  j.key("overruns").value(static_cast<long long>(stats.overruns));
  j.key("missed_cycles").value(static_cast<long long>(stats.missed_cycles));
  write_histogram(j, "wakeup_latency", stats.wakeup_latency);
  write_histogram(j, "execution", stats.execution);
  j.key("rt").begin_object();
  j.key("sched_fifo").value(rt::to_string(rt_report.sched_fifo));
  j.key("affinity").value(rt::to_string(rt_report.affinity));
  j.key("lock_memory").value(rt::to_string(rt_report.lock_memory));
  j.key("tune_malloc").value(rt::to_string(rt_report.tune_malloc));
  j.key("prefault_stack").value(rt::to_string(rt_report.prefault_stack));
  j.key("prefault_heap").value(rt::to_string(rt_report.prefault_heap));
  j.end_object();
  j.end_object();
  const loop::LoopCounters& c = host.counters();
  j.key("counters").begin_object();
  j.key("floor_frames").value(static_cast<long long>(c.floor_frames));
  j.key("marker_frames").value(static_cast<long long>(c.marker_frames));
  j.key("marker_found").value(static_cast<long long>(c.marker_found));
  j.key("pose_failures").value(static_cast<long long>(c.pose_failures));
  j.key("ir_command_changes").value(static_cast<long long>(c.ir_command_changes));
  j.key("ir_requests_dropped").value(static_cast<long long>(c.ir_requests_dropped));
  j.key("telemetry_dropped").value(static_cast<long long>(c.telemetry_dropped));
  j.key("estops_sent").value(static_cast<long long>(c.estops_sent));
  j.key("trajectory_rows").value(static_cast<long long>(trajectory_rows));
  j.end_object();
  j.key("cameras").begin_object();
  write_camera(j, "floor", floor_stats, floor_x);
  write_camera(j, "marker", marker_stats, marker_x);
  j.end_object();
  j.key("ir").begin_object();
  j.key("commands_sent").value(static_cast<long long>(ir.commands_sent));
  j.key("commands_refused").value(static_cast<long long>(ir.commands_refused));
  j.key("send_failures").value(static_cast<long long>(ir.send_failures));
  j.key("reconnects").value(static_cast<long long>(ir.reconnects));
  j.end_object();
  j.end_object();
  return j.str() + "\n";
}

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
  loop::IrLinkChannel ir_channel(ir_link);
  std::unique_ptr<TrajectoryFile> trajectory;
  if (!o.out_dir.empty()) trajectory = std::make_unique<TrajectoryFile>(o.out_dir + "/trajectory.csv");

  // 6. The loop and its frame exchanges (everything allocated here).
  loop::FrameExchange floor_frames(kf.height_px, kf.width_px, CV_8UC1);
  loop::FrameExchange marker_frames(km.height_px, km.width_px, CV_8UC3);
  loop::HostLoop host(config, {*can_port, floor_frames, marker_frames, ir_channel});

  camera::CaptureThread floor_capture(*floor_camera, camera::PixelFormat::kGray, floor_frames);
  camera::CaptureThread marker_capture(*marker_camera, camera::PixelFormat::kBgr, marker_frames);
  floor_capture.start();
  marker_capture.start();

  std::printf(
      "coopnav run %s: CAN %s, floor camera %s %dx%d, marker camera %s %dx%d, IRTrans %s:%u, period %.1f ms%s%s\n",
      o.config_path.c_str(), config.can.interface.c_str(), config.camera_floor.device.c_str(), kf.width_px,
      kf.height_px, config.camera_marker.device.c_str(), km.width_px, km.height_px, config.ir.host.c_str(),
      static_cast<unsigned>(config.ir.port), static_cast<double>(config.loop.period_ns) * 1e-6,
      o.out_dir.empty() ? "" : " -> ", o.out_dir.c_str());
  std::fflush(stdout);

  // 7. The loop thread.
  auto stats = std::make_unique<rt::LoopStats>();
  rt::RtSetupReport rt_report;
  std::atomic<bool> loop_done{false};
  const rt::MonotonicClock clock;
  const std::int64_t t0_ns = clock.now_ns();
  std::thread loop_thread([&] {
    rt_report = rt::apply_rt_setup(config.loop.rt);
    rt::print_rt_setup_report(config.loop.rt, rt_report, stderr);
    rt::MonotonicClock loop_clock;
    auto executive = std::make_unique<rt::PeriodicLoop<rt::MonotonicClock>>(loop_clock, config.loop.period_ns);
    executive->run([&](std::uint64_t index, std::int64_t deadline_ns) { return host.cycle(index, deadline_ns); });
    *stats = executive->stats();
    loop_done.store(true, std::memory_order_release);
  });

  // 8. Main thread: signals, telemetry, progress.
  RunResult result;
  loop::CycleSnapshot last{};
  bool have_last = false;
  std::int64_t next_progress_ns = t0_ns + kProgressEveryNs;
  auto drain = [&] {
    loop::CycleSnapshot s;
    while (host.telemetry().pop(s)) {
      if (trajectory) trajectory->add(s);
      last = s;
      have_last = true;
    }
  };
  const timespec poll_timeout{0, kSignalPollNs};
  while (!loop_done.load(std::memory_order_acquire)) {
    const int sig = sigtimedwait(&stop_signals, nullptr, &poll_timeout);
    if (sig == SIGINT || sig == SIGTERM) {
      if (!result.operator_stop_signal) {
        std::fprintf(stderr, "\ncoopnav run: %s: stopping (robot stands, humanoid `stop`)\n", strsignal(sig));
      }
      result.operator_stop_signal = true;
      host.request_stop();
    }
    drain();
    const std::int64_t now_ns = clock.now_ns();
    if (!o.quiet && have_last && now_ns >= next_progress_ns) {
      next_progress_ns = now_ns + kProgressEveryNs;
      const camera::CaptureStats fs = floor_capture.stats(), ms = marker_capture.stats();
      std::fprintf(
          stderr, "\r  t = %6.1f s  robot (%6.2f, %6.2f, %6.1f deg)  %s  landmarks %d  frames %llu/%llu  IR %s        ",
          static_cast<double>(now_ns - t0_ns) * 1e-9, last.robot.x_m, last.robot.y_m,
          coopnav::rad_to_deg(last.robot.yaw_rad), coopnav::navigation::phase_name(last.phase), last.landmarks,
          static_cast<unsigned long long>(fs.frames_published), static_cast<unsigned long long>(ms.frames_published),
          last.ir_connected ? "up" : "DOWN");
      std::fflush(stderr);
    }
  }
  loop_thread.join();
  drain();
  result.duration_s = static_cast<double>(clock.now_ns() - t0_ns) * 1e-9;
  result.outcome = host.outcome();
  result.abort = host.abort_reason();
  ir_link.stop();  // sends `stop` to the humanoid
  floor_capture.stop();
  marker_capture.stop();
  if (!o.quiet) std::fputs("\n", stderr);

  // 9. Report.
  std::printf("mission %s after %.1f s%s%s\n",
              result.outcome == loop::MissionOutcome::kCompleted ? "completed" : "ABORTED", result.duration_s,
              result.outcome == loop::MissionOutcome::kAborted ? ": " : "",
              result.outcome == loop::MissionOutcome::kAborted ? loop::to_string(result.abort) : "");
  std::printf("loop: period %.1f ms, %llu cycles, %llu overruns (%llu cycles skipped)\n",
              static_cast<double>(config.loop.period_ns) * 1e-6, static_cast<unsigned long long>(stats->cycles),
              static_cast<unsigned long long>(stats->overruns), static_cast<unsigned long long>(stats->missed_cycles));
  print_histogram("wake-up", stats->wakeup_latency);
  print_histogram("execution", stats->execution);
  const camera::CaptureStats fs = floor_capture.stats(), ms = marker_capture.stats();
  std::printf("cameras: floor %llu frames (%llu read failures, %llu bad frames), marker %llu frames (%llu, %llu)\n",
              static_cast<unsigned long long>(fs.frames_published), static_cast<unsigned long long>(fs.read_failures),
              static_cast<unsigned long long>(fs.convert_errors), static_cast<unsigned long long>(ms.frames_published),
              static_cast<unsigned long long>(ms.read_failures), static_cast<unsigned long long>(ms.convert_errors));
  if (trajectory) {
    const std::uint64_t rows = trajectory->rows();
    trajectory->close();
    const std::string summary_path = o.out_dir + "/summary.json";
    const std::string json = summary_json(o, config, host, result, *stats, rt_report, fs, floor_frames, ms,
                                          marker_frames, ir_link.status(), rows);
    coopnav::telemetry::write_text_file(summary_path, json);
    std::printf("wrote: %s/trajectory.csv %s\n", o.out_dir.c_str(), summary_path.c_str());
  }
  return result.outcome == loop::MissionOutcome::kCompleted ? kExitCompleted : kExitAborted;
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
