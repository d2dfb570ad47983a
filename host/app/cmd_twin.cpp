// coopnav twin SCENARIO --config FILE — the world simulator in real time
// behind real interfaces (sim/twin.hpp): the simulated boards on the
// configuration's SocketCAN interface, both cameras rendered into V4L2
// output devices (camera_floor.device, camera_marker.device: v4l2loopback
// devices that `coopnav run` reads as webcams), the humanoid's IRTrans
// server on ir.port. The unchanged `coopnav run --config FILE` then drives
// it. It runs until the host has gone (silent on CAN, no IR client) or
// Ctrl-C, and writes the truth. docs/twin.md.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "command.hpp"
#include "coopnav/camera/v4l2_sink.hpp"
#include "coopnav/common/file_replace.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/sim/mission_config.hpp"
#include "coopnav/sim/twin.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "coopnav/telemetry/mission_report.hpp"
#include "operator_stop.hpp"
#include "resources.hpp"

namespace {

using coopnav::app::UsageError;

constexpr const char* kHelp =
    "usage: coopnav twin SCENARIO --config FILE [--out DIR] [--seed N] [--boards sim|none] [--ir sim|none]\n"
    "                    [--no-cameras] [--quiet]\n"
    "\n"
    "The digital twin: the scenario's world in real time behind real interfaces, for the\n"
    "unchanged `coopnav run --config FILE` to drive as it drives the robot:\n"
    "  - the wheel and pan-tilt boards (the firmware cores on simulated motors) on the\n"
    "    SocketCAN interface can.interface (e.g. vcan0; `modprobe vcan` and `ip link add`),\n"
    "  - the floor and marker cameras rendered at their frame_period_ms into the V4L2 output\n"
    "    devices camera_floor.device and camera_marker.device (v4l2loopback), YUYV 4:2:2 as a\n"
    "    UVC webcam gives it,\n"
    "  - the humanoid's IRTrans server on 127.0.0.1:ir.port.\n"
    "It runs until the host has gone (no CAN frame from it and no IR client for 2 s after it\n"
    "was heard) or Ctrl-C, then writes the truth. Set-up and a whole run: docs/twin.md.\n"
    "\n"
    "  SCENARIO         a scenario file with a `mission`, or a bundled one (straight5m, curve90)\n"
    "  --config FILE    the host configuration `coopnav run` uses (config/twin.yaml for\n"
    "                   straight5m); its geometry, cameras and mission must be the scenario's:\n"
    "                   every key that differs is named and nothing starts\n"
    "  --out DIR        truth.csv (the true poses every 20 ms; t_mono_s is CLOCK_MONOTONIC, as\n"
    "                   coopnav run's trajectory.csv) and truth.json (the humanoid's errors\n"
    "                   against the mission path, frames, CAN frames, IR commands)\n"
    "  --seed N         seed of the world's random streams (default: the scenario's)\n"
    "  --boards none    no simulated boards on the bus (real coopnav-board processes there);\n"
    "                   the simulated robot then stands\n"
    "  --ir none        no IRTrans server (another one serves the host); the humanoid stands\n"
    "                   (with --boards none too nothing moves: each camera is rendered once\n"
    "                   and that frame written at its rate)\n"
    "  --no-cameras     render nothing into V4L2 (CAN and IR only)\n"
    "  --quiet          no progress line\n"
    "\n"
    "Exit status: 0 the host went or Ctrl-C; 2 bad usage or a start-up error (the scenario or\n"
    "the configuration, the CAN interface, a V4L2 device, the IRTrans port).\n";

struct Options {
  std::string scenario, config, out_dir;
  std::uint32_t seed = 0;
  bool seed_given = false, cameras = true, quiet = false;
  coopnav::sim::TwinBoards boards = coopnav::sim::TwinBoards::kSim;
  coopnav::sim::TwinIr ir = coopnav::sim::TwinIr::kSim;
};

Options parse(int argc, char** argv, bool& help) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(std::string(a) + " needs a value (see 'coopnav twin --help')");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      help = true;
      return o;
    } else if (a == "--config") {
      o.config = value();
    } else if (a == "--out") {
      o.out_dir = value();
    } else if (a == "--seed") {
      o.seed = coopnav::app::parse_u32(value(), "--seed");
      o.seed_given = true;
    } else if (a == "--boards" || a == "--ir") {
      const std::string v = value();
      if (v != "sim" && v != "none") throw UsageError(std::string(a) + " takes sim or none, not '" + v + "'");
      if (a == "--boards") o.boards = v == "sim" ? coopnav::sim::TwinBoards::kSim : coopnav::sim::TwinBoards::kNone;
      if (a == "--ir") o.ir = v == "sim" ? coopnav::sim::TwinIr::kSim : coopnav::sim::TwinIr::kNone;
    } else if (a == "--no-cameras") {
      o.cameras = false;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a.starts_with("-")) {
      throw UsageError("unknown option '" + std::string(a) + "' (see 'coopnav twin --help')");
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      throw UsageError("more than one SCENARIO given (see 'coopnav twin --help')");
    }
  }
  if (o.scenario.empty() || o.config.empty())
    throw UsageError("SCENARIO and --config FILE are required (see 'coopnav twin --help')");
  return o;
}

int fps_of(std::int64_t period_ns) {
  return std::max(1, static_cast<int>(std::lround(1e9 / static_cast<double>(period_ns))));
}

