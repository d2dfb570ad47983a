#include "coopnav/navigation/mission_sequencer.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::navigation {

const char* phase_name(MissionPhase phase) noexcept {
  switch (phase) {
    case MissionPhase::kStraight: return "straight";
    case MissionPhase::kCurveTurn: return "curve: turning";
    case MissionPhase::kCurveReposition: return "curve: repositioning";
    case MissionPhase::kFinalAlign: return "final alignment";
    case MissionPhase::kDone: return "done";
  }
  return "";
}

void MissionSequencer::begin_curve_step(double from_yaw_rad) noexcept {
  // Steps are taken from the previous step's heading, not from where the
  // humanoid stopped inside the tolerance, so a turn of N steps takes N steps.
  const double remaining = wrap_angle(curve_target_yaw_ - from_yaw_rad);
  step_yaw_ = wrap_angle(from_yaw_rad + std::clamp(remaining, -p_.curve_step_rad, p_.curve_step_rad));
  phase_ = MissionPhase::kCurveTurn;
}

void MissionSequencer::next_leg(const coopnav::Pose2D& H) noexcept {
  if (started_) ++leg_;
  started_ = true;
  if (leg_ >= path_.leg_count()) {
    phase_ = MissionPhase::kFinalAlign;
    return;
  }
  const MissionLeg& l = path_.leg(leg_);
  if (l.kind == MissionLeg::Kind::kStraight) {
    phase_ = MissionPhase::kStraight;
    along_m_ = 0.0;
  } else {
    curve_target_yaw_ = path_.pose_at_leg_start(leg_ + 1).yaw_rad;
    begin_curve_step(H.yaw_rad);
  }
}

MissionDirective MissionSequencer::update(double dt_s, const coopnav::Pose2D& H, bool robot_ready) noexcept {
  if (!started_) next_leg(H);
  MissionDirective d;
  switch (phase_) {
    case MissionPhase::kStraight: {
      const MissionLeg& l = path_.leg(leg_);
      const coopnav::Pose2D& a = path_.pose_at_leg_start(leg_);
      const double humanoid_along = (H.x_m - a.x_m) * std::cos(a.yaw_rad) + (H.y_m - a.y_m) * std::sin(a.yaw_rad);
      along_m_ = std::min({along_m_ + p_.reference_speed_m_s * dt_s,
                           std::max(along_m_, humanoid_along + p_.reference_lead_max_m), l.value});
      const coopnav::Pose2D ref = path_.point_on_leg(leg_, along_m_);
      d.humanoid = HumanoidAction::kFollowReference;
      d.reference = {ref.x_m, ref.y_m, a.yaw_rad, along_m_ >= l.value};
      const coopnav::Pose2D end = path_.pose_at_leg_start(leg_ + 1);
      if (along_m_ >= l.value && std::hypot(H.x_m - end.x_m, H.y_m - end.y_m) < p_.leg_done_m) next_leg(H);
      break;
    }
    case MissionPhase::kCurveTurn: {
      d.humanoid = HumanoidAction::kTurnTo;
      d.target_yaw_rad = step_yaw_;
      if (std::abs(wrap_angle(step_yaw_ - H.yaw_rad)) < p_.heading_done_rad) {
        phase_ = MissionPhase::kCurveReposition;
        d.reposition_robot = true;  // §4.5: the robot to a pose that sees the marker well
        d.humanoid = HumanoidAction::kStop;
        d.next_step_yaw_rad = wrap_angle(
            step_yaw_ + std::clamp(wrap_angle(curve_target_yaw_ - step_yaw_), -p_.curve_step_rad, p_.curve_step_rad));
        d.final_yaw_rad = curve_target_yaw_;
      }
      break;
    }
    case MissionPhase::kCurveReposition: {
      d.humanoid = HumanoidAction::kStop;
      if (robot_ready) {
        if (std::abs(wrap_angle(curve_target_yaw_ - H.yaw_rad)) < p_.heading_done_rad) {
          next_leg(H);
        } else {
          begin_curve_step(step_yaw_);
        }
      }
      break;
    }
    case MissionPhase::kFinalAlign: {
      d.humanoid = HumanoidAction::kTurnTo;
      d.target_yaw_rad = path_.end_pose().yaw_rad;
      if (std::abs(wrap_angle(d.target_yaw_rad - H.yaw_rad)) < p_.heading_done_rad) {
        phase_ = MissionPhase::kDone;
        d.humanoid = HumanoidAction::kStop;
      }
      break;
    }
    case MissionPhase::kDone: d.humanoid = HumanoidAction::kStop; break;
  }
  d.phase = phase_;
  d.leg = leg_;
  return d;
}

}  // namespace coopnav::navigation
