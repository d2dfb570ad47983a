// coopnav/navigation/mission_path.hpp — the ideal path of a mission and the
// moving reference P_F on it (the "higher level" of thesis §4.6).
//
// A mission is a list of legs: straight (metres along the current heading) or
// turn (degrees, positive counter-clockwise, on the spot). The ideal path
// starts at the humanoid's start pose along its heading. MissionPath stores the
// resulting corner points; project() gives the distance of a point from the
// path (the lateral deviation of the summary) and the progress along it.
//
// Memory: kMaxLegs legs inline. All calls O(legs), noexcept, no allocation:
// real-time safe.
#pragma once

#include <array>
#include <cstddef>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/shared/fixed_vector.hpp"

namespace coopnav::navigation {

inline constexpr std::size_t kMaxLegs = 32;

struct MissionLeg {
  enum class Kind { kStraight, kTurn } kind = Kind::kStraight;
  double value = 0.0;  // metres (straight) or radians, CCW positive (turn)
};

struct PathProjection {
  double distance_m = 0.0;  // from the point to the nearest point of the path
  double progress_m = 0.0;  // path length up to that nearest point
  std::size_t leg = 0;      // leg the nearest point lies on
};

class MissionPath {
 public:
  // Builds the path from `start` (the humanoid's start pose). Returns false on
  // more than kMaxLegs legs, a non-positive straight or a zero turn.
  bool build(const coopnav::Pose2D& start, const MissionLeg* legs, std::size_t count) noexcept;

  std::size_t leg_count() const noexcept { return legs_.size(); }
  const MissionLeg& leg(std::size_t i) const noexcept { return legs_[i]; }
  // Pose at the start of leg i (its position, and heading before a turn) ; i == leg_count(): the end.
  const coopnav::Pose2D& pose_at_leg_start(std::size_t i) const noexcept { return poses_[i]; }
  const coopnav::Pose2D& end_pose() const noexcept { return poses_[legs_.size()]; }
  double length_m() const noexcept { return length_m_; }

  // Nearest point of the path (its straight legs) to (x, y).
  PathProjection project(double x_m, double y_m) const noexcept;
  // Point at `progress_m` along straight leg i (clamped to the leg).
  coopnav::Pose2D point_on_leg(std::size_t i, double along_m) const noexcept;

 private:
  FixedVector<MissionLeg, kMaxLegs> legs_;
  std::array<coopnav::Pose2D, kMaxLegs + 1> poses_{};  // legs_.size() + 1 used: the start of each leg, the end
  std::array<double, kMaxLegs + 1> progress_at_{};     // path length at the start of each leg
  double length_m_ = 0.0;
};

}  // namespace coopnav::navigation
