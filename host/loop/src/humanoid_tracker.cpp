#include "coopnav/loop/humanoid_tracker.hpp"

namespace coopnav::loop {

HumanoidTracker::HumanoidTracker(const pose::HumanoidPoseSetup& setup, const navigation::HumanoidFilterConfig& filter,
                                 std::int64_t lost_after_ns) noexcept
    : setup_(setup), filter_(filter), lost_after_ns_(lost_after_ns) {}

void HumanoidTracker::predict(ir::HumanoidCommand command, double dt_s) noexcept { filter_.predict(command, dt_s); }

MarkerObservation HumanoidTracker::observe(const std::array<Eigen::Vector2d, 4>& vertices_px,
                                           const coopnav::Pose2D& world_robot, const Eigen::Matrix3d& robot_covariance,
                                           double pan_rad, double tilt_rad, std::int64_t now_ns) noexcept {
  pose::HumanoidPoseOptions options;
  // A close branch choice is decided by the filter's pose (predicted to now).
  const coopnav::Pose2D previous = filter_.pose();
  if (filter_.initialised()) options.previous_world_humanoid = &previous;
  options.counters = &planar_;
  pose::HumanoidPoseEstimate est;
  // Thesis §4.8: the humanoid in the world through the robot's SLAM pose and the head's angles.
  if (pose::estimate_humanoid_pose(setup_, vertices_px, world_robot, pan_rad, tilt_rad, robot_covariance, options,
                                   est) != pose::HumanoidPoseStatus::kOk) {
    ++counters_.pose_failures;
    return MarkerObservation::kNoPose;
  }
  ++counters_.poses;
  raw_ = est.world_humanoid;
  const navigation::FilterUpdate u =
      filter_.update(est.world_humanoid, est.covariance, &est.world_humanoid_alternative);
  switch (u) {
    case navigation::FilterUpdate::kInitialised:
    case navigation::FilterUpdate::kAccepted: break;
    case navigation::FilterUpdate::kAcceptedAlternative: ++counters_.pose_alternative; break;
    case navigation::FilterUpdate::kRejected:
    case navigation::FilterUpdate::kBadMeasurement: ++counters_.pose_rejected; return MarkerObservation::kRejected;
  }
  seen_ns_ = now_ns;
  return MarkerObservation::kTaken;
}

}  // namespace coopnav::loop
