// coopnav sim SCENARIO --out DIR — the main job in simulation: the
// host loop drives the simulated wheeled robot over CAN and the simulated
// humanoid over IRTrans/TCP until the scenario's mission is done or aborted,
// then writes summary.json, trajectory.csv and the plots.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>

#include "command.hpp"
#include "coopnav/common/file_replace.hpp"
#include "coopnav/live/live_server.hpp"
#include "coopnav/live/mission_feed.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/runner/run_summary.hpp"
#include "coopnav/runner/trajectory_file.hpp"
#include "coopnav/sim/mission_config.hpp"
#include "coopnav/sim/mission_run.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "coopnav/telemetry/mission_report.hpp"
#include "operator_stop.hpp"
#include "recording.hpp"
#include "resources.hpp"

namespace {

constexpr const char* kHelp =
    "usage: coopnav sim SCENARIO --out DIR [--seed N] [--config FILE] [--realtime] [--can IFACE]\n"
    "                 [--frame-age-ms A] [--record FILE.mcap] [--foxglove [ADDR:]PORT] [--pace X] [--quiet]\n"
    "\n"
    "Runs the scenario's mission in the world simulator: the real host loop (SLAM on the floor\n"
    "camera, the marker camera's rhombus -> Kamata P4P, navigation) against the real board\n"
    "firmware on simulated motors, the real IRTrans client against the simulator's IRTrans\n"
    "server over TCP. Lock-step simulated time by default: deterministic, as fast as the\n"
    "machine allows.\n"
    "\n"
    "  SCENARIO       a scenario file with a `mission` and `humanoid.start`, or the name of a\n"
    "                 bundled one: straight5m, curve90, uturn180, square, scurve,\n"
    "                 curve90-obstacle, straight5m-lens, curve90-lens, straight5m-gradient,\n"
    "                 straight5m-shadow (tools/scenarios/NAME.yaml)\n"
    "  --out DIR      output folder (created): summary.json, trajectory.csv, top_view.png,\n"
    "                 robot_xy_theta.png, humanoid_xy_theta.png, slam_map.png\n"
    "  --seed N       seed of every random stream: slip, foot slip, pixel noise (default: the\n"
    "                 scenario's `seed`)\n"
    "  --config FILE  host configuration (loop, slam, navigation, ir, can timings); default: the\n"
    "                 bundled config/sim.yaml. The cameras, geometry and mission come from the\n"
    "                 scenario, as an exact calibration would give them.\n"
    "  --realtime     run on the wall clock with the configuration's real-time settings\n"
    "                 (SCHED_FIFO, mlockall ... where permitted; the refusals are printed)\n"
    "  --can IFACE    put every CAN frame through SocketCAN on IFACE (e.g. vcan0, which must exist)\n"
    "  --frame-age-ms A  camera frames reach the host A ms after their exposure (stamped with\n"
    "                 it), as a webcam's do; 0 (default) to the shorter frame period\n"
    "  --record FILE  also record the run to FILE in MCAP (Foxglove, `mcap`): /robot/pose,\n"
    "                 /humanoid/pose, /tf, /state, /log and the true poses (/truth/...);\n"
    "                 the camera images (JPEG, 10 Hz), /map, /loop/timing; docs/telemetry.md\n"
    "  --foxglove [ADDR:]PORT  serve the live view on PORT (127.0.0.1 unless ADDR is given): the\n"
    "                 Foxglove WebSocket protocol (foxglove.websocket.v1, the same channels as\n"
    "                 --record) and the operator page at http://ADDR:PORT/ (cameras, top view,\n"
    "                 state, STOP); docs/live.md. A port in use is a start-up error\n"
    "  --pace X       lock-step: let simulated time run at most X times the wall clock (the\n"
    "                 world waits between cycles; results unchanged); default 1 with\n"
    "                 --foxglove, so a viewer can follow, else 0 (as fast as possible)\n"
    "  --quiet        no progress line\n"
    "\n"
    "Ctrl-C (or SIGTERM) stops the mission as the operator would: it ends \"stopped by the\n"
    "operator\", and the outputs of what ran are written; a second Ctrl-C ends at once.\n"
    "\n"
    "Exit status: 0 mission completed, 1 mission aborted (the reason is printed), 2 bad usage or\n"
    "start-up error (e.g. the IRTrans server or the CAN interface unreachable).\n";

}  // namespace

