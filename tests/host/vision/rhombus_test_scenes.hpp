// Rendered views of the rhombus marker for the detector tests: a humanoid
// standing at the world origin facing +x, the camera behind it looking at the
// marker on its back.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/sim/marker_renderer.hpp"
#include "coopnav/sim/scene_renderer.hpp"

namespace coopnav::test {

// A 4:3 camera with a 56° horizontal field of view (fx = 1.2 * width / 2).
inline CameraIntrinsics camera_of_width(int width_px) {
  CameraIntrinsics k;
  k.width_px = width_px;
  k.height_px = width_px * 3 / 4;
  k.fx = k.fy = 0.9375 * width_px;
  k.cx = (width_px - 1) / 2.0;
  k.cy = (k.height_px - 1) / 2.0;
  return k;
}

// Camera `distance_m` behind the humanoid's marker at its height, offset
// sideways by `lateral_m` (world +y), looking along world +x, turned by
// `yaw_rad` (left) and `pitch_rad` (down) about its own axes.
inline Eigen::Isometry3d camera_behind_marker(double distance_m, double lateral_m, double height_m,
                                              double yaw_rad = 0.0, double pitch_rad = 0.0) {
  Eigen::Matrix3d R_world_camera;  // camera z = world x, camera x = -world y, camera y = -world z
  R_world_camera << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_world_camera * Eigen::AngleAxisd(-yaw_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
               Eigen::AngleAxisd(-pitch_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-distance_m, lateral_m, height_m);
  return T;
}

// The humanoid at (0, 0) with heading yaw_rad, on a plain gray floor.
inline Eigen::Isometry3d humanoid_at(double x_m, double y_m, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  return T;
}

inline sim::Scene humanoid_scene(const Eigen::Isometry3d& T_world_humanoid, const sim::HumanoidLook& body,
                                 const sim::RhombusMarkerLook& look) {
  sim::Scene scene;
  scene.background_bgr = cv::Vec3f(0.75f, 0.72f, 0.70f);
  scene.planes.push_back(sim::make_plain_floor(cv::Vec3f(0.55f, 0.55f, 0.55f)));
  sim::add_humanoid_with_marker(scene, T_world_humanoid, body, look);
  return scene;
}

// Noise, blur and a lighting gradient, as the accuracy requirement asks.
inline sim::RenderOptions harsh_options(std::uint32_t seed) {
  sim::RenderOptions o;
  o.supersample = 4;
  o.noise_sigma_gray_levels = 2.0;
  o.blur_sigma_px = 0.7;
  o.lighting_gradient_u = 0.3;
  o.lighting_gradient_v = -0.2;
  o.noise_seed = seed;
  return o;
}

}  // namespace coopnav::test
