// World simulator: the real board cores on the in-process bus drive the true
// robot and the pan-tilt head; odometry and heartbeats come back to the host.
#include <cmath>
#include <cstdint>

#include <CppUTest/TestHarness.h>

#include "allocation_counter.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/sim/world.hpp"
#include "world_test_support.hpp"

using coopnav::CanFrame;
using coopnav::CanStatus;
namespace proto = coopnav::proto;
namespace sim = coopnav::sim;

namespace {

sim::SimWorldOptions no_ir() {
  sim::SimWorldOptions o;
  o.irtrans = false;
  return o;
}

// Frames the host received, by kind and node.
struct HostInbox {
  int odometry[3] = {0, 0, 0};
  int heartbeats[4] = {0, 0, 0, 0};
  int pan_tilt_status = 0;
  proto::WheelOdometry last_odometry[3] = {};
  std::uint64_t last_timestamp_ns = 0;

  void drain(coopnav::CanPort& port) {
    CanFrame frame;
    while (port.receive(frame, 0) == CanStatus::kOk) {
      last_timestamp_ns = frame.timestamp_ns;
      std::uint8_t node = 0;
      proto::WheelOdometry odo;
      proto::Heartbeat hb;
      proto::PanTiltStatus pts;
      if (proto::decode(frame, odo, node) == proto::DecodeStatus::kOk) {
        ++odometry[node];
        last_odometry[node] = odo;
      } else if (proto::decode(frame, hb, node) == proto::DecodeStatus::kOk) {
        ++heartbeats[node];
      } else if (proto::decode(frame, pts) == proto::DecodeStatus::kOk) {
        ++pan_tilt_status;
      }
    }
  }
};

// Commands both wheels every 20 ms (the host loop's period) for `seconds`.
void drive(sim::SimWorld& world, float left_rad_s, float right_rad_s, double seconds, HostInbox& inbox,
           std::uint8_t& counter) {
  const int cycles = static_cast<int>(std::lround(seconds / 0.02));
  for (int i = 0; i < cycles; ++i) {
    CHECK(sim::test::send_wheel_velocity(world.host_bus_node(), proto::kNodeWheelL, left_rad_s, counter));
    CHECK(sim::test::send_wheel_velocity(world.host_bus_node(), proto::kNodeWheelR, right_rad_s, counter));
    ++counter;
    world.step(0.02);
    inbox.drain(world.host_bus_node());
  }
}

// Steps without commands, reading the bus every 20 ms like the host loop (the
// host node's queue holds 256 frames, less than a second of traffic).
void listen(sim::SimWorld& world, double seconds, HostInbox& inbox) {
  const int cycles = static_cast<int>(std::lround(seconds / 0.02));
  for (int i = 0; i < cycles; ++i) {
    world.step(0.02);
    inbox.drain(world.host_bus_node());
  }
}

}  // namespace

TEST_GROUP(WorldBoards){};

TEST(WorldBoards, EqualWheelCommandsOverCanDriveTheRobotStraightByTheWheelTravel) {
  sim::SimWorld world(sim::test::world_scenario(), 11, no_ir());
  const coopnav::Pose2D start = world.T_world_robot();
  HostInbox inbox;
  std::uint8_t counter = 0;
  drive(world, 6.0F, 6.0F, 2.0, inbox, counter);
  // The PI loops in the cores track the command on the motor plants.
  DOUBLES_EQUAL(6.0, world.wheel_left().wheel_velocity_rad_s(), 0.12);
  DOUBLES_EQUAL(6.0, world.wheel_right().wheel_velocity_rad_s(), 0.12);
  CHECK(world.wheel_left().core().state() == coopnav::firmware::BoardState::kRunning);
  // Straight ahead by r * wheel angle (Eq. 3.9 with equal wheels), no turn.
  const double r = world.robot().geometry().wheel_radius_left_m;
  const double travel_m = r * 0.5 * (world.wheel_left().wheel_angle_rad() + world.wheel_right().wheel_angle_rad());
  CHECK(travel_m > 0.3);  // ~0.18 m/s for ~1.9 s after the spin-up
  DOUBLES_EQUAL(start.x_m + travel_m, world.T_world_robot().x_m, 1e-9);
  DOUBLES_EQUAL(start.y_m, world.T_world_robot().y_m, 1e-9);
  DOUBLES_EQUAL(start.yaw_rad, world.T_world_robot().yaw_rad, 1e-12);
  DOUBLES_EQUAL(2.0, world.time_s(), 1e-12);
}

