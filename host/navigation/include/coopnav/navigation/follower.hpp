// coopnav/navigation/follower.hpp — the wheeled robot follows the humanoid
// (thesis §4.7, Fig. 4.8) and repositions itself (P_D, and the curve's steps
// of §4.5) along a planned path (reposition_planner.hpp).
//
// Each period the robot is given a reference at distance d from the humanoid
// on the line of sight, and the pan axis turns the marker camera so the
// marker stays centred (the thesis turned the whole robot; the pan axis makes
// that immediate). The robot turns to face the humanoid only when the marker
// would leave the pan's comfortable range (pan limit − view margin): a robot
// that sees the marker need not pirouette to face it. The viewing angle θ is
// the angle between the humanoid's lateral axis and the camera's optical
// axis: 90° when the camera looks straight at the marker on the humanoid's
// back. When θ falls below the critical angle θc the humanoid is stopped and
// the robot drives to P_D — distance d straight behind the humanoid, where
// θ = 90° — along a rotate–straight–rotate plan, and following resumes once
// the plan is done.
//
// The curve (§4.5): after each of the humanoid's steps the robot is asked to
// reposition (begin_curve_reposition). It stays where it is when the next
// step still leaves θ ≥ θc + view margin; otherwise it goes to a pose that
// LEADS the turn by up to L = 90° − θc − margin around the humanoid, so that
// the humanoid's next steps sweep the robot's viewing angle across the
// marker's best side instead of away from it (a 90° curve needs one
// repositioning instead of three). Where exactly: the cheapest plan into the
// region of leads that keep |φ| ≤ L through the rest of the turn, at a
// distance near d (plan_into_region); only if there is none, a pose on the
// circle of radius d (plan_to_circle).
//
// Special case (§4.7): when the pose collides with an obstacle, or the path
// to it does, the nearest collision-free pose on the circle of radius d that
// still sees the marker (line of sight clear, θ ≥ θc) with a collision-free
// path is used. When there is none the follower is kBlocked: the robot holds
// still (wheels zero) and the humanoid stays stopped; the loop aborts the
// mission after mission.reposition_timeout_ms. It never drives into a box.
//
// Memory: the obstacle map (kMaxObstacles boxes) and one RepositionPlan.
// update() is O(1) while following or tracking a plan; starting a plan is
// O(candidates × plan_reposition), bounded. noexcept, no allocation:
// real-time safe.
#pragma once

#include <cstddef>
#include <cstdint>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/navigation/obstacle_map.hpp"
#include "coopnav/navigation/polar_controller.hpp"
#include "coopnav/navigation/reposition_planner.hpp"

namespace coopnav::navigation {

struct FollowerParams {
  double distance_m = 1.2;               // d
  double critical_angle_rad = 0.87;      // θc: 50°
  double robot_radius_m = 0.25;          // footprint for collision checks
  double pan_limit_rad = 1.4;            // the pan axis' range
  double reposition_tolerance_m = 0.05;  // a straight of the plan is done this close to its end
  double centred_tolerance_rad = 0.05;   // a rotation of the plan is done within this
  int candidate_steps = 36;              // poses tried on the circle around the humanoid (each side)
  // The curve keeps θ ≥ θc + view_margin; a plan leaves the marker at least
  // this far inside the pan's range.
  double view_margin_rad = 0.17;  // 10°
};

enum class FollowerMode : std::uint8_t { kFollowing, kRepositioning, kBlocked };

struct FollowerOutput {
  FollowerMode mode = FollowerMode::kFollowing;
  PolarTarget robot_target;        // where the wheeled robot should go
  bool hold = false;               // wheels zero (kBlocked)
  bool new_segment = false;        // the reference jumped to a new plan segment: restart the controller's integrators
  bool marker_expected = true;     // from where the robot is, the marker is in the pan's range and θ ≥ θc
  double pan_rad = 0.0;            // pan angle that centres the humanoid
  double viewing_angle_rad = 0.0;  // θ
  bool stop_humanoid = false;      // the humanoid must stand while the robot repositions
};

// θ: angle in [0, π/2] between the humanoid's lateral axis and the line of sight.
double viewing_angle(const coopnav::Pose2D& T_world_humanoid, double camera_x_m, double camera_y_m) noexcept;

class Follower {
 public:
  explicit Follower(const FollowerParams& params) noexcept;

