// The one runner with adapters of the test's own: the real HostLoop, the real
// IRTrans client against the real IRTrans server on loopback, an in-process
// CAN bus with no board on it, blank frames. What a person checks: the run
// ends by the safety rule (no wheel board heartbeat -> abort), every cycle is
// a trajectory row, the humanoid's last command is `stop`, lock-step gives
// the same file twice, the operator's stop ends it, and summary.json holds
// the documented keys (the truth keys only when truth is given).
#include <CppUTest/TestHarness.h>

#include <atomic>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/ir/irtrans_server.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/runner/mission_runner.hpp"
#include "coopnav/runner/run_summary.hpp"
#include "coopnav/sim/mission_config.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "strict_json.hpp"
#include "temp_files.hpp"

using namespace coopnav;
using coopnav::test::JsonValue;
using coopnav::test::parse_json;
using coopnav::test::read_text;
using coopnav::test::TempDir;

namespace {

// Lock-step beside the loop: the IRTrans server served on this thread.
class ServerEnvironment final : public runner::Environment {
 public:
  explicit ServerEnvironment(ir::IrTransServer& server) : server_(server) {}
  std::int64_t now_ns() const override { return t_ns_; }
  bool serve_ir_until(const std::function<bool()>& done, int timeout_ms) override {
    for (int waited_us = 0; !done(); waited_us += 20) {
      if (waited_us > timeout_ms * 1000) return false;
      server_.poll(0, [this](ir::HumanoidCommand c) { commands.push_back(c); });
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
    return true;
  }
  void advance_to(std::int64_t deadline_ns) override { t_ns_ = deadline_ns; }

  std::vector<ir::HumanoidCommand> commands;

 private:
  ir::IrTransServer& server_;
  std::int64_t t_ns_ = 0;
};

struct Rig {
  ir::IrTransServer server;
  loop::HostConfig config;
  can::InProcessBus bus;
  CanPort* host_port;
  rt::FrameExchange floor, marker;
  ir::IrLink link;
  ServerEnvironment environment{server};

