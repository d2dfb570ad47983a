// The main job's driver beyond the goals: lock-step determinism, the loop
// thread's freedom from allocation, and the failure behaviour (docs/mission.md,
// "Safety").
#include <CppUTest/TestHarness.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "allocation_counter.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/ir/tcp.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/navigation/follower.hpp"
#include "mission_test_support.hpp"

using namespace coopnav;
using namespace coopnav::sim;

TEST_GROUP(MissionRuns){};

// Same scenario and seed: bit-identical records (truth, estimates, commands).
TEST(MissionRuns, LockStepIsDeterministic) {
  const WorldScenario ws = mission_test::short_straight(0.6);
  const loop::HostConfig base = mission_test::sim_config();
  MissionRunOptions o;
  o.seed = 3;
  const telemetry::MissionRecord a = run_mission(ws, base, o);
  const telemetry::MissionRecord b = run_mission(ws, base, o);
  CHECK_TRUE(a.summary.mission_completed);
  CHECK(a.samples.size() > 500);
  LONGS_EQUAL(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    const telemetry::MissionSample& x = a.samples[i];
    const telemetry::MissionSample& y = b.samples[i];
    CHECK(std::memcmp(&x.robot_true, &y.robot_true, sizeof x.robot_true) == 0);
    CHECK(std::memcmp(&x.robot_estimate, &y.robot_estimate, sizeof x.robot_estimate) == 0);
    CHECK(std::memcmp(&x.humanoid_true, &y.humanoid_true, sizeof x.humanoid_true) == 0);
    CHECK(std::memcmp(&x.humanoid_estimate, &y.humanoid_estimate, sizeof x.humanoid_estimate) == 0);
    LONGS_EQUAL(x.humanoid_command, y.humanoid_command);
  }
  LONGS_EQUAL(a.summary.ir_commands_sent, b.summary.ir_commands_sent);
  // Another seed gives another run (the seed reaches the world).
  o.seed = 4;
  const telemetry::MissionRecord c = run_mission(ws, base, o);
  CHECK(c.samples.size() != a.samples.size() ||
        std::memcmp(&c.samples.back().humanoid_true, &a.samples.back().humanoid_true, sizeof(coopnav::Pose2D)) != 0);
}

// The loop thread's freedom from allocation: >= 1,000 cycles of the full
// loop (CAN, SLAM with the lens's undistortion, marker, P4P, navigation with
// a curve and its repositioning plan, IR ring, telemetry) after warm-up, zero
// heap calls from the loop thread, Eigen's runtime check on where the build has it.
TEST(MissionRuns, TheLoopThreadDoesNotAllocateAfterWarmUp) {
  CHECK_TRUE(coopnav::test::allocation_counting_available());
  const WorldScenario ws = mission_test::short_curve("curve90-lens");
  CHECK(ws.scenario.camera_floor.k1 != 0.0);
  constexpr std::uint64_t kWarmUp = 100;
  std::atomic<std::uint64_t> counted_cycles{0}, allocations{0}, frees{0};
  MissionRunOptions o;
  o.on_loop_thread = [&](std::uint64_t index) {
    if (index == kWarmUp) {
#ifdef EIGEN_RUNTIME_NO_MALLOC
      Eigen::internal::set_is_malloc_allowed(false);
#endif
      coopnav::test::start_counting_allocations();
    } else if (index == kLoopThreadEnded) {
      const coopnav::test::AllocationCounts c = coopnav::test::stop_counting_allocations();
#ifdef EIGEN_RUNTIME_NO_MALLOC
      Eigen::internal::set_is_malloc_allowed(true);
#endif
      allocations = c.allocations;
      frees = c.frees;
    } else if (index > kWarmUp) {
      counted_cycles = index - kWarmUp;
    }
  };
  const telemetry::MissionRecord r = run_mission(ws, mission_test::sim_config(), o);
  CHECK_TRUE(r.summary.mission_completed);
  CHECK(counted_cycles.load() >= 1000);
  LONGS_EQUAL(0, allocations.load());
  LONGS_EQUAL(0, frees.load());
  CHECK(r.summary.landmarks > 0);  // the SLAM part ran
  CHECK(r.summary.ir_commands_sent > 1);
  bool planned = false;  // a repositioning plan was made and driven inside the counted span
  for (const telemetry::MissionSample& s : r.samples)
    planned = planned || s.follower_mode == static_cast<int>(navigation::FollowerMode::kRepositioning);
  CHECK_TRUE(planned);
  CHECK(r.summary.path.robot_reversing_distance_m + r.summary.path.robot_distance_m > 0.5);
}