  bool add_obstacle(const Box& box) noexcept { return map_.add(box); }  // false when kMaxObstacles are already set

  // One period, from the robot's and the humanoid's estimated poses.
  // `humanoid_walks`: false while it stands or turns on the spot (a curve):
  // following then holds the robot's position (turning only to keep the
  // marker within the pan's range), so a turning humanoid is not chased.
  FollowerOutput update(const coopnav::Pose2D& T_world_robot, const coopnav::Pose2D& T_world_humanoid,
                        bool humanoid_walks = true) noexcept;

  FollowerMode mode() const noexcept { return mode_; }

  // The curve manoeuvre (§4.5), after a step of the humanoid: the heading its
  // next step is to reach (= final_yaw_rad after the last step) and the
  // curve's final heading, both taken from the humanoid's measured heading.
  // Plans a repositioning to a leading pose when the next step needs one
  // (mode kRepositioning, or kBlocked), else keeps following. After the last
  // step the robot is to stand within kEndLeadRad of straight behind, so
  // that the walk that follows does not start near θc.
  void begin_curve_reposition(const coopnav::Pose2D& T_world_robot, const coopnav::Pose2D& T_world_humanoid,
                              double next_step_yaw_rad, double final_yaw_rad) noexcept;
  // Abandons the plan at once (the marker was lost where it was expected):
  // following resumes, which holds the robot until the marker is back.
  void cancel() noexcept { mode_ = FollowerMode::kFollowing; }

  // The reachable pose: the nearest to `lead_rad` (around the humanoid, from
  // straight behind it, CCW positive) on the circle of radius d that is
  // collision-free, sees the marker and has a collision-free plan from
  // T_world_robot. False when there is none.
  bool plan_to_circle(const coopnav::Pose2D& T_world_robot, const coopnav::Pose2D& T_world_humanoid, double lead_rad,
                      double preferred_yaw_rad, RepositionPlan& plan) const noexcept;

  const RepositionPlan& plan() const noexcept { return plan_; }
  std::size_t plan_segment() const noexcept { return segment_; }
  const ObstacleMap& obstacles() const noexcept { return map_; }
  const FollowerParams& params() const noexcept { return p_; }
  // L = 90° − θc − view margin: how far from straight behind the robot may stand.
  double lead_limit() const noexcept;

 private:
  // To where the robot stands at φ ∈ [phi_min, phi_max] around the humanoid
  // (plan_into_region), else to the circle of radius d nearest the middle
  // of that range (plan_to_circle), else kBlocked.
  void start_plan(const coopnav::Pose2D& R, const coopnav::Pose2D& H, double phi_min_rad, double phi_max_rad,
                  double preferred_yaw) noexcept;
  void follow(const coopnav::Pose2D& R, const coopnav::Pose2D& H, bool walks, FollowerOutput& out) const noexcept;
  void track(const coopnav::Pose2D& R, FollowerOutput& out) noexcept;

  FollowerParams p_;
  PlannerParams planner_;
  ObstacleMap map_;
  FollowerMode mode_ = FollowerMode::kFollowing;
  RepositionPlan plan_{};
  std::size_t segment_ = 0;
  // kBlocked: what is retried every kBlockedRetryCycles updates.
  double blocked_phi_min_ = 0.0, blocked_phi_max_ = 0.0, blocked_preferred_yaw_ = 0.0;
  int blocked_cycles_ = 0;
};

inline constexpr int kBlockedRetryCycles = 25;
inline constexpr double kEndLeadRad = 0.35;  // 20°

}  // namespace coopnav::navigation