  static loop::HostConfig make_config(std::uint16_t port) {
    const sim::WorldScenario ws =
        sim::load_world_scenario(std::string(COOPNAV_SOURCE_DIR) + "/tools/scenarios/straight5m.yaml");
    const loop::HostConfig base = loop::load_host_config(std::string(COOPNAV_SOURCE_DIR) + "/config/sim.yaml");
    return sim::mission_host_config(ws, base, port);
  }
  static ir::IrLinkConfig link_config(const loop::HostConfig& c) {
    ir::IrLinkConfig l;
    l.host = c.ir.host;
    l.port = c.ir.port;
    l.stepped = true;
    return l;
  }
  Rig()
      : config(make_config(server.port())),
        host_port(bus.add_node()),
        floor(config.camera_floor.intrinsics.height_px, config.camera_floor.intrinsics.width_px, CV_8UC1),
        marker(config.camera_marker.intrinsics.height_px, config.camera_marker.intrinsics.width_px, CV_8UC3),
        link(link_config(config)) {
    std::thread starter([this] { link.start(); });
    environment.serve_ir_until([this] { return server.commands_accepted() >= 1; }, 2000);
    starter.join();
  }
  runner::Devices devices() { return {*host_port, floor, marker, link}; }
};

std::set<std::string> keys(const JsonValue& v) { return std::set<std::string>(v.keys.begin(), v.keys.end()); }

}  // namespace

TEST_GROUP(MissionRunner){};

TEST(MissionRunner, NoWheelBoardOnTheBusAbortsWithEveryCycleRecordedAndTheHumanoidStopped) {
  const TempDir dir;
  Rig rig;
  runner::MissionRunner mission(rig.config, rig.devices());
  runner::TrajectoryFile trajectory(dir / "trajectory.csv", false);
  runner::RunOptions o;
  o.lock_step = true;
  o.trajectory = &trajectory;
  std::uint64_t snapshots = 0;
  o.on_snapshot = [&](const loop::CycleSnapshot&) { ++snapshots; };
  const runner::RunReport r = mission.run(rig.environment, o);
  trajectory.close();

  CHECK(r.outcome == loop::MissionOutcome::kAborted);
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kWheelBoardSilent), loop::to_string(r.abort));
  CHECK(r.timing.cycles > 10);
  LONGS_EQUAL(r.timing.cycles, trajectory.rows());
  LONGS_EQUAL(r.timing.cycles, snapshots);
  LONGS_EQUAL(r.timing.cycles, mission.host().counters().cycles);
  CHECK_FALSE(r.rt_applied);  // lock-step: no real-time set-up
  // Simulated time: the cycles at the period, whatever the machine's speed.
  DOUBLES_EQUAL(static_cast<double>(r.timing.cycles) * static_cast<double>(rig.config.loop.period_ns) * 1e-9,
                r.duration_s, 1e-9);
  CHECK_FALSE(rig.environment.commands.empty());
  CHECK(rig.environment.commands.back() == ir::HumanoidCommand::kStop);
  CHECK(r.ir.commands_sent >= 1);  // the start-up `stop` (the humanoid was never commanded otherwise)
  LONGS_EQUAL(r.ir.commands_sent, rig.server.commands_accepted());
  LONGS_EQUAL(0, r.ir.send_failures);
  CHECK(mission.host().counters().estops_sent >= 1);

  const JsonValue s =
      parse_json(runner::summary_json({"run", "robot.yaml", r, mission.host(), {}, {}, trajectory.rows(), nullptr}));
  const std::set<std::string> expected = {"command",
                                          "config",
                                          "outcome",
                                          "mission_completed",
                                          "abort_reason",
                                          "duration_s",
                                          "robot_final_estimate",
                                          "landmarks",
                                          "trajectory_rows",
                                          "robot_rotation_total_deg",
                                          "robot_distance_m",
                                          "robot_reversing_distance_m",
                                          "manoeuvre_time_s",
                                          "humanoid_wait_time_s",
                                          "loop",
                                          "counters",
                                          "marker_pose",
                                          "cameras",
                                          "boards",
                                          "can",
                                          "ir"};
  CHECK(keys(s) == expected);
  STRCMP_EQUAL("aborted", s.at("outcome").text.c_str());
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kWheelBoardSilent), s.at("abort_reason").text.c_str());
  DOUBLES_EQUAL(static_cast<double>(r.timing.cycles), s.at("loop").at("cycles").number, 0.0);
  DOUBLES_EQUAL(static_cast<double>(r.timing.cycles), s.at("trajectory_rows").number, 0.0);
  DOUBLES_EQUAL(static_cast<double>(r.ir.commands_sent), s.at("ir").at("commands_sent").number, 0.0);
  CHECK(s.at("loop").at("rt").kind == JsonValue::Kind::kNull);
  DOUBLES_EQUAL(static_cast<double>(r.can.tx_frames), s.at("can").at("tx_frames").number, 0.0);
  CHECK(r.can.tx_frames > r.timing.cycles);  // wheel and pan-tilt commands every cycle

  telemetry::MissionSummary truth;
  truth.scenario = "straight5m";
  truth.seed = 9;
  truth.humanoid_final_position_error_m = 0.125;
  truth.path.robot_rotation_total_deg = 42.5;  // the path figures are the truth's when it is given
  truth.map.max_rho_error_m = 0.0125;
  truth.map.lines_unobserved = 4;
  truth.map.spurious_landmarks = 1;
  truth.map.ambiguous = 7;
  truth.map.rejected_duplicate = 2;
  truth.map.rejected_state_full = 3;  // nees_mean stays NaN: written as null
  truth.humanoid_pose_error.raw_median_m = 0.008;
  truth.humanoid_pose_error.filtered_max_m = 0.003;
  const JsonValue t =
      parse_json(runner::summary_json({"sim", "sim.yaml", r, mission.host(), {}, {}, trajectory.rows(), &truth}));
  for (const char* k : {"scenario",
                        "seed",
                        "humanoid_max_lateral_deviation_m",
                        "humanoid_final_position_error_m",
                        "humanoid_final_heading_error_deg",
                        "marker_lost_max_s",
                        "max_rho_error_m",
                        "robot_min_obstacle_clearance_m",
                        "humanoid_pose_error_samples",
                        "humanoid_pose_error_raw_median_m",
                        "humanoid_pose_error_raw_max_m",
                        "humanoid_pose_error_filtered_median_m",
                        "humanoid_pose_error_filtered_max_m",
                        "humanoid_pose_error_raw_median_deg",
                        "humanoid_pose_error_raw_max_deg",
                        "humanoid_pose_error_filtered_median_deg",
                        "humanoid_pose_error_filtered_max_deg",
                        "humanoid_pose_error_raw_relative_median_m",
                        "humanoid_pose_error_raw_relative_max_m",
                        "humanoid_pose_error_filtered_relative_median_m",
                        "humanoid_pose_error_filtered_relative_max_m"})
    CHECK_TEXT(keys(t).count(k) == 1, k);
  DOUBLES_EQUAL(0.008, t.at("humanoid_pose_error_raw_median_m").number, 0.0);
  DOUBLES_EQUAL(0.003, t.at("humanoid_pose_error_filtered_max_m").number, 0.0);
  for (const char* k : {"solved", "degenerate", "flipped_chosen", "close", "decided_by_previous", "single_minimum"})
    CHECK_TEXT(keys(s.at("marker_pose")).count(k) == 1, k);
  DOUBLES_EQUAL(0.125, t.at("humanoid_final_position_error_m").number, 0.0);
  // The SLAM map's block (slam_map_figures.hpp).
  for (const char* k : {"max_alpha_error_deg", "lines_total", "lines_unobserved", "lines_missed", "spurious_landmarks",
                        "nees_mean", "nees_band_95", "association"})
    CHECK_TEXT(keys(t).count(k) == 1, k);
  DOUBLES_EQUAL(0.0125, t.at("max_rho_error_m").number, 0.0);
  DOUBLES_EQUAL(4.0, t.at("lines_unobserved").number, 0.0);
  DOUBLES_EQUAL(1.0, t.at("spurious_landmarks").number, 0.0);
  CHECK(t.at("nees_mean").kind == JsonValue::Kind::kNull);
  CHECK(t.at("nees_band_95").kind == JsonValue::Kind::kNull);
  DOUBLES_EQUAL(7.0, t.at("association").at("ambiguous").number, 0.0);
  DOUBLES_EQUAL(5.0, t.at("association").at("rejected").number, 0.0);  // state full + duplicate
  DOUBLES_EQUAL(42.5, t.at("robot_rotation_total_deg").number, 0.0);
  // On the robot: the estimate's figures (it stood: nothing turned or driven).
  DOUBLES_EQUAL(r.path.robot_rotation_total_deg, s.at("robot_rotation_total_deg").number, 1e-12);
  CHECK(r.path.robot_distance_m < 0.01);
  for (const std::string& k : expected) CHECK_TEXT(keys(t).count(k) == 1, k.c_str());
}