// A closed local port: the start-up fails with the address in the message.
TEST(MissionRuns, IrServerUnreachableAtStartIsAClearError) {
  std::uint16_t closed_port = 0;
  {
    ir::TcpResult l = ir::tcp_listen_loopback(0, closed_port);
    CHECK_TRUE(l.fd.valid());
  }  // closed again: nothing listens there now
  MissionRunOptions o;
  o.ir_port_override = closed_port;
  try {
    run_mission(mission_test::short_straight(0.5), mission_test::sim_config(), o);
    FAIL("run_mission did not throw");
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    CHECK_TEXT(m.find("127.0.0.1:" + std::to_string(closed_port)) != std::string::npos, m.c_str());
  }
}

// The server goes away for 3 s mid-mission: the link reconnects, the
// humanoid was treated as stopped meanwhile, the mission resumes and ends.
TEST(MissionRuns, IrServerLostBrieflyTheMissionResumes) {
  double stood_from_s = -1.0, moved_while_away_m = 0.0;
  coopnav::Pose2D at_loss{};
  MissionRunOptions o;
  o.on_cycle = [&](SimWorld& w, double t) {
    if (t >= 6.0 && stood_from_s < 0) {
      CHECK_TRUE(w.set_irtrans_available(false));
      stood_from_s = t;
      at_loss = w.T_world_humanoid();
    }
    if (stood_from_s > 0 && t < 9.0 && t > stood_from_s + 0.5) {
      // The humanoid obeys its last command; the host sends none (it cannot):
      // what matters is that the mission logic did not advance. Recorded below.
      moved_while_away_m = std::hypot(w.T_world_humanoid().x_m - at_loss.x_m, w.T_world_humanoid().y_m - at_loss.y_m);
    }
    if (t >= 9.0) w.set_irtrans_available(true);
  };
  const telemetry::MissionRecord r = run_mission(mission_test::short_straight(1.0), mission_test::sim_config(), o);
  CHECK_TRUE(r.summary.mission_completed);
  CHECK(stood_from_s > 0);
  // Disconnected cycles are in the record: the IR link was seen down and up again.
  bool saw_down = false;
  for (const telemetry::MissionSample& s : r.samples) {
    if (s.t_s > 6.2 && s.t_s < 8.8 && s.humanoid_command == static_cast<int>(ir::HumanoidCommand::kStop))
      saw_down = true;
  }
  CHECK_TRUE(saw_down);
  CHECK(moved_while_away_m < 1.0);
}

// Away for longer than ir.server_lost_abort: abort with that reason.
TEST(MissionRuns, IrServerLostForGoodAbortsWithAMessage) {
  loop::HostConfig base = mission_test::sim_config();
  base.ir.server_lost_abort_ns = 2'000'000'000;
  MissionRunOptions o;
  o.on_cycle = [](SimWorld& w, double t) {
    if (t >= 4.0) w.set_irtrans_available(false);
  };
  const telemetry::MissionRecord r = run_mission(mission_test::short_straight(3.0), base, o);
  CHECK_FALSE(r.summary.mission_completed);
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kIrServerLost), r.summary.abort_reason.c_str());
  CHECK(r.summary.duration_s > 6.0 && r.summary.duration_s < 9.0);  // 4 s + a reconnect timeout + 2 s
}

// A wheel board goes silent: emergency stop on the bus within the heartbeat
// timeout, humanoid stop, abort with the reason.
TEST(MissionRuns, SilentWheelBoardGivesEmergencyStopAndAbort) {
  double off_at_s = -1.0;
  bool right_board_estop = false;
  MissionRunOptions o;
  o.on_cycle = [&](SimWorld& w, double t) {
    if (t >= 5.0 && off_at_s < 0) {
      w.wheel_left().set_powered(false);
      off_at_s = t;
    }
    if (w.wheel_right().core().state() == proto::BoardState::kEstop) right_board_estop = true;
  };
  const telemetry::MissionRecord r = run_mission(mission_test::short_straight(3.0), mission_test::sim_config(), o);
  CHECK_FALSE(r.summary.mission_completed);
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kWheelBoardSilent), r.summary.abort_reason.c_str());
  CHECK_TRUE(right_board_estop);  // the EMERGENCY_STOP frame reached the other board
  // Heartbeats come at 10 Hz: silence is detected 0.3–0.45 s after the power went.
  const double abort_t = r.summary.duration_s - loop::kStopCyclesAfterEnd * 0.02;
  CHECK(abort_t - off_at_s > 0.29 && abort_t - off_at_s < 0.5);
  CHECK(r.samples.back().humanoid_command == static_cast<int>(ir::HumanoidCommand::kStop));
}

