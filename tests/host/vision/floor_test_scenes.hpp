// Rendered floor images for the floor-vision tests: the thesis's floor
// (Fig. 3.5 / 3.7 lines) seen by a 160x120-class camera tilted down ahead of
// the robot.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/sim/floor_renderer.hpp"
#include "coopnav/sim/scene_renderer.hpp"

namespace floor_test {

// Pinhole intrinsics for a w x h camera with about a 60 degree horizontal field of view.
inline coopnav::CameraIntrinsics floor_camera(int width_px, int height_px) {
  coopnav::CameraIntrinsics k;
  k.fx = k.fy = 0.87 * width_px;
  k.cx = 0.5 * (width_px - 1);
  k.cy = 0.5 * (height_px - 1);
  k.width_px = width_px;
  k.height_px = height_px;
  return k;
}

// Camera 0.45 m above the floor, 0.10 m ahead of the wheel axis, pitched
// `pitch_deg` below the horizontal, looking along the robot's x axis.
inline Eigen::Isometry3d T_robot_floor_camera(double pitch_deg = 55.0) {
  const double p = coopnav::deg_to_rad(pitch_deg);
  const double c = std::cos(p), s = std::sin(p);
  Eigen::Matrix3d R;  // columns: camera x (right), y (down), z (optical axis) in the robot frame
  R.col(0) = Eigen::Vector3d(0, -1, 0);
  R.col(1) = Eigen::Vector3d(-s, 0, -c);
  R.col(2) = Eigen::Vector3d(c, 0, -s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0.10, 0.0, 0.45);
  return T;
}

inline Eigen::Isometry3d T_world_robot(double x_m, double y_m, double yaw_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(coopnav::deg_to_rad(yaw_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  return T;
}

// The thesis's floor: lines x = 1.08, 2.16, 3.24 m and y = 0.98, 1.96, 2.94 m.
inline std::vector<coopnav::sim::FloorLine> thesis_floor_lines() {
  coopnav::sim::FloorGrid g;
  g.spacing_x_m = 1.08;
  g.spacing_y_m = 0.98;
  g.count_x = 3;
  g.count_y = 3;
  g.origin_x_m = 1.08;
  g.origin_y_m = 0.98;
  return coopnav::sim::grid_lines(g);
}

inline coopnav::sim::FloorAppearance thesis_floor_appearance() {
  coopnav::sim::FloorAppearance a;
  a.line_width_m = 0.012;
  a.tile_bgr = cv::Vec3f(0.75f, 0.78f, 0.80f);
  a.line_bgr = cv::Vec3f(0.20f, 0.20f, 0.22f);
  return a;
}

// Gray image of the floor seen from robot pose (x, y, yaw).
inline cv::Mat render_floor_gray(const coopnav::CameraIntrinsics& k, const Eigen::Isometry3d& T_world_robot,
                                 const std::vector<coopnav::sim::FloorLine>& lines,
                                 const coopnav::sim::FloorAppearance& appearance, double noise_sigma_gray_levels = 2.0,
                                 unsigned seed = 1) {
  coopnav::sim::RenderOptions o;
  o.supersample = 3;
  o.gray_output = true;
  o.noise_sigma_gray_levels = noise_sigma_gray_levels;
  o.noise_seed = seed;
  cv::Mat gray;
  coopnav::sim::render(k, T_world_robot * T_robot_floor_camera(), coopnav::sim::make_floor_scene(lines, appearance), o,
                       gray);
  return gray;
}

}  // namespace floor_test