int run(int argc, char** argv) {
  bool help = false;
  const Options o = parse(argc, argv, help);
  if (help) {
    std::fputs(kHelp, stdout);
    return coopnav::app::kExitDone;
  }
  const std::string scenario_path = coopnav::app::resolve_bundled(o.scenario, "tools/scenarios", "scenario");
  const coopnav::sim::WorldScenario ws = coopnav::sim::load_world_scenario(scenario_path);
  if (ws.world.mission.empty()) throw std::runtime_error(scenario_path + ": no `mission` section");
  const coopnav::loop::HostConfig config = coopnav::loop::load_host_config(o.config);
  const std::vector<std::string> mismatches = coopnav::sim::scenario_mismatches(ws, config);
  if (!mismatches.empty()) {
    for (const std::string& m : mismatches)
      std::fprintf(stderr, "coopnav twin: error: %s: %s (scenario %s)\n", o.config.c_str(), m.c_str(),
                   scenario_path.c_str());
    return coopnav::app::kExitCannotStart;
  }
  if (!o.out_dir.empty()) coopnav::telemetry::create_output_folder(o.out_dir);

  // The cameras' output devices: every one tried, each failure named.
  std::vector<std::string> errors;
  std::unique_ptr<coopnav::camera::V4l2Sink> floor_sink, marker_sink;
  if (o.cameras) {
    const auto& kf = config.camera_floor.intrinsics;
    const auto& km = config.camera_marker.intrinsics;
    try {
      floor_sink = std::make_unique<coopnav::camera::V4l2Sink>(
          coopnav::camera::V4l2SinkSpec{"camera_floor.device", config.camera_floor.device, kf.width_px, kf.height_px,
                                        fps_of(config.camera_floor.frame_period_ns)});
    } catch (const std::exception& e) {
      errors.emplace_back(e.what());
    }
    try {
      marker_sink = std::make_unique<coopnav::camera::V4l2Sink>(
          coopnav::camera::V4l2SinkSpec{"camera_marker.device", config.camera_marker.device, km.width_px, km.height_px,
                                        fps_of(config.camera_marker.frame_period_ns)});
    } catch (const std::exception& e) {
      errors.emplace_back(e.what());
    }
  }
  if (!errors.empty()) {
    for (const std::string& e : errors) std::fprintf(stderr, "coopnav twin: error: %s\n", e.c_str());
    return coopnav::app::kExitCannotStart;
  }

  coopnav::sim::TwinOptions options;
  options.seed = o.seed_given ? o.seed : ws.scenario.seed;
  options.boards = o.boards;
  options.ir = o.ir;
  if (floor_sink) options.floor_out = [&](const cv::Mat& m) { floor_sink->write(m); };
  if (marker_sink) options.marker_out = [&](const cv::Mat& m) { marker_sink->write(m); };
  options.stop_requested = &coopnav::app::install_operator_stop();
  if (!o.out_dir.empty()) options.truth_csv = o.out_dir + "/truth.csv";
  const bool terminal = isatty(STDERR_FILENO) == 1;
  if (!o.quiet) {
    options.progress = [terminal](double t_s, std::uint64_t can_from_host, std::uint64_t ir) {
      std::fprintf(stderr, "%s  t = %6.1f s  CAN frames from the host %llu  IR commands %llu%s", terminal ? "\r" : "",
                   t_s, static_cast<unsigned long long>(can_from_host), static_cast<unsigned long long>(ir),
                   terminal ? "      " : "\n");
      std::fflush(stderr);
    };
  }
  std::printf("coopnav twin %s (seed %u): boards %s%s, cameras %s, IRTrans %s\n", scenario_path.c_str(), options.seed,
              o.boards == coopnav::sim::TwinBoards::kSim ? "on " : "none",
              o.boards == coopnav::sim::TwinBoards::kSim ? config.can.interface.c_str() : "",
              o.cameras ? (config.camera_floor.device + " + " + config.camera_marker.device).c_str() : "none",
              o.ir == coopnav::sim::TwinIr::kSim ? ("127.0.0.1:" + std::to_string(config.ir.port)).c_str() : "none");
  std::printf("waiting for the host: coopnav run --config %s\n", o.config.c_str());
  std::fflush(stdout);
  const coopnav::sim::TwinResult r = coopnav::sim::run_twin(ws, config, options);
  if (!o.quiet && terminal) std::fputs("\n", stderr);
  std::printf("twin ended after %.1f s: %s\n", r.duration_s, r.end_reason.c_str());
  std::printf(
      "  humanoid: walked %.2f m, max lateral deviation %.3f m, final position error %.3f m, final heading "
      "error %.2f deg\n",
      r.humanoid_walked_m, r.humanoid_max_lateral_deviation_m, r.humanoid_final_position_error_m,
      r.humanoid_final_heading_error_deg);
  std::printf(
      "  frames written: floor %llu, marker %llu; CAN frames from the host %llu, to it %llu; IR commands %llu; "
      "late ticks %llu\n",
      static_cast<unsigned long long>(r.frames_floor), static_cast<unsigned long long>(r.frames_marker),
      static_cast<unsigned long long>(r.can_from_host), static_cast<unsigned long long>(r.can_to_host),
      static_cast<unsigned long long>(r.ir_commands), static_cast<unsigned long long>(r.late_ticks));
  if (!o.out_dir.empty()) {
    coopnav::replace_file_contents(o.out_dir + "/truth.json",
                                   coopnav::sim::twin_summary_json(scenario_path, options.seed, r));
    std::printf("  wrote: %s/truth.csv %s/truth.json\n", o.out_dir.c_str(), o.out_dir.c_str());
  }
  return coopnav::app::kExitDone;
}

int twin_main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "coopnav twin: %s\n", e.what());
    return coopnav::app::kExitCannotStart;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopnav twin: error: %s\n", e.what());
    return coopnav::app::kExitCannotStart;
  }
}

const coopnav::app::CommandRegistration kRegistration{
    {"twin", "the world simulator in real time behind SocketCAN, V4L2 and IRTrans, for coopnav run", &twin_main}};

}  // namespace
