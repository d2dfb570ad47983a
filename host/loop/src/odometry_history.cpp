#include "coopnav/loop/odometry_history.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::loop {

void OdometryHistory::add(std::int64_t stamp_ns, const estimation::WheelIncrement& u) noexcept {
  const coopnav::Pose2D previous = count_ > 0 ? entries_[newest_].pose : coopnav::Pose2D{};
  const coopnav::Pose2D pose = estimation::is_finite(u) ? estimation::predict_pose(previous, geometry_, u) : previous;
  newest_ = count_ > 0 ? (newest_ + 1) % kOdometryHistoryLength : 0;
  entries_[newest_] = {stamp_ns, pose};
  if (count_ < kOdometryHistoryLength) ++count_;
}

bool OdometryHistory::motion_since(std::int64_t stamp_ns, coopnav::Pose2D& motion) const noexcept {
  if (count_ == 0) return false;
  const Entry& newest = entries_[newest_];
  if (stamp_ns >= newest.stamp_ns) {
    motion = {};
    return true;
  }
  // Walk back to the newest entry at or before stamp_ns; interpolate towards its successor.
  std::size_t later = newest_;
  for (std::size_t k = 1; k < count_; ++k) {
    const std::size_t i = (newest_ + kOdometryHistoryLength - k) % kOdometryHistoryLength;
    const Entry& e = entries_[i];
    if (e.stamp_ns <= stamp_ns) {
      const Entry& n = entries_[later];
      const double span = static_cast<double>(n.stamp_ns - e.stamp_ns);
      const double f = span > 0.0 ? static_cast<double>(stamp_ns - e.stamp_ns) / span : 0.0;
      const coopnav::Pose2D at{e.pose.x_m + f * (n.pose.x_m - e.pose.x_m), e.pose.y_m + f * (n.pose.y_m - e.pose.y_m),
                               e.pose.yaw_rad + f * wrap_angle(n.pose.yaw_rad - e.pose.yaw_rad)};
      motion = coopnav::compose(coopnav::inverse(at), newest.pose);
      return true;
    }
    later = i;
  }
  return false;
}

estimation::Line2D transport_line(const estimation::Line2D& line, const coopnav::Pose2D& motion,
                                  Eigen::Matrix2d& covariance) noexcept {
  if (motion.x_m == 0.0 && motion.y_m == 0.0 && motion.yaw_rad == 0.0) return line;
  const double c = std::cos(line.alpha_rad), s = std::sin(line.alpha_rad);
  const double rho = line.rho_m - (motion.x_m * c + motion.y_m * s);
  Eigen::Matrix2d J;
  J << 1.0, motion.x_m * s - motion.y_m * c, 0.0, 1.0;
  if (rho < 0.0) J.row(0) = -J.row(0);  // canonical() flips the sign of rho (and turns alpha by pi)
  covariance = J * covariance * J.transpose();
  return estimation::canonical({rho, line.alpha_rad - motion.yaw_rad});
}

}  // namespace coopnav::loop
