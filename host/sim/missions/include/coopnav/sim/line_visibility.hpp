// coopnav/sim/line_visibility.hpp — which true floor lines came into the floor
// camera's view (ground truth for the summaries' `lines_unobserved`: a line
// that never crossed the image is not counted against the map).
//
// A line counts as in view at a pose when its visible part in the image (the
// pinhole part of the camera, the floor → image homography of Eq. 3.28) is at
// least `min_length_px` long: the Hough threshold of the floor observer
// (loop::default_hough_votes), so a line the detector could not have found
// is not "observed".
//
// Not real-time code (a truth tool of the simulator). add_pose() is O(lines ·
// samples) with samples = 2 · reach / 5 mm (≤ 2,000), no allocation after
// construction.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/common/pose2d.hpp"
#include "coopnav/sim/scenario.hpp"  // FloorLine

namespace coopnav::sim {

// Farthest floor point of the image corners from the robot origin (m).
// Throws std::invalid_argument when an image corner looks above the horizon.
double floor_camera_reach_m(const CameraIntrinsics& k, const Eigen::Isometry3d& T_robot_camera);

class LineVisibility {
 public:
  // Throws std::invalid_argument when the mounting does not image the floor.
  LineVisibility(const CameraIntrinsics& k, const Eigen::Isometry3d& T_robot_camera, std::vector<FloorLine> lines,
                 double min_length_px);

  // Marks the lines whose visible part at T_world_robot is long enough.
  void add_pose(const coopnav::Pose2D& T_world_robot) noexcept;

  // Length (px) of the part of `line` (world frame) inside the image at T_world_robot.
  double length_in_image_px(const coopnav::Pose2D& T_world_robot, const FloorLine& line) const noexcept;

  const std::vector<bool>& in_view() const noexcept { return seen_; }

 private:
  Eigen::Matrix3d H_image_floor_;
  double depth_sign_ = 1.0;  // sign of the homogeneous w of a floor point in front of the camera
  int width_px_ = 0, height_px_ = 0;
  double reach_m_ = 0.0;
  double min_length_px_ = 0.0;
  std::vector<FloorLine> lines_;
  std::vector<bool> seen_;
};

}  // namespace coopnav::sim