TEST(MissionRunner, LockStepWritesTheSameTrajectoryTwice) {
  const TempDir dir;
  std::string files[2];
  const char* const names[2] = {"t0.csv", "t1.csv"};
  for (int i = 0; i < 2; ++i) {
    Rig rig;
    runner::MissionRunner mission(rig.config, rig.devices());
    runner::TrajectoryFile trajectory(dir / names[i], false);
    runner::RunOptions o;
    o.lock_step = true;
    o.trajectory = &trajectory;
    mission.run(rig.environment, o);
    trajectory.close();
    files[i] = read_text(dir / names[i]);
  }
  CHECK(files[0].size() > 1000);
  CHECK(files[0] == files[1]);
}

TEST(MissionRunner, TheOperatorsStopEndsTheRunAtTheNextCycle) {
  Rig rig;
  runner::MissionRunner mission(rig.config, rig.devices());
  std::atomic<bool> stop{true};
  runner::RunOptions o;
  o.lock_step = true;
  o.stop_requested = &stop;
  const runner::RunReport r = mission.run(rig.environment, o);
  CHECK(r.outcome == loop::MissionOutcome::kAborted);
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kOperatorStop), loop::to_string(r.abort));
  LONGS_EQUAL(1 + loop::kStopCyclesAfterEnd, r.timing.cycles);  // the first cycle takes the stop
  CHECK(rig.environment.commands.back() == ir::HumanoidCommand::kStop);
}
