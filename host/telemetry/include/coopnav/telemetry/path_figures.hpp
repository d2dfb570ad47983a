// coopnav/telemetry/path_figures.hpp — how the wheeled robot moved: the
// figures a roboticist reads before putting a manoeuvre on a real robot
// (summary.json's robot_rotation_total_deg, robot_distance_m,
// robot_reversing_distance_m, manoeuvre_time_s, humanoid_wait_time_s;
// docs/telemetry.md).
//
// PathFigureMeter is fed one pose per cycle, in time order: the true robot in
// the simulator, the EKF estimate in `coopnav run`. The rotation is the sum of
// |Δyaw| (each step wrapped to (−π, π], so a pose series that jumps across
// ±180° counts the short way); the distance the sum of |Δp|; the reversing
// distance the part of it whose displacement points backwards (against the
// heading at the middle of the step).
//
// Memory: a few doubles. add() is O(1), noexcept, no allocation (it may run
// beside the loop on every drained snapshot).
#pragma once

#include <cstdint>

#include "coopnav/estimation/pose2d.hpp"

namespace coopnav::telemetry {

struct PathFigures {
  double robot_rotation_total_deg = 0.0;    // Σ |Δyaw|
  double robot_distance_m = 0.0;            // Σ |Δp|
  double robot_reversing_distance_m = 0.0;  // Σ |Δp| where the robot moved backwards
  double manoeuvre_time_s = 0.0;            // time in curve steps and P_D repositioning
  double humanoid_wait_time_s = 0.0;        // the humanoid stopped while the robot manoeuvres
};

class PathFigureMeter {
 public:
  // One cycle at t_ns. `manoeuvring`: a curve step or a P_D repositioning is
  // under way; `humanoid_waiting`: the humanoid stands for the robot's sake.
  // The time of a cycle is the time since the previous add().
  void add(std::int64_t t_ns, const coopnav::Pose2D& robot, bool manoeuvring, bool humanoid_waiting) noexcept;

  const PathFigures& figures() const noexcept { return f_; }

 private:
  PathFigures f_;
  bool started_ = false;
  std::int64_t prev_t_ns_ = 0;
  coopnav::Pose2D prev_{};
};

}  // namespace coopnav::telemetry
