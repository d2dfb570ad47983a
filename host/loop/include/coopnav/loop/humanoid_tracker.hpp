// coopnav/loop/humanoid_tracker.hpp — the loop's one place where the
// humanoid's pose is computed: the marker's four vertices → the two-branch
// planar pose (pose/planar_pose.hpp, seeded by Kamata's P4P, Eq. 2.34–2.74)
// → the humanoid's floor pose with its covariance through the robot's SLAM
// pose and covariance and the pan-tilt angles (pose/humanoid_pose.hpp) → the
// humanoid pose filter (navigation/humanoid_filter.hpp), gated, with the
// marker's other planar minimum tried when the chosen one fails the gate.
//
// Every cycle predict() moves the filter under the IR command in force (the
// gait of navigation.gait). A marker frame's vertices go to observe(); a close
// branch choice is decided by the filter's pose. Degenerate vertices
// (collinear, edge-on, out of order, non-finite) give no pose: counted
// (counters().pose_failures and marker_pose().by_status), nothing else
// changes, the filter coasts and its covariance grows. The marker counts as
// tracked while the last pose the filter took is at most `lost_after_ns` old
// (ir.tracking_lost_stop_ms: the loop's safety rule).
//
// Navigation uses pose() (the filter's); raw() is the last marker pose, for
// telemetry.
//
// Memory: fixed size (sizeof = 848 bytes on x86-64: the filter, the solver setup, counters),
// no allocation after construction. predict() O(1) (4x4 matrices); observe()
// O(1): one two-branch solve (at most 60 LM iterations on 8 residuals), one
// 3x3 covariance chain, one filter update. noexcept, real-time safe.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "coopnav/common/pose2d.hpp"
#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/navigation/humanoid_filter.hpp"
#include "coopnav/pose/humanoid_pose.hpp"

namespace coopnav::loop {

struct HumanoidTrackerCounters {
  std::uint64_t poses = 0;             // marker poses solved
  std::uint64_t pose_failures = 0;     // vertices that gave no pose
  std::uint64_t pose_rejected = 0;     // a pose (and its other minimum) outside the filter's gate
  std::uint64_t pose_alternative = 0;  // the other minimum passed the gate instead
};

// What observe() did with one marker's vertices.
enum class MarkerObservation : std::uint8_t {
  kTaken = 0,  // a pose, taken by the filter (initialised it or passed its gate)
  kRejected,   // a pose, outside the gate (the filter unchanged)
  kNoPose,     // degenerate vertices: no pose
};

class HumanoidTracker {
 public:
  HumanoidTracker(const pose::HumanoidPoseSetup& setup, const navigation::HumanoidFilterConfig& filter,
                  std::int64_t lost_after_ns) noexcept;

  // The filter moves by dt_s under `command` (the command in force).
  void predict(ir::HumanoidCommand command, double dt_s) noexcept;

  // One marker's vertices (left, top, right, bottom; distorted pixels) seen at now_ns.
  MarkerObservation observe(const std::array<Eigen::Vector2d, 4>& vertices_px, const coopnav::Pose2D& world_robot,
                            const Eigen::Matrix3d& robot_covariance, double pan_rad, double tilt_rad,
                            std::int64_t now_ns) noexcept;

  // A pose was ever taken (the humanoid is known).
  bool known() const noexcept { return seen_ns_ >= 0; }
  // The last taken pose is at most lost_after_ns old.
  bool tracking(std::int64_t now_ns) const noexcept { return known() && now_ns - seen_ns_ <= lost_after_ns_; }
  std::int64_t seen_ns() const noexcept { return seen_ns_; }
  coopnav::Pose2D pose() const noexcept { return filter_.pose(); }  // filtered (navigation)
  const coopnav::Pose2D& raw() const noexcept { return raw_; }      // the last marker pose (telemetry)
  const navigation::HumanoidPoseFilter& filter() const noexcept { return filter_; }
  const pose::PlanarPoseCounters& marker_pose() const noexcept { return planar_; }
  const HumanoidTrackerCounters& counters() const noexcept { return counters_; }
  const pose::HumanoidPoseSetup& setup() const noexcept { return setup_; }

 private:
  pose::HumanoidPoseSetup setup_;
  navigation::HumanoidPoseFilter filter_;
  std::int64_t lost_after_ns_;
  std::int64_t seen_ns_ = -1;
  coopnav::Pose2D raw_{};
  pose::PlanarPoseCounters planar_{};
  HumanoidTrackerCounters counters_{};
};

}  // namespace coopnav::loop
