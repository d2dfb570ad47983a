// The twin without kernel interfaces: no simulated boards (--boards none),
// the world's IRTrans server on loopback, the test as the host's IR client.
// It renders both cameras at their configured periods into the frame
// callbacks, moves the humanoid on the host's commands, writes the truth, and
// ends when the host has gone. And the cross-check that keeps
// config/twin.yaml the scenario's.
#include <CppUTest/TestHarness.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "coopnav/ir/ir_link.hpp"
#include "coopnav/ir/irtrans_server.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/sim/mission_config.hpp"
#include "coopnav/sim/twin.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "temp_files.hpp"

using namespace coopnav;
using coopnav::test::read_text;
using coopnav::test::TempDir;
using coopnav::test::write_text;

namespace {

std::string source(const std::string& rel) { return std::string(COOPNAV_SOURCE_DIR) + "/" + rel; }

sim::WorldScenario straight5m() { return sim::load_world_scenario(source("tools/scenarios/straight5m.yaml")); }

std::size_t count_lines(const std::string& s) {
  std::size_t n = 0;
  for (const char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t pos = text.find(from);
  if (pos == std::string::npos) FAIL(("not found: " + from).c_str());
  return text.replace(pos, from.size(), to);
}

}  // namespace

TEST_GROUP(TwinConfig){};

TEST(TwinConfig, TheBundledTwinConfigurationIsTheScenarios) {
  const loop::HostConfig c = loop::load_host_config(source("config/twin.yaml"));
  const std::vector<std::string> m = sim::scenario_mismatches(straight5m(), c);
  CHECK_TEXT(m.empty(), m.empty() ? "" : m.front().c_str());
  STRCMP_EQUAL("vcan0", c.can.interface.c_str());
  STRCMP_EQUAL("/dev/video10", c.camera_floor.device.c_str());
  STRCMP_EQUAL("/dev/video11", c.camera_marker.device.c_str());
}

TEST(TwinConfig, EveryValueThatDiffersIsNamed) {
  const TempDir dir;
  std::string t = read_text(source("config/twin.yaml"));
  t = replaced(t, "  fx: 138.56406460551018", "  fx: 140.0");
  t = replaced(t, "    - straight_m: 5.0", "    - straight_m: 4.0");
  t = replaced(t, "  wheel_radius_m: 0.030", "  wheel_radius_m: 0.031");
  write_text(dir / "twin.yaml", t);
  const std::vector<std::string> m = sim::scenario_mismatches(straight5m(), loop::load_host_config(dir / "twin.yaml"));
  LONGS_EQUAL(3, m.size());
  STRCMP_CONTAINS("robot.wheel_radius_m: the file says 0.031, the scenario 0.03", m[0].c_str());
  STRCMP_CONTAINS("camera_floor.fx: the file says 140", m[1].c_str());
  STRCMP_CONTAINS("mission.legs[0].straight_m: the file says 4, the scenario 5", m[2].c_str());
}

TEST_GROUP(Twin){};

TEST(Twin, RendersCamerasMovesTheHumanoidOnTheHostsCommandsAndEndsWhenTheHostHasGone) {
  const TempDir dir;
  const sim::WorldScenario ws = straight5m();
  loop::HostConfig config = loop::load_host_config(source("config/twin.yaml"));
  {
    // A free port for the twin's IRTrans server: bind, read, release.
    ir::IrTransServer probe(0);
    config.ir.port = probe.port();
  }
  sim::TwinOptions o;
  o.boards = sim::TwinBoards::kNone;
  o.follow_head = false;  // no CAN interface here
  o.host_gone_after_ns = 300'000'000;
  o.truth_csv = dir / "truth.csv";
  std::atomic<int> floor_frames{0}, marker_frames{0};
  std::atomic<bool> sizes_ok{true};
  o.floor_out = [&](const cv::Mat& m) {
    sizes_ok = sizes_ok && m.type() == CV_8UC1 && m.cols == config.camera_floor.intrinsics.width_px;
    ++floor_frames;
  };
  o.marker_out = [&](const cv::Mat& m) {
    sizes_ok = sizes_ok && m.type() == CV_8UC3 && m.cols == config.camera_marker.intrinsics.width_px;
    ++marker_frames;
  };
  // The host: connects (once the twin's world, and its server, is up: slow
  // under the sanitizers), has the humanoid walk for 1.5 s, stops it, goes.
  std::thread host([&] {
    ir::IrLinkConfig l;
    l.port = config.ir.port;
    ir::IrLink link(l);
    for (int attempt = 0;; ++attempt) {
      try {
        link.start();
        break;
      } catch (const std::runtime_error&) {
        if (attempt > 200) throw;
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
    link.request(ir::HumanoidCommand::kWalkForward);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    link.request(ir::HumanoidCommand::kStop);
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    link.stop();
  });
  const sim::TwinResult r = sim::run_twin(ws, config, o);
  host.join();

  STRCMP_EQUAL("host gone", r.end_reason.c_str());
  CHECK(r.duration_s > 1.8 && r.duration_s < 10.0);
  CHECK(sizes_ok.load());
  // 30 fps (33.3 ms) on both cameras, within a frame or two of the run's length.
  const double expected = r.duration_s / (static_cast<double>(config.camera_floor.frame_period_ns) * 1e-9);
  DOUBLES_EQUAL(expected, floor_frames.load(), 0.2 * expected + 2);
  LONGS_EQUAL(floor_frames.load(), r.frames_floor);
  LONGS_EQUAL(marker_frames.load(), r.frames_marker);
  CHECK(r.ir_commands >= 3);  // the start-up stop, walk, stop
  // 1.5 s at 0.08 m/s, less the gait's start delay.
  CHECK_TEXT(r.humanoid_walked_m > 0.05 && r.humanoid_walked_m < 0.2, std::to_string(r.humanoid_walked_m).c_str());
  DOUBLES_EQUAL(0.0, r.robot_distance_m, 0.0);  // no boards: the robot stands
  DOUBLES_EQUAL(5.0 - r.humanoid_walked_m, r.humanoid_final_position_error_m, 0.02);
  const std::string truth = read_text(dir / "truth.csv");
  LONGS_EQUAL(r.truth_rows + 1, count_lines(truth));
  CHECK(r.truth_rows > 80);  // every 20 ms
  STRCMP_CONTAINS("t_s,t_mono_s,robot_true_x_m", truth.c_str());
}

TEST(Twin, TheStopFlagEndsIt) {
  const sim::WorldScenario ws = straight5m();
  loop::HostConfig config = loop::load_host_config(source("config/twin.yaml"));
  sim::TwinOptions o;
  o.boards = sim::TwinBoards::kNone;
  o.follow_head = false;  // no CAN interface here
  o.ir = sim::TwinIr::kNone;
  std::atomic<bool> stop{false};
  o.stop_requested = &stop;
  // Set on the twin's first progress report, about a second into its run.
  o.progress = [&](double, std::uint64_t, std::uint64_t) { stop = true; };
  const sim::TwinResult r = sim::run_twin(ws, config, o);
  STRCMP_EQUAL("stopped (SIGINT/SIGTERM)", r.end_reason.c_str());
  CHECK(r.duration_s > 0.5 && r.duration_s < 5.0);
  DOUBLES_EQUAL(0.0, r.humanoid_walked_m, 0.0);
}
