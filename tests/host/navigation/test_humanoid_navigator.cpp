#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/humanoid_navigator.hpp"

using coopnav::deg_to_rad;
using coopnav::Pose2D;
using coopnav::ir::HumanoidCommand;
using namespace coopnav::navigation;

namespace {
// A path along +x; the reference P_F at (x, 0).
PathReference along_x(double x) { return {x, 0.0, 0.0}; }
}  // namespace

TEST_GROUP(HumanoidNavigator) {
  // The thresholds these tests were written for (v 20°, v_done 5°), stated
  // here so that a change of the defaults does not silently change them.
  HumanoidNavigatorParams params{.turn_start_rad = 0.35, .turn_done_rad = 0.09};
  HumanoidNavigator nav{params};
};

TEST(HumanoidNavigator, GridCellsFollowFigure46) {
  const PathReference r = along_x(0.0);
  LONGS_EQUAL(5, HumanoidNavigator::grid_cell(0.0, 0.0, r, 0.1));
  LONGS_EQUAL(1, HumanoidNavigator::grid_cell(0.5, 0.5, r, 0.1));    // ahead, left
  LONGS_EQUAL(9, HumanoidNavigator::grid_cell(-0.5, -0.5, r, 0.1));  // behind, right
  LONGS_EQUAL(6, HumanoidNavigator::grid_cell(-0.5, 0.0, r, 0.1));   // behind, on the path
  LONGS_EQUAL(8, HumanoidNavigator::grid_cell(0.0, -0.5, r, 0.1));   // at, right
}

TEST(HumanoidNavigator, WalksTowardsAReferenceStraightAhead) {
  const NavigatorDecision d = nav.update({0, 0, 0}, along_x(0.5));
  CHECK(d.command == HumanoidCommand::kWalkForward);
  DOUBLES_EQUAL(0.5, d.e_m, 1e-12);
  LONGS_EQUAL(6, d.grid_cell);
}

TEST(HumanoidNavigator, StopsAndTurnsTowardsAReferenceOffToTheSide) {
  // Reference 0.5 m ahead, humanoid facing 60° to the right of it.
  const NavigatorDecision d = nav.update({0, 0, deg_to_rad(-60)}, along_x(0.5));
  CHECK(d.command == HumanoidCommand::kTurnLeft);
  const NavigatorDecision r = nav.update({0, 0, deg_to_rad(60)}, along_x(0.5));
  CHECK(r.command == HumanoidCommand::kTurnRight);
}

TEST(HumanoidNavigator, KeepsTurningUntilAlphaIsNearlyZeroThenWalks) {
  nav.update({0, 0, deg_to_rad(-60)}, along_x(0.5));
  CHECK(nav.update({0, 0, deg_to_rad(-10)}, along_x(0.5)).command ==
        HumanoidCommand::kTurnLeft);  // inside v, outside v_done
  CHECK(nav.update({0, 0, deg_to_rad(-3)}, along_x(0.5)).command == HumanoidCommand::kWalkForward);
}

TEST(HumanoidNavigator, ASmallHeadingErrorWhileWalkingDoesNotInterruptTheWalk) {
  nav.update({0, 0, 0}, along_x(0.5));
  CHECK(nav.update({0, 0, deg_to_rad(15)}, along_x(0.5)).command == HumanoidCommand::kWalkForward);
  CHECK(nav.update({0, 0, deg_to_rad(-15)}, along_x(0.5)).command == HumanoidCommand::kWalkForward);
}

TEST(HumanoidNavigator, DistanceHysteresisKeepsTheCommandFromChattering) {
  // Stopped at 0.07 m (between l_done and l): stays stopped.
  CHECK(nav.update({0, 0, 0}, along_x(0.07)).command == HumanoidCommand::kStop);
  // Walking at 0.07 m: keeps walking until l_done.
  nav.update({0, 0, 0}, along_x(0.5));
  CHECK(nav.update({0, 0, 0}, along_x(0.07)).command == HumanoidCommand::kWalkForward);
  CHECK(nav.update({0, 0, 0}, along_x(0.03)).command == HumanoidCommand::kStop);
}

TEST(HumanoidNavigator, WaitsWhenAheadOfTheReferenceRatherThanTurningRound) {
  const NavigatorDecision d = nav.update({0.5, 0, 0}, along_x(0.0));
  CHECK(d.command == HumanoidCommand::kStop);
  LONGS_EQUAL(4, d.grid_cell);
}

TEST(HumanoidNavigator, TurnToReachesAHeadingWithHysteresis) {
  CHECK(nav.turn_to({0, 0, 0}, deg_to_rad(45)).command == HumanoidCommand::kTurnLeft);
  CHECK(nav.turn_to({0, 0, deg_to_rad(38)}, deg_to_rad(45)).command == HumanoidCommand::kTurnLeft);
  CHECK(nav.turn_to({0, 0, deg_to_rad(42)}, deg_to_rad(45)).command == HumanoidCommand::kStop);
  // Standing 6° off (inside 1.5 v_done): stays standing.
  CHECK(nav.turn_to({0, 0, deg_to_rad(39)}, deg_to_rad(45)).command == HumanoidCommand::kStop);
}

// Closed loop with an ideal humanoid: the reference moves along +x at 0.05 m/s,
// the humanoid walks at 0.08 m/s and starts 0.3 m off the path facing away.
TEST(HumanoidNavigator, FollowsAMovingReferenceAndStaysNearThePath) {
  Pose2D h{0.0, 0.3, deg_to_rad(100)};
  const double dt = 0.05;
  double max_late_cross = 0;
  int changes = 0;
  HumanoidCommand last = HumanoidCommand::kStop;
  for (int i = 0; i < 2400; ++i) {  // 120 s, 6 m
    const double t = i * dt;
    const NavigatorDecision d = nav.update(h, along_x(0.05 * t));
    if (d.command != last) ++changes;
    last = d.command;
    if (d.command == HumanoidCommand::kWalkForward) {
      h.x_m += 0.08 * dt * std::cos(h.yaw_rad);
      h.y_m += 0.08 * dt * std::sin(h.yaw_rad);
    } else if (d.command == HumanoidCommand::kTurnLeft) {
      h.yaw_rad += 0.35 * dt;
    } else if (d.command == HumanoidCommand::kTurnRight) {
      h.yaw_rad -= 0.35 * dt;
    }
    if (t > 30) max_late_cross = std::max(max_late_cross, std::abs(h.y_m));
  }
  CHECK(max_late_cross < 0.1);
  DOUBLES_EQUAL(0.05 * 2399 * dt, h.x_m, 0.15);
  CHECK(changes < 200);  // no chattering: a few hundred decisions at most change the command
}

// A humanoid that stopped 7 cm short of a leg's end (between walk_done 4 cm
// and walk_start 10 cm): with P_F moving it waits, at the leg's end it walks on.
TEST(HumanoidNavigator, FinalApproachWalksOnBelowTheStartThreshold) {
  PathReference end = along_x(1.0);
  CHECK(nav.update({0.93, 0, 0}, end).command == HumanoidCommand::kStop);
  end.final_approach = true;
  CHECK(nav.update({0.93, 0, 0}, end).command == HumanoidCommand::kWalkForward);
  CHECK(nav.update({0.95, 0, 0}, end).command == HumanoidCommand::kWalkForward);
  CHECK(nav.update({0.97, 0, 0}, end).command == HumanoidCommand::kStop);  // within walk_done
}
