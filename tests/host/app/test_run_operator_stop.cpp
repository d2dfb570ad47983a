// The operator's stop of `coopnav run` (SIGINT/SIGTERM -> HostLoop::
// request_stop()): the next cycle ends the running mission as aborted with
// AbortReason::kOperatorStop, the wheels are commanded to zero and the
// humanoid `stop`, and cycle() returns kStop kStopCyclesAfterEnd cycles later.
// HostLoop on config/sim.yaml, the in-process CAN bus, no camera frames.
#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/loop/ir_channel.hpp"
#include "coopnav/rt/frame_exchange.hpp"

using namespace coopnav;

namespace {

class RecordingIr final : public loop::IrChannel {
 public:
  bool request(ir::HumanoidCommand command) noexcept override {
    last = command;
    ++requests;
    return true;
  }
  bool connected() const noexcept override { return true; }
  ir::HumanoidCommand last = ir::HumanoidCommand::kWalkForward;
  int requests = 0;
};

}  // namespace

TEST_GROUP(OperatorStop){};

TEST(OperatorStop, RequestStopAbortsTheMissionAndStopsTheLoop) {
  const loop::HostConfig config = loop::load_host_config(std::string(COOPNAV_CONFIG_DIR) + "/sim.yaml");
  // Far from the other aborts: the wheel boards (silent here) and the marker search.
  CHECK(config.can.heartbeat_timeout_ns > 14 * config.loop.period_ns);
  can::InProcessBus bus;
  can::InProcessNode* host_node = bus.add_node();
  CHECK(host_node != nullptr);
  const CameraIntrinsics& kf = config.camera_floor.intrinsics;
  const CameraIntrinsics& km = config.camera_marker.intrinsics;
  rt::FrameExchange floor(kf.height_px, kf.width_px, CV_8UC1);
  rt::FrameExchange marker(km.height_px, km.width_px, CV_8UC3);
  RecordingIr ir_channel;
  loop::HostLoop host(config, {*host_node, floor, marker, ir_channel});

  const std::int64_t period = config.loop.period_ns;
  std::uint64_t i = 0;
  for (; i < 3; ++i) {
    CHECK(host.cycle(i, static_cast<std::int64_t>(i) * period) == rt::CycleResult::kContinue);
    CHECK(host.outcome() == loop::MissionOutcome::kRunning);
  }
  std::thread other([&] { host.request_stop(); });  // as the signal-waiting main thread does
  other.join();
  CHECK(host.outcome() == loop::MissionOutcome::kRunning);  // only the next cycle acts on it

  const std::uint64_t stop_cycle = i;
  std::uint64_t stopped_at = 0;
  for (; i < stop_cycle + 2 * loop::kStopCyclesAfterEnd; ++i) {
    const rt::CycleResult r = host.cycle(i, static_cast<std::int64_t>(i) * period);
    CHECK(host.outcome() == loop::MissionOutcome::kAborted);
    CHECK(host.abort_reason() == loop::AbortReason::kOperatorStop);
    CHECK(ir_channel.last == ir::HumanoidCommand::kStop);
    if (r == rt::CycleResult::kStop) {
      stopped_at = i;
      break;
    }
  }
  LONGS_EQUAL(stop_cycle + loop::kStopCyclesAfterEnd, stopped_at);

  // Every snapshot from the stop cycle on: aborted by the operator, wheels zero.
  loop::CycleSnapshot s;
  int after_stop = 0;
  while (host.telemetry().pop(s)) {
    if (s.cycle < stop_cycle) {
      CHECK(s.outcome == loop::MissionOutcome::kRunning);
      continue;
    }
    ++after_stop;
    CHECK(s.outcome == loop::MissionOutcome::kAborted);
    CHECK(s.abort == loop::AbortReason::kOperatorStop);
    DOUBLES_EQUAL(0.0, s.left_cmd_rad_s, 0.0);
    DOUBLES_EQUAL(0.0, s.right_cmd_rad_s, 0.0);
    CHECK(s.command == ir::HumanoidCommand::kStop);
  }
  LONGS_EQUAL(loop::kStopCyclesAfterEnd + 1, after_stop);
  CHECK(std::strstr(loop::to_string(loop::AbortReason::kOperatorStop), "operator") != nullptr);
}
