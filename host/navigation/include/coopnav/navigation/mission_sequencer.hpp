// coopnav/navigation/mission_sequencer.hpp — runs a mission leg by leg and
// says, each period, what the humanoid and the wheeled robot should do.
//
// Straight legs: the reference P_F moves along the leg at a nominal speed
// slower than the humanoid's walk, never more than a lead distance ahead of
// the humanoid's own progress (so a humanoid that had to stop is not left
// behind), up to the leg's end; the leg is done when the humanoid is there.
// Turn legs, the curve manoeuvre of thesis §4.5: the humanoid stands; an
// intermediate heading, at most one step beyond the previous one towards the
// final heading, becomes its reference; when it is reached the wheeled robot
// is asked to reposition (the follower decides where: it may stay, or lead
// the turn; follower.hpp), and when the robot is ready and sees the marker,
// the next step follows, until the final heading. At the end the humanoid turns to the path's final heading.
//
// Memory: a pointer to the MissionPath and a few scalars. update() is O(legs)
// at most, noexcept, no allocation: real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/common/angles.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/navigation/humanoid_navigator.hpp"
#include "coopnav/navigation/mission_path.hpp"

namespace coopnav::navigation {

struct SequencerParams {
  double reference_speed_m_s = 0.05;
  double reference_lead_max_m = 0.25;
  double leg_done_m = 0.06;
  double curve_step_rad = kPi / 6;  // 30° per step of the curve manoeuvre
  double heading_done_rad = 0.07;   // 4°
};

enum class MissionPhase : std::uint8_t { kStraight, kCurveTurn, kCurveReposition, kFinalAlign, kDone };
// "straight", "curve: turning", "curve: repositioning", "final alignment",
// "done": how progress lines and telemetry name a phase. Real-time safe.
const char* phase_name(MissionPhase phase) noexcept;

enum class HumanoidAction : std::uint8_t { kFollowReference, kTurnTo, kStop };

struct MissionDirective {
  MissionPhase phase = MissionPhase::kStraight;
  std::size_t leg = 0;
  HumanoidAction humanoid = HumanoidAction::kStop;
  PathReference reference;        // kFollowReference
  double target_yaw_rad = 0.0;    // kTurnTo
  bool reposition_robot = false;  // true in the one period the robot is to be sent to P_D
  // With reposition_robot, the curve's state for the follower's plan
  // (Follower::begin_curve_reposition): the heading the humanoid's next step
  // is to reach (the final heading after the last step) and the curve's
  // final heading.
  double next_step_yaw_rad = 0.0;
  double final_yaw_rad = 0.0;
};

class MissionSequencer {
 public:
  MissionSequencer(const MissionPath& path, const SequencerParams& params) noexcept : path_(path), p_(params) {}

  // One period of dt_s. `robot_ready`: the wheeled robot is following and sees the marker.
  MissionDirective update(double dt_s, const coopnav::Pose2D& T_world_humanoid, bool robot_ready) noexcept;

  MissionPhase phase() const noexcept { return phase_; }
  bool done() const noexcept { return phase_ == MissionPhase::kDone; }
  double reference_progress_m() const noexcept { return along_m_; }

 private:
  void next_leg(const coopnav::Pose2D& T_world_humanoid) noexcept;
  void begin_curve_step(double from_yaw_rad) noexcept;

  const MissionPath& path_;
  SequencerParams p_;
  MissionPhase phase_ = MissionPhase::kStraight;
  std::size_t leg_ = 0;
  bool started_ = false;
  double along_m_ = 0.0;           // P_F's position along the current straight leg
  double curve_target_yaw_ = 0.0;  // final heading of the current turn leg
  double step_yaw_ = 0.0;          // intermediate heading of the current step
};

}  // namespace coopnav::navigation
