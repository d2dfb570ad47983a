// coopnav/navigation/follower.hpp — the wheeled robot follows the humanoid
// (thesis §4.7, Fig. 4.8).
//
// Each period the robot is given a reference at distance d from the humanoid,
// facing it, and the pan axis turns the marker camera so the marker stays
// centred (the thesis turned the whole robot; the pan axis makes that
// immediate). The viewing angle θ is the angle between the humanoid's lateral
// axis and the camera's optical axis: 90° when the camera looks straight at
// the marker on the humanoid's back. When θ falls below the critical angle
// θc the humanoid is stopped and the robot drives to P_D — distance d straight
// behind the humanoid, where θ = 90° — then turns until the marker is centred,
// and following resumes.
//
// Special case (§4.7): when P_D collides with an obstacle, the nearest
// collision-free pose on the circle of radius d that still sees the marker
// (line of sight clear, θ ≥ θc) is used; if there is none, the nearest
// collision-free one.
//
// Memory: a fixed array of at most kMaxObstacles boxes. update() is O(candidates ×
// obstacles), bounded, noexcept, no allocation: real-time safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/navigation/polar_controller.hpp"
#include "coopnav/shared/fixed_vector.hpp"

namespace coopnav::navigation {

inline constexpr std::size_t kMaxObstacles = 16;

// An axis-aligned box on the floor.
struct Box {
  double x_min_m = 0, y_min_m = 0, x_max_m = 0, y_max_m = 0;
};

struct FollowerParams {
  double distance_m = 1.2;               // d
  double critical_angle_rad = 0.87;      // θc: 50°
  double robot_radius_m = 0.25;          // footprint for collision checks
  double pan_limit_rad = 1.4;            // the pan axis' range
  double reposition_tolerance_m = 0.05;  // P_D reached
  double centred_tolerance_rad = 0.05;   // marker centred (bearing error)
  int candidate_steps = 36;              // poses tried on the circle around the humanoid (each side)
};

enum class FollowerMode : std::uint8_t { kFollowing, kRepositioning, kCentering };

struct FollowerOutput {
  FollowerMode mode = FollowerMode::kFollowing;
  PolarTarget robot_target;             // where the wheeled robot should go
  double pan_rad = 0.0;                 // pan angle that centres the humanoid
  double viewing_angle_rad = 0.0;       // θ
  bool stop_humanoid = false;           // the humanoid must stand while the robot repositions
  bool marker_visible_expected = true;  // false when an obstacle forced a pose without line of sight
};

// θ: angle in [0, π/2] between the humanoid's lateral axis and the line of sight.
double viewing_angle(const coopnav::Pose2D& T_world_humanoid, double camera_x_m, double camera_y_m) noexcept;

class Follower {
 public:
  explicit Follower(const FollowerParams& params) noexcept : p_(params) {}

  bool add_obstacle(const Box& box) noexcept;  // false when kMaxObstacles are already set

  // One period, from the robot's and the humanoid's estimated poses.
  FollowerOutput update(const coopnav::Pose2D& T_world_robot, const coopnav::Pose2D& T_world_humanoid) noexcept;

  FollowerMode mode() const noexcept { return mode_; }
  // The curve manoeuvre (§4.5): send the robot to P_D now (the humanoid is
  // stopped until the robot is there and centred), whatever θ is.
  void begin_reposition(const coopnav::Pose2D& T_world_humanoid) noexcept;
  // The reposition pose P_D (or its obstacle-free substitute) for a humanoid pose.
  PolarTarget reposition_target(const coopnav::Pose2D& T_world_humanoid, bool& sees_marker) const noexcept;
  bool collides(double x_m, double y_m) const noexcept;
  bool line_of_sight(double x0, double y0, double x1, double y1) const noexcept;

 private:
  FollowerParams p_;
  FixedVector<Box, kMaxObstacles> obstacles_;
  FollowerMode mode_ = FollowerMode::kFollowing;
  PolarTarget reposition_{};
  bool reposition_sees_marker_ = true;
};

}  // namespace coopnav::navigation