// The humanoid stands behind the robot: the marker is never seen; abort after
// the search timeout, and the robot never drove.
TEST(MissionRuns, MarkerNeverFoundAbortsWithoutMoving) {
  WorldScenario ws = mission_test::short_straight(1.0);
  ws.world.humanoid.start = {-1.5, 0.0, 3.14159};
  loop::HostConfig base = mission_test::sim_config();
  base.mission.marker_search_timeout_ns = 3'000'000'000;
  const telemetry::MissionRecord r = run_mission(ws, base, MissionRunOptions{});
  CHECK_FALSE(r.summary.mission_completed);
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kMarkerNeverFound), r.summary.abort_reason.c_str());
  double moved = 0.0;
  for (const telemetry::MissionSample& s : r.samples)
    moved = std::max(moved, std::hypot(s.robot_true.x_m, s.robot_true.y_m));
  CHECK(moved < 0.01);
  CHECK(r.summary.duration_s > 3.0 && r.summary.duration_s < 4.0);
}

// The cameras stop delivering for 4 s mid-run: the marker counts as lost
// (the humanoid is stopped: it walks no further meanwhile), no floor update
// is made, and when the frames come back the mission resumes and completes.
TEST(MissionRuns, FramesThatStopArrivingStopTheHumanoidAndTheMissionResumes) {
  MissionRunOptions o;
  o.frames_stop_s = 10.0;
  o.frames_resume_s = 14.0;
  o.record_every_cycles = 1;
  const telemetry::MissionRecord r = run_mission(mission_test::short_straight(1.0), mission_test::sim_config(), o);
  CHECK_TRUE(r.summary.mission_completed);
  CHECK(r.summary.marker_lost_max_s >= 3.5);  // the gap is seen as a lost marker
  // The humanoid stands still in the second half of the gap (after the host
  // gave up on the marker and its stop reached it).
  double at_12 = -1.0, at_14 = -1.0;
  for (const telemetry::MissionSample& s : r.samples) {
    const double t = s.t_s;
    if (at_12 < 0.0 && t >= 12.0) at_12 = s.humanoid_true.x_m;
    if (at_14 < 0.0 && t >= 14.0) at_14 = s.humanoid_true.x_m;
  }
  CHECK(at_12 > 0.0 && at_14 > 0.0);
  DOUBLES_EQUAL(at_12, at_14, 0.01);
}

namespace {

// The robot is on a planned path: off the start line and its wheels commanded.
bool on_a_plan(SimWorld& w) {
  return std::abs(w.T_world_robot().y_m) > 0.05 && std::abs(w.wheel_left().core().target_rad_s()) > 1.0F;
}

}  // namespace

// The operator stops the mission while the robot drives its plan: the
// wheels are commanded zero by the next cycle, whatever the plan wanted.
TEST(MissionRuns, AnOperatorStopEndsAPlanAtOnce) {
  std::atomic<bool> stop{false};
  int calls_since_stop = -1;
  float left_after = 1.0F, right_after = 1.0F;
  MissionRunOptions o;
  o.stop_requested = &stop;
  o.on_cycle = [&](SimWorld& w, double) {
    if (calls_since_stop < 0 && on_a_plan(w)) {
      stop.store(true);
      calls_since_stop = 0;
    } else if (calls_since_stop >= 0 && ++calls_since_stop == 2) {
      // The loop saw the stop in the cycle after it was set, and sent zero then.
      left_after = w.wheel_left().core().target_rad_s();
      right_after = w.wheel_right().core().target_rad_s();
    }
  };
  const telemetry::MissionRecord r = run_mission(mission_test::short_curve(), mission_test::sim_config(), o);
  CHECK(calls_since_stop >= 2);  // a plan was under way and was stopped
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kOperatorStop), r.summary.abort_reason.c_str());
  DOUBLES_EQUAL(0.0, left_after, 1e-9);
  DOUBLES_EQUAL(0.0, right_after, 1e-9);
}

// A wheel board dies while the robot drives its plan: emergency stop, and
// the other wheel is commanded zero within the heartbeat timeout.
TEST(MissionRuns, AnEmergencyStopEndsAPlanAtOnce) {
  double off_at_s = -1.0, zero_at_s = -1.0;
  MissionRunOptions o;
  o.on_cycle = [&](SimWorld& w, double t) {
    if (off_at_s < 0 && on_a_plan(w)) {
      w.wheel_left().set_powered(false);
      off_at_s = t;
    }
    // The other wheel stops: its board in EMERGENCY_STOP, or commanded zero.
    const firmware::WheelBoard& right = w.wheel_right().core();
    if (off_at_s >= 0 && zero_at_s < 0 && (right.state() == proto::BoardState::kEstop || right.target_rad_s() == 0.0F))
      zero_at_s = t;
  };
  const telemetry::MissionRecord r = run_mission(mission_test::short_curve(), mission_test::sim_config(), o);
  CHECK(off_at_s > 0.0);
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kWheelBoardSilent), r.summary.abort_reason.c_str());
  CHECK(zero_at_s > 0.0);
  CHECK(zero_at_s - off_at_s < 0.5);  // heartbeat timeout 0.3 s + heartbeat period 0.1 s + a cycle
}