TEST(WorldBoards, OppositeWheelsTurnTheRobotWithTheTrueRadiiAndBaseline) {
  // Right wheel 2 % large, left 1 % small, baseline 3 % wide: the truth, not the nominal geometry.
  sim::SimWorld world(sim::test::world_scenario(0.02, -0.01, 0.03), 11, no_ir());
  const coopnav::Pose2D start = world.T_world_robot();
  HostInbox inbox;
  std::uint8_t counter = 0;
  drive(world, -4.0F, 4.0F, 1.0, inbox, counter);
  const coopnav::estimation::DiffDriveGeometry g = world.robot().geometry();
  DOUBLES_EQUAL(0.03 * 1.02, g.wheel_radius_right_m, 1e-15);
  DOUBLES_EQUAL(0.03 * 0.99, g.wheel_radius_left_m, 1e-15);
  DOUBLES_EQUAL(0.25 * 1.03, g.baseline_m, 1e-15);
  const double theta_r = world.wheel_right().wheel_angle_rad(), theta_l = world.wheel_left().wheel_angle_rad();
  CHECK(theta_r > 3.0);
  CHECK(theta_l < -3.0);
  // Eq. 3.9 summed over the ticks: the yaw change is linear in the wheel angles.
  const double expected_yaw = (g.wheel_radius_right_m * theta_r - g.wheel_radius_left_m * theta_l) / g.baseline_m;
  DOUBLES_EQUAL(coopnav::wrap_angle(start.yaw_rad + expected_yaw), world.T_world_robot().yaw_rad, 1e-9);
  const double nominal_yaw = 0.03 * (theta_r - theta_l) / 0.25;
  CHECK(std::abs(nominal_yaw - expected_yaw) > 0.01);
  // Unequal radii: the centre creeps along the arc, by at most (r_R θ_R + r_L θ_L) / 2.
  const double creep_m = std::abs(g.wheel_radius_right_m * theta_r + g.wheel_radius_left_m * theta_l) / 2.0;
  const double moved_m = std::hypot(world.T_world_robot().x_m - start.x_m, world.T_world_robot().y_m - start.y_m);
  CHECK(moved_m <= creep_m + 1e-9);
  CHECK(moved_m > 0.5 * creep_m);
}

TEST(WorldBoards, OdometryFramesReportThePlantEncoderAtTheirCycleRate) {
  sim::SimWorld world(sim::test::world_scenario(), 3, no_ir());
  HostInbox inbox;
  std::uint8_t counter = 0;
  drive(world, 5.0F, -3.0F, 1.0, inbox, counter);
  drive(world, 0.0F, 0.0F, 1.0, inbox, counter);  // stop: the count settles
  // 100 Hz each (state changes add a frame each: IDLE -> RUNNING).
  CHECK(inbox.odometry[1] >= 199 && inbox.odometry[1] <= 203);
  CHECK(inbox.odometry[2] >= 199 && inbox.odometry[2] <= 203);
  const double cpr = 2048.0;
  const double left_counts = world.wheel_left().wheel_angle_rad() * cpr / (2.0 * coopnav::kPi);
  const double right_counts = world.wheel_right().wheel_angle_rad() * cpr / (2.0 * coopnav::kPi);
  CHECK(left_counts > 1000.0);
  CHECK(right_counts < -600.0);
  DOUBLES_EQUAL(left_counts, inbox.last_odometry[1].encoder_count, 1.5);
  DOUBLES_EQUAL(right_counts, inbox.last_odometry[2].encoder_count, 1.5);
  // Stamped with simulated time: the last frame is at most one odometry period old.
  CHECK(inbox.last_timestamp_ns <= world.time_ns());
  CHECK(inbox.last_timestamp_ns + 10'000'000 >= world.time_ns());
}

TEST(WorldBoards, TheCommandWatchdogStopsTheRobotWhenTheHostFallsSilent) {
  sim::SimWorld world(sim::test::world_scenario(), 5, no_ir());
  HostInbox inbox;
  std::uint8_t counter = 0;
  drive(world, 6.0F, 6.0F, 1.0, inbox, counter);
  CHECK(world.wheel_left().wheel_velocity_rad_s() > 5.5);
  world.step(1.0);  // no commands
  CHECK(world.wheel_left().core().state() == coopnav::firmware::BoardState::kTimeout);
  DOUBLES_EQUAL(0.0, world.wheel_left().wheel_velocity_rad_s(), 1e-9);
  DOUBLES_EQUAL(0.0, world.wheel_right().wheel_velocity_rad_s(), 1e-9);
  const double x = world.T_world_robot().x_m;
  world.step(0.5);
  DOUBLES_EQUAL(x, world.T_world_robot().x_m, 1e-12);
}

