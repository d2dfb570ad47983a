#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/mission_sequencer.hpp"

using coopnav::kPi;
using coopnav::Pose2D;
using namespace coopnav::navigation;

namespace {
using Kind = MissionLeg::Kind;
constexpr double kDt = 0.1;
}  // namespace

TEST_GROUP(MissionSequencer) {
  MissionPath path;
  SequencerParams params;
};

TEST(MissionSequencer, ReferenceAdvancesAtItsSpeedButNotTooFarAheadOfTheHumanoid) {
  const MissionLeg legs[] = {{Kind::kStraight, 5.0}};
  CHECK_TRUE(path.build({0, 0, 0}, legs, 1));
  MissionSequencer seq(path, params);
  const Pose2D standing{0, 0, 0};
  MissionDirective d;
  for (int i = 0; i < 100; ++i) d = seq.update(kDt, standing, true);  // 10 s, humanoid does not move
  CHECK(d.humanoid == HumanoidAction::kFollowReference);
  DOUBLES_EQUAL(params.reference_lead_max_m, d.reference.x_m, 1e-9);  // held at the lead limit
  // Humanoid at 1 m: the reference may move on, at its speed.
  d = seq.update(kDt, {1.0, 0, 0}, true);
  DOUBLES_EQUAL(params.reference_lead_max_m + params.reference_speed_m_s * kDt, d.reference.x_m, 1e-9);
}

TEST(MissionSequencer, AStraightLegEndsWhenTheHumanoidReachesItsEnd) {
  const MissionLeg legs[] = {{Kind::kStraight, 0.3}};
  CHECK_TRUE(path.build({0, 0, 0}, legs, 1));
  MissionSequencer seq(path, params);
  for (int i = 0; i < 100; ++i) seq.update(kDt, {0.1, 0, 0}, true);
  CHECK(seq.phase() == MissionPhase::kStraight);
  seq.update(kDt, {0.28, 0.01, 0}, true);
  CHECK(seq.phase() == MissionPhase::kFinalAlign);
  seq.update(kDt, {0.3, 0, 0.01}, true);
  CHECK_TRUE(seq.done());
}

TEST(MissionSequencer, TheReferenceIsMarkedFinalOnceItRestsAtTheLegsEnd) {
  const MissionLeg legs[] = {{Kind::kStraight, 0.3}};
  CHECK_TRUE(path.build({0, 0, 0}, legs, 1));
  MissionSequencer seq(path, params);
  MissionDirective d = seq.update(kDt, {0.0, 0, 0}, true);
  CHECK_FALSE(d.reference.final_approach);  // P_F still moving
  for (int i = 0; i < 100; ++i) d = seq.update(kDt, {0.2, 0, 0}, true);
  DOUBLES_EQUAL(0.3, d.reference.x_m, 1e-12);
  CHECK_TRUE(d.reference.final_approach);
}

// §4.5: a 90° turn in 30° steps, the robot repositioned after each step.
TEST(MissionSequencer, CurveManoeuvreTurnsInStepsAndRepositionsTheRobotAfterEach) {
  const MissionLeg legs[] = {{Kind::kTurn, kPi / 2}};
  CHECK_TRUE(path.build({0, 0, 0}, legs, 1));
  MissionSequencer seq(path, params);
  Pose2D h{0, 0, 0};
  int repositions = 0;
  for (int i = 0; i < 200 && !seq.done(); ++i) {
    const MissionDirective d = seq.update(kDt, h, true);
    if (d.reposition_robot) ++repositions;
    if (d.humanoid == HumanoidAction::kTurnTo) {
      // A step asks for at most curve_step beyond the last step (which the
      // humanoid reached to within heading_done).
      CHECK(std::abs(coopnav::wrap_angle(d.target_yaw_rad - h.yaw_rad)) <=
            params.curve_step_rad + params.heading_done_rad + 1e-9);
      h.yaw_rad += std::clamp(coopnav::wrap_angle(d.target_yaw_rad - h.yaw_rad), -0.05, 0.05);
    }
  }
  CHECK_TRUE(seq.done());
  LONGS_EQUAL(3, repositions);
  DOUBLES_EQUAL(kPi / 2, h.yaw_rad, params.heading_done_rad);
}

TEST(MissionSequencer, CurveWaitsForTheRobotBeforeTheNextStep) {
  const MissionLeg legs[] = {{Kind::kTurn, kPi / 2}};
  CHECK_TRUE(path.build({0, 0, 0}, legs, 1));
  MissionSequencer seq(path, params);
  seq.update(kDt, {0, 0, 0}, false);
  const MissionDirective step_reached = seq.update(kDt, {0, 0, params.curve_step_rad}, false);
  CHECK_TRUE(step_reached.reposition_robot);
  // What the follower plans with: the next step to 60°, the curve ending at 90°.
  DOUBLES_EQUAL(2 * params.curve_step_rad, step_reached.next_step_yaw_rad, 1e-12);
  DOUBLES_EQUAL(kPi / 2, step_reached.final_yaw_rad, 1e-12);
  for (int i = 0; i < 20; ++i) {
    const MissionDirective d = seq.update(kDt, {0, 0, params.curve_step_rad}, false);
    CHECK(d.humanoid == HumanoidAction::kStop);
    CHECK(d.phase == MissionPhase::kCurveReposition);
  }
  CHECK(seq.update(kDt, {0, 0, params.curve_step_rad}, true).phase == MissionPhase::kCurveTurn);
}
