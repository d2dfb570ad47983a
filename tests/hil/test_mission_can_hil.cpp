// HIL: the main job with every CAN frame through SocketCAN (`coopnav sim
// --can IFACE`): the real coopnav process, a vcan interface, candump as the
// judge of what crossed the bus.
#include <CppUTest/TestHarness.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "can_utils.hpp"
#include "child_process.hpp"
#include "coopnav/protocol.hpp"
#include "vcan_interface.hpp"

namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// straight5m with the mission cut to 0.4 m: ~8 s of simulated time.
std::filesystem::path short_scenario(const std::filesystem::path& dir) {
  std::string text = read_file(std::string(COOPNAV_SCENARIO_DIR) + "/straight5m.yaml");
  const std::string leg = "  - straight_m: 5.0";
  const std::size_t at = text.find(leg);
  CHECK_TEXT(at != std::string::npos, "straight5m.yaml has no 5 m leg to shorten");
  text.replace(at, leg.size(), "  - straight_m: 0.4");
  const std::filesystem::path p = dir / "short.yaml";
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_GROUP(MissionCanHil){};

TEST(MissionCanHil, AShortMissionRunsWithEveryFrameThroughSocketCan) {
  coopnav::hil::VcanInterface vcan;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("coopnav_hil_mission_" + vcan.name());
  std::filesystem::create_directories(dir);
  const std::filesystem::path scenario = short_scenario(dir);
  coopnav::hil::Candump dump(vcan.name());
  coopnav::hil::ChildProcess sim({COOPNAV_EXE, "sim", scenario.string(), "--can", vcan.name(), "--out",
                                  (dir / "out").string(), "--quiet", "--config",
                                  std::string(COOPNAV_CONFIG_DIR) + "/sim.yaml"});
  const coopnav::hil::ExitStatus st = sim.wait(std::chrono::seconds(400));
  std::printf("\n%s\n", sim.output().c_str());
  CHECK_TEXT(st.success(), sim.output().c_str());
  const std::string summary = read_file(dir / "out" / "summary.json");
  CHECK_TEXT(summary.find("\"mission_completed\":true") != std::string::npos, summary.c_str());
  const auto frames = dump.stop();
  std::set<std::uint32_t> ids;
  std::size_t commands = 0, odometry = 0;
  for (const auto& f : frames) {
    ids.insert(f.id);
    if (f.id == coopnav::proto::WheelVelocityCmd::kIds[0]) ++commands;
    if (f.id == coopnav::proto::WheelOdometry::kIds[0]) ++odometry;
  }
  std::printf("candump: %zu frames, %zu left-wheel commands, %zu left odometry frames\n", frames.size(), commands,
              odometry);
  // The host's commands and the boards' answers all crossed the interface.
  for (std::uint32_t id :
       {coopnav::proto::WheelVelocityCmd::kIds[0], coopnav::proto::WheelVelocityCmd::kIds[1],
        coopnav::proto::PanTiltCmd::kId, coopnav::proto::HostHeartbeat::kId, coopnav::proto::WheelOdometry::kIds[0],
        coopnav::proto::WheelOdometry::kIds[1], coopnav::proto::PanTiltStatus::kId, coopnav::proto::Heartbeat::kIds[0],
        coopnav::proto::Heartbeat::kIds[1], coopnav::proto::Heartbeat::kIds[2]}) {
    CHECK_TEXT(ids.count(id) == 1, ("no frame with id " + std::to_string(id) + " on the bus").c_str());
  }
  // One command per 20 ms cycle, odometry at 100 Hz, over ~8 s simulated. In
  // the software-emulated VM candump does not keep up with every frame (it
  // printed 40 % of them in our runs), so these are lower bounds only; the
  // mission's completion is what proves both directions worked.
  CHECK(commands > 50);
  CHECK(odometry > 100);
  std::filesystem::remove_all(dir);
}