TEST(WorldBoards, PanTiltCommandsPointTheMarkerCamera) {
  sim::SimWorld world(sim::test::world_scenario(), 5, no_ir());
  const Eigen::Vector3d axis0 = world.T_world_marker_camera().linear().col(2);
  DOUBLES_EQUAL(1.0, axis0.x(), 1e-12);  // head at park (0, 0): straight ahead, level
  for (int i = 0; i < 50; ++i) {
    CHECK(sim::test::send_pan_tilt(world.host_bus_node(), 0.5F, 0.3F));
    world.step(0.02);
  }
  // The servo plants follow the core's slew-limited angle (2 rad/s): there after 1 s.
  DOUBLES_EQUAL(0.5, world.pan_rad(), 1e-3);
  DOUBLES_EQUAL(0.3, world.tilt_rad(), 1e-3);
  DOUBLES_EQUAL(world.pan_tilt().core().current_rad(0), world.pan_rad(), 1e-3);
  DOUBLES_EQUAL(world.pan_tilt().core().current_rad(1), world.tilt_rad(), 1e-3);
  // Optical axis: yawed left by the pan (robot yaw 0), pitched down by the tilt.
  const Eigen::Vector3d axis = world.T_world_marker_camera().linear().col(2);
  DOUBLES_EQUAL(0.5, std::atan2(axis.y(), axis.x()), 2e-3);
  DOUBLES_EQUAL(-0.3, std::asin(axis.z()), 2e-3);
  // Image x points to the right of the view (-y of the head): right-handed, no mirror.
  CHECK(world.T_world_marker_camera().linear().determinant() > 0.999);
}

TEST(WorldBoards, ASilentBoardIsVisibleAsMissingHeartbeats) {
  sim::SimWorld world(sim::test::world_scenario(), 5, no_ir());
  HostInbox before;
  listen(world, 1.0, before);
  for (int node = 1; node <= 3; ++node) CHECK(before.heartbeats[node] >= 9 && before.heartbeats[node] <= 11);

  world.wheel_right().set_powered(false);
  HostInbox silent;
  listen(world, 1.0, silent);
  LONGS_EQUAL(0, silent.heartbeats[2]);
  LONGS_EQUAL(0, silent.odometry[2]);
  CHECK(silent.heartbeats[1] >= 9 && silent.heartbeats[1] <= 11);
  CHECK(silent.heartbeats[3] >= 9 && silent.heartbeats[3] <= 11);
  CHECK(silent.odometry[1] >= 99);

  world.wheel_right().set_powered(true);  // a reboot
  LONGS_EQUAL(2, world.wheel_right().boots());
  HostInbox again;
  listen(world, 1.0, again);
  CHECK(again.heartbeats[2] >= 9 && again.heartbeats[2] <= 11);
  LONGS_EQUAL(0, static_cast<long>(world.host_bus_node().counters().rx_dropped));
}

TEST(WorldBoards, APoweredOffWheelCoastsAndTheRobotTurnsTowardsIt) {
  sim::SimWorld world(sim::test::world_scenario(), 5, no_ir());
  HostInbox inbox;
  std::uint8_t counter = 0;
  drive(world, 6.0F, 6.0F, 1.0, inbox, counter);
  world.wheel_left().set_powered(false);
  drive(world, 6.0F, 6.0F, 1.0, inbox, counter);
  DOUBLES_EQUAL(0.0, world.wheel_left().wheel_velocity_rad_s(), 1e-9);  // friction stopped it
  CHECK(world.wheel_right().wheel_velocity_rad_s() > 5.5);
  CHECK(world.T_world_robot().yaw_rad > 0.2);  // left wheel stopped: turns left (CCW)
}

TEST(WorldBoards, SteppingDoesNotAllocate) {
  sim::SimWorld world(sim::test::world_scenario(0.01, -0.01, 0.02, 0.02), 5);  // IRTrans server on
  HostInbox inbox;
  std::uint8_t counter = 0;
  drive(world, 3.0F, 4.0F, 0.2, inbox, counter);  // warm-up
  CHECK(coopnav::test::allocation_counting_available());
  coopnav::test::CountAllocations count;
  for (int i = 0; i < 50; ++i) {  // 1 s: boards, plants, bus, IR poll, robot, humanoid
    sim::test::send_wheel_velocity(world.host_bus_node(), proto::kNodeWheelL, 3.0F, counter);
    sim::test::send_wheel_velocity(world.host_bus_node(), proto::kNodeWheelR, 4.0F, counter);
    sim::test::send_pan_tilt(world.host_bus_node(), 0.2F, 0.1F);
    ++counter;
    world.step(0.02);
    CanFrame frame;
    while (world.host_bus_node().receive(frame, 0) == CanStatus::kOk) {
    }
  }
  const coopnav::test::AllocationCounts counts = count.stop();
  LONGS_EQUAL(0, static_cast<long>(counts.total()));
  CHECK(world.T_world_robot().x_m > 0.15);  // it did move
}
