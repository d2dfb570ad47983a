// World simulator: IRTrans commands over real loopback TCP move the humanoid,
// at the simulated time the world receives them.
#include <cmath>
#include <string>
#include <string_view>

#include <CppUTest/TestHarness.h>

#include "coopnav/ir/ir_link.hpp"
#include "coopnav/ir/tcp.hpp"
#include "coopnav/sim/world.hpp"
#include "world_test_support.hpp"

namespace ir = coopnav::ir;
namespace sim = coopnav::sim;

namespace {

// A raw IRTrans ASCII client: hello, one request, its reply line.
std::string raw_request(std::uint16_t port, sim::SimWorld& world, const std::string& line) {
  ir::TcpResult c = ir::tcp_connect("127.0.0.1", port, 1000);
  if (!c.fd.valid()) return "connect failed";
  if (ir::write_all(c.fd.get(), "ASCI", 1000) != ir::IoStatus::kOk) return "hello failed";
  if (ir::write_all(c.fd.get(), line, 1000) != ir::IoStatus::kOk) return "write failed";
  ir::LineReader reader;
  std::string_view reply;
  for (int i = 0; i < 200; ++i) {
    world.wait_ir_commands(world.ir_commands_received() + 1, 5);  // serve the request without advancing time
    if (reader.read_line(c.fd.get(), reply, 5) == ir::IoStatus::kOk) return std::string(reply);
  }
  return "no reply";
}

}  // namespace

TEST_GROUP(WorldIrTrans){};

TEST(WorldIrTrans, CommandsFromTheRealIrClientMoveTheHumanoid) {
  sim::SimWorld world(sim::test::world_scenario(), 21);
  CHECK(world.irtrans_port() != 0);
  ir::IrLink link(sim::test::lockstep_link(world.irtrans_port()));
  CHECK(sim::test::start_link(world, link));  // command 1: the client's initial stop
  const coopnav::Pose2D start = world.T_world_humanoid();

  world.step(0.5);
  CHECK(link.request(ir::HumanoidCommand::kWalkForward));
  CHECK(world.wait_ir_commands(2, 5000));
  LONGS_EQUAL(2, static_cast<long>(world.ir_commands_received()));
  // Received at t = 0.5 s; 0.1 s latency (scenario): still at the start at 0.59 s ...
  world.step(0.09);
  DOUBLES_EQUAL(start.x_m, world.T_world_humanoid().x_m, 1e-12);
  world.step(2.41);  // ... then 2.4 s of walking at 0.08 m/s
  CHECK(world.humanoid().active_command() == ir::HumanoidCommand::kWalkForward);
  const double walked = world.T_world_humanoid().x_m - start.x_m;
  DOUBLES_EQUAL(0.08 * 2.4, walked, 0.01);

  CHECK(link.request(ir::HumanoidCommand::kTurnLeft));
  CHECK(world.wait_ir_commands(3, 5000));
  const double yaw0 = world.T_world_humanoid().yaw_rad;
  const double x0 = world.T_world_humanoid().x_m;
  world.step(2.1);  // 0.1 s latency, then 2 s at 0.35 rad/s (5 % rate scatter)
  DOUBLES_EQUAL(0.7, world.T_world_humanoid().yaw_rad - yaw0, 0.05);
  // Walking on during the 0.1 s latency (8 mm), then turning on the spot.
  DOUBLES_EQUAL(x0 + 0.008, world.T_world_humanoid().x_m, 0.002);

  CHECK(link.request(ir::HumanoidCommand::kStop));
  CHECK(world.wait_ir_commands(4, 5000));
  world.step(0.2);
  const coopnav::Pose2D stopped = world.T_world_humanoid();
  world.step(1.0);
  DOUBLES_EQUAL(stopped.x_m, world.T_world_humanoid().x_m, 1e-12);
  DOUBLES_EQUAL(stopped.yaw_rad, world.T_world_humanoid().yaw_rad, 1e-12);
  // The client counts a command when it has read the server's reply, on its
  // own thread: wait for that (at most 5 s, serving the world meanwhile)
  // rather than assume it happened while the world stepped.
  for (int i = 0; i < 1000 && link.status().commands_sent < 4; ++i) world.wait_ir_commands(5, 5);
  LONGS_EQUAL(4, static_cast<long>(link.status().commands_sent));
}

TEST(WorldIrTrans, AnUnknownCommandIsRefusedAndLeavesTheHumanoidAlone) {
  sim::SimWorld world(sim::test::world_scenario(), 21);
  const std::string reply = raw_request(world.irtrans_port(), world, "Asnd robosapien,moonwalk\n");
  CHECK_TRUE(reply.find("RESULT ERROR") != std::string::npos);
  LONGS_EQUAL(0, static_cast<long>(world.ir_commands_received()));
  world.step(1.0);
  CHECK(world.humanoid().active_command() == ir::HumanoidCommand::kStop);
  DOUBLES_EQUAL(sim::test::world_scenario().world.humanoid.start.x_m, world.T_world_humanoid().x_m, 1e-12);
  const std::string ok = raw_request(world.irtrans_port(), world, "Asnd robosapien,walk_backward\n");
  CHECK_TRUE(ok.find("RESULT OK") != std::string::npos);
  world.step(1.0);
  CHECK(world.humanoid().active_command() == ir::HumanoidCommand::kWalkBackward);
  CHECK(world.T_world_humanoid().x_m < sim::test::world_scenario().world.humanoid.start.x_m - 0.04);
}

TEST(WorldIrTrans, WaitingForCommandsTimesOutWhenNoneCome) {
  sim::SimWorld world(sim::test::world_scenario(), 21);
  CHECK_FALSE(world.wait_ir_commands(1, 50));
  LONGS_EQUAL(0, static_cast<long>(world.time_ns()));  // waiting does not advance simulated time
}