// No pose that sees the marker can be reached without touching a box (a
// flat box covering the floor all round the humanoid, just clear of the
// robot): the humanoid stays stopped, the robot stays put, and after
// mission.reposition_timeout the mission aborts saying so.
TEST(MissionRuns, AnUnreachablePoseHoldsStillThenAbortsWithAMessage) {
  WorldScenario ws = mission_test::short_straight(1.0);
  ws.world.obstacles = {{1.975, 0.0, 0.0, 3.25, 4.0, 0.01, 0.6}};  // x 0.35 .. 3.6, y -2 .. 2, 1 cm high
  loop::HostConfig base = mission_test::sim_config();
  base.mission.reposition_timeout_ns = 3'000'000'000;
  const telemetry::MissionRecord r = run_mission(ws, base, MissionRunOptions{});
  CHECK_FALSE(r.summary.mission_completed);
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kNoReachablePose), r.summary.abort_reason.c_str());
  CHECK(std::strstr(r.summary.abort_reason.c_str(), "reposition_timeout") != nullptr);
  double moved = 0.0, humanoid_moved = 0.0;
  for (const telemetry::MissionSample& s : r.samples) {
    moved = std::max(moved, std::hypot(s.robot_true.x_m, s.robot_true.y_m));
    humanoid_moved = std::max(humanoid_moved, std::hypot(s.humanoid_true.x_m - 1.2, s.humanoid_true.y_m));
  }
  CHECK(moved < 0.08);  // it never drove into the box (its first 5 cm were clear)
  CHECK(r.summary.robot_min_obstacle_clearance_m > 0.0);
  CHECK(humanoid_moved < 0.20);  // it stood (a first step may have begun)
  CHECK(r.samples.back().humanoid_command == static_cast<int>(ir::HumanoidCommand::kStop));
}

// The marker vanishes (the head is turned away behind the loop's back) while
// the robot drives a plan from where the marker should be in view: once the
// loop has gone ir.tracking_lost_stop without a marker, the plan ends in
// that cycle and the wheels stay commanded zero; nothing else aborts.
TEST(MissionRuns, AMarkerLostWhereItShouldBeSeenEndsThePlanAtOnce) {
  std::atomic<bool> stop{false};
  double hidden_at_s = -1.0, zero_at_s = -1.0;
  bool moved_after_zero = false;
  MissionRunOptions o;
  o.stop_requested = &stop;
  o.on_cycle = [&](SimWorld& w, double t) {
    const coopnav::Pose2D R = w.T_world_robot(), H = w.T_world_humanoid();
    const double bearing = wrap_angle(std::atan2(H.y_m - R.y_m, H.x_m - R.x_m) - R.yaw_rad);
    const double theta = navigation::viewing_angle(H, R.x_m, R.y_m);
    if (hidden_at_s < 0 && on_a_plan(w) && theta >= deg_to_rad(60) && std::abs(bearing) <= deg_to_rad(70)) {
      w.set_head_angles(bearing + kPi, 0.3);  // looking the other way from now on
      hidden_at_s = t;
    }
    const bool zero = w.wheel_left().core().target_rad_s() == 0.0F && w.wheel_right().core().target_rad_s() == 0.0F;
    if (hidden_at_s >= 0 && zero_at_s < 0 && zero) zero_at_s = t;
    if (zero_at_s >= 0 && !zero) moved_after_zero = true;
    if (zero_at_s >= 0 && t > zero_at_s + 3.0) stop.store(true);
  };
  const telemetry::MissionRecord r = run_mission(mission_test::short_curve(), mission_test::sim_config(), o);
  CHECK(hidden_at_s > 0.0);  // it happened during a plan
  CHECK(zero_at_s > 0.0);
  // ir.tracking_lost_stop (0.5 s) after the last frame with the marker, and the cycle that sees it.
  CHECK(zero_at_s - hidden_at_s <= 0.5 + 0.1);
  CHECK_FALSE(moved_after_zero);  // and it did not drive on
  STRCMP_EQUAL(loop::to_string(loop::AbortReason::kOperatorStop), r.summary.abort_reason.c_str());
}