int run_sim(int argc, char** argv) {
  std::string scenario_arg, out_dir, config_arg = "sim", can_iface, record_path;
  std::optional<coopnav::live::ListenAddress> foxglove;
  double pace = -1.0;
  coopnav::sim::MissionRunOptions options;
  bool quiet = false, seed_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(std::string(a) + " needs a value (see 'coopnav sim --help')");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--out") {
      out_dir = value();
    } else if (a == "--seed") {
      options.seed = coopnav::app::parse_u32(value(), "--seed");
      seed_given = true;
    } else if (a == "--config") {
      config_arg = value();
    } else if (a == "--can") {
      options.can_interface = value();
    } else if (a == "--record") {
      record_path = value();
    } else if (a == "--foxglove") {
      foxglove = coopnav::live::parse_listen_address(value());
    } else if (a == "--pace") {
      const std::string v = value();
      char* end = nullptr;
      pace = std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end != '\0' || !(pace >= 0.0) || !std::isfinite(pace))
        throw std::runtime_error("--pace '" + v + "': expected a number >= 0");
    } else if (a == "--realtime") {
      options.realtime = true;
    } else if (a == "--frame-age-ms") {
      options.frame_age_ns = static_cast<std::int64_t>(coopnav::app::parse_u32(value(), "--frame-age-ms")) * 1000000;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (a.starts_with("-")) {
      throw std::runtime_error("unknown option '" + std::string(a) + "' (see 'coopnav sim --help')");
    } else if (scenario_arg.empty()) {
      scenario_arg = a;
    } else {
      throw std::runtime_error("more than one SCENARIO given (see 'coopnav sim --help')");
    }
  }
  if (scenario_arg.empty() || out_dir.empty()) {
    std::fputs("coopnav sim: SCENARIO and --out DIR are required\n\n", stderr);
    std::fputs(kHelp, stderr);
    return 2;
  }
  const std::string scenario_path = coopnav::app::resolve_bundled(scenario_arg, "tools/scenarios", "scenario");
  const std::string config_path = coopnav::app::resolve_bundled(config_arg, "config", "configuration");
  const coopnav::sim::WorldScenario ws = coopnav::sim::load_world_scenario(scenario_path);
  if (ws.world.mission.empty()) {
    throw std::runtime_error(scenario_path +
                             ": no `mission` section: `coopnav sim` runs missions (for the SLAM "
                             "experiment use `coopnav slam`)");
  }
  const coopnav::loop::HostConfig base = coopnav::loop::load_host_config(config_path);
  options.scenario_name = scenario_arg;
  options.config_name = config_path;
  if (!seed_given) options.seed = ws.scenario.seed;
  // Progress: one line rewritten in place on a terminal; in a log, a line of
  // its own every 10 s of simulated time.
  const bool terminal = isatty(STDERR_FILENO) == 1;
  if (!quiet) {
    options.progress = [terminal, next_s = 0.0](const coopnav::sim::MissionProgress& p) mutable {
      if (!terminal && p.sim_time_s < next_s) return;
      next_s = p.sim_time_s + 10.0;
      std::fprintf(stderr, "%s  t = %6.1f s  humanoid %5.2f / %.2f m along the path  (%s)%s", terminal ? "\r" : "",
                   p.sim_time_s, p.path_progress_m, p.path_length_m, p.phase, terminal ? "        " : "\n");
      std::fflush(stderr);
    };
  }
  // Ctrl-C: the mission stops as the operator's (outputs written, exit 1); a second one ends the process.
  options.stop_requested = &coopnav::app::install_operator_stop();
  std::printf("coopnav sim %s (seed %u, %s%s%s) -> %s\n", scenario_path.c_str(), options.seed,
              options.realtime ? "wall clock" : "lock-step", options.can_interface.empty() ? "" : ", CAN on ",
              options.can_interface.c_str(), out_dir.c_str());
  std::fflush(stdout);  // the header before the run, also into a pipe
  coopnav::telemetry::create_output_folder(out_dir);
  const std::string trajectory_path = out_dir + "/trajectory.csv";
  const std::string summary_path = out_dir + "/summary.json";
  coopnav::runner::TrajectoryFile trajectory(trajectory_path, /*with_truth=*/true);
  options.trajectory = &trajectory;
  // The recording and the live view: one feed (host/live), started before the
  // run so that a port in use or an unwritable file is a start-up error.
  coopnav::app::LiveView view;
  if (!record_path.empty() || foxglove) {
    const coopnav::loop::HostConfig config = coopnav::sim::mission_host_config(ws, base, 0);
    coopnav::live::FeedOptions fo;
    fo.record_path = record_path;
    fo.truth = true;
    fo.pan_tilt = config.camera_marker.pan_tilt;
    fo.period_ms = static_cast<double>(config.loop.period_ns) * 1e-6;
    fo.ideal_path = coopnav::live::ideal_path_of(config);
    for (const auto& l : ws.scenario.floor.lines) fo.true_lines.push_back({l.rho_m, l.alpha_rad});
    fo.floor_width_px = config.camera_floor.intrinsics.width_px;
    fo.floor_height_px = config.camera_floor.intrinsics.height_px;
    fo.marker_width_px = config.camera_marker.intrinsics.width_px;
    fo.marker_height_px = config.camera_marker.intrinsics.height_px;
    fo.floor_detector = coopnav::loop::floor_observer_config(config);
    view = coopnav::app::start_live_view(fo, foxglove, [] { coopnav::app::request_operator_stop(); });
    coopnav::live::MissionFeed* feed = view.feed.get();
    feed->log(0, coopnav::live::LogLevel::kInfo,
              "coopnav sim " + scenario_path + " seed " + std::to_string(options.seed));
    // Lock-step pacing: the world waits (wall clock) before it hands the
    // next turn, so simulated time runs at most `pace` times real time.
    if (pace < 0.0) pace = foxglove ? 1.0 : 0.0;
    const bool paced = !options.realtime && pace > 0.0;
    options.on_snapshot = [feed, paced, pace, start = std::chrono::steady_clock::now()](
                              const coopnav::loop::CycleSnapshot& s, const coopnav::runner::CycleTruth& t) {
      feed->push(s, &t.robot, &t.humanoid);
      if (paced)
        std::this_thread::sleep_until(
            start + std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(s.t_ns) / pace)));
    };
    options.on_timing = [feed](const coopnav::runner::CycleTiming& t) {
      feed->push_timing(t.cycle, t.t_ns, t.wall_ns, t.cpu_ns);
    };
    options.on_map = [feed](const coopnav::loop::MapSnapshot& m) { feed->push_map(m); };
    options.floor_tap = feed->floor_tap();
    options.marker_tap = feed->marker_tap();
  }
  const coopnav::sim::MissionRun record = coopnav::sim::run_mission(ws, base, options);
  if (!quiet && terminal) std::fputs("\n", stderr);
  trajectory.close();
  coopnav::app::finish_live_view(view, record.report, static_cast<std::int64_t>(record.summary.duration_s * 1e9),
                                 record.summary_json);
  coopnav::replace_file_contents(summary_path, record.summary_json);
  coopnav::telemetry::write_mission_plots(record, out_dir);
  const coopnav::telemetry::MissionSummary& s = record.summary;
  coopnav::runner::print_run_report(record.report, stdout);
  std::printf("  humanoid: max lateral deviation %.3f m, final position error %.3f m, final heading error %.2f deg\n",
              s.humanoid_max_lateral_deviation_m, s.humanoid_final_position_error_m,
              s.humanoid_final_heading_error_deg);
  std::printf("  marker lost: longest %.2f s, total %.2f s; IR commands sent %llu\n", s.marker_lost_max_s,
              s.marker_lost_total_s, static_cast<unsigned long long>(s.ir_commands_sent));
  coopnav::runner::print_path_figures(s.path, "true", stdout);
  if (std::isfinite(s.robot_min_obstacle_clearance_m))
    std::printf("  obstacles: smallest clearance of the robot's footprint %.3f m\n", s.robot_min_obstacle_clearance_m);
  std::printf("  SLAM: %d landmarks, max rho error %.4f m, max alpha error %.3f deg\n", s.landmarks, s.max_rho_error_m,
              s.max_alpha_error_deg);
  std::printf("  wrote: %s %s", summary_path.c_str(), trajectory_path.c_str());
  for (const std::string& f : coopnav::telemetry::mission_plot_files())
    std::printf(" %s/%s", out_dir.c_str(), f.c_str());
  std::printf("\n");
  return s.mission_completed ? 0 : 1;
}

int sim_main(int argc, char** argv) {
  try {
    return run_sim(argc, argv);
  } catch (const std::exception& e) {
    // Start-up errors (files, IRTrans server, CAN interface) and write failures.
    std::fprintf(stderr, "\ncoopnav sim: error: %s\n", e.what());
    return 2;
  }
}

namespace {
const coopnav::app::CommandRegistration kRegistration{
    {"sim",
     "run the main job (a mission) in the world simulator: straight5m, curve90, uturn180, square, scurve, "
     "curve90-obstacle",
     &sim_main}};
}  // namespace
