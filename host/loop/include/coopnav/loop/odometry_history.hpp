// coopnav/loop/odometry_history.hpp — the last second or so of the robot's
// odometry, so that a camera frame exposed before the current cycle is used
// from where the robot was at its exposure: the motion since the frame's
// stamp carries the lines it shows into the current robot frame
// (floor_observer.hpp, transport_line).
//
// Each cycle adds the pose integrated from its wheel increment (Eq. 3.8–3.10,
// nominal geometry) at the cycle's time; motion_since(t) is the robot's motion
// from t to the newest entry, in the robot frame at t, linearly interpolated
// between the two entries around t.
//
// Memory: kOdometryHistoryLength entries of 32 bytes (2 KiB), inside the
// object. add() O(1), motion_since() O(kOdometryHistoryLength); no allocation,
// noexcept: real-time safe.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "coopnav/estimation/line_model.hpp"
#include "coopnav/estimation/odometry_model.hpp"
#include "coopnav/estimation/pose2d.hpp"

namespace coopnav::loop {

inline constexpr std::size_t kOdometryHistoryLength = 64;  // 1.28 s at the 20 ms period

class OdometryHistory {
 public:
  explicit OdometryHistory(const estimation::DiffDriveGeometry& geometry) noexcept : geometry_(geometry) {}

  // The cycle at `stamp_ns` (non-decreasing) moved the wheels by `u`.
  void add(std::int64_t stamp_ns, const estimation::WheelIncrement& u) noexcept;

  // The motion (x, y, yaw of the newest pose in the robot frame at stamp_ns).
  // A stamp at or after the newest entry gives zero motion; false when
  // stamp_ns is older than the oldest entry (or nothing was added).
  bool motion_since(std::int64_t stamp_ns, coopnav::Pose2D& motion) const noexcept;

 private:
  struct Entry {
    std::int64_t stamp_ns = 0;
    coopnav::Pose2D pose{};  // integrated odometry, an arbitrary fixed frame
  };
  estimation::DiffDriveGeometry geometry_;
  std::array<Entry, kOdometryHistoryLength> entries_{};
  std::size_t count_ = 0, newest_ = 0;
};

// A floor line (rho, alpha) of the robot frame at a frame's exposure, seen
// from the robot after `motion` (pose of the robot now in that frame):
// alpha' = alpha - d_yaw, rho' = rho - (dx cos alpha + dy sin alpha) (the
// frame change of Eq. 3.25 by the motion), in canonical form; `covariance`
// (of rho, alpha) is carried through the Jacobian of that map (the motion
// itself taken as exact). Zero motion returns the line and covariance
// unchanged, bit for bit. O(1), noexcept.
estimation::Line2D transport_line(const estimation::Line2D& line, const coopnav::Pose2D& motion,
                                  Eigen::Matrix2d& covariance) noexcept;

}  // namespace coopnav::loop
