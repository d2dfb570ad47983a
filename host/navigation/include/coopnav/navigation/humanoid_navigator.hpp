// coopnav/navigation/humanoid_navigator.hpp — the humanoid's heuristic
// navigation (thesis §4.6, Figs. 4.6 and 4.7).
//
// A higher level gives the reference position P_F (and the path's heading
// there) at each instant. From the humanoid's estimated pose:
//   e — Euclidean distance to P_F;
//   α — angle between the humanoid's heading and the line to P_F.
// |α| > v: stop and turn (left for α > 0, right for α < 0) until |α| falls
// below v_done; e > l: walk forward (until e falls below l_done). The
// thresholds come in pairs (v > v_done, l > l_done): that hysteresis keeps the
// IR command from chattering at a threshold. The humanoid's cell in the
// nine-cell grid of Fig. 4.6 around P_F is reported with every decision:
//
//      1 4 7      columns: left / on / right of the path (cross-track)
//      2 5 8      rows: ahead of / at / behind P_F (along-track)
//      3 6 9      cell 5 = at the reference
//
// A humanoid ahead of P_F (it walked past the reference) is stopped to wait
// for it, not turned round. For the curve manoeuvre (§4.5) the navigator also
// turns the humanoid, standing, to a reference heading.
//
// Memory: a few scalars. update() is O(1), noexcept, no allocation: real-time safe.
#pragma once

#include <cstdint>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/ir/ir_codes.hpp"

namespace coopnav::navigation {

struct HumanoidNavigatorParams {
  double turn_start_rad = 0.35;     // v: 20°
  double turn_done_rad = 0.052;     // v_done: 3° (below the sequencer's heading_done, 4°)
  double walk_start_m = 0.10;       // l
  double walk_done_m = 0.04;        // l_done
  double grid_half_width_m = 0.10;  // half the side of cell 5 of Fig. 4.6
};

struct PathReference {
  double x_m = 0.0, y_m = 0.0;  // P_F
  double path_yaw_rad = 0.0;    // heading of the ideal path at P_F
  // P_F has stopped at the end of its leg: the humanoid walks whenever it is
  // farther than walk_done (no start hysteresis), so it cannot come to rest
  // between walk_done and walk_start short of the end (the leg is done only
  // within the sequencer's leg_done, which must exceed walk_done).
  bool final_approach = false;
};

enum class HumanoidMode : std::uint8_t { kStopped, kTurningLeft, kTurningRight, kWalking };

struct NavigatorDecision {
  ir::HumanoidCommand command = ir::HumanoidCommand::kStop;
  HumanoidMode mode = HumanoidMode::kStopped;
  int grid_cell = 5;  // 1..9, Fig. 4.6
  double e_m = 0.0;
  double alpha_rad = 0.0;
};

class HumanoidNavigator {
 public:
  explicit HumanoidNavigator(const HumanoidNavigatorParams& params) noexcept : p_(params) {}

  // Follow the reference position P_F.
  NavigatorDecision update(const coopnav::Pose2D& T_world_humanoid, const PathReference& reference) noexcept;
  // Stand and turn to a heading (curve manoeuvre); done() tells when it is reached.
  NavigatorDecision turn_to(const coopnav::Pose2D& T_world_humanoid, double yaw_rad) noexcept;
  // Stop now (tracking lost, critical angle, mission end).
  NavigatorDecision stop() noexcept;

  HumanoidMode mode() const noexcept { return mode_; }
  const HumanoidNavigatorParams& params() const noexcept { return p_; }

  // The grid cell of Fig. 4.6 for a humanoid at (x, y) around a reference.
  static int grid_cell(double x_m, double y_m, const PathReference& reference, double half_width_m) noexcept;

 private:
  NavigatorDecision decide(double e_m, double alpha_rad, bool walking_allowed, int cell, bool final_approach) noexcept;
  NavigatorDecision emit(int cell, double e_m, double alpha_rad) const noexcept;

  HumanoidNavigatorParams p_;
  HumanoidMode mode_ = HumanoidMode::kStopped;
};

}  // namespace coopnav::navigation
