// coopnav/sim/floor_camera.hpp — the robot's simulated floor camera: intrinsics
// and mounting from the scenario, and gray floor images at a robot pose.
//
// Two ways to form the image, both from the scenario's floor (make_floor_shade):
//  - kRayCast: the project's scene renderer (sim::render: NxN rays per pixel
//    through coopnav::unproject). The reference. ~0.6 s per 160x120 frame in
//    the ASan debug build, a few ms in release.
//  - kFloorTexture: for long runs (the 20-seed test: 5,000 frames). The floor
//    shade is sampled once into a texture (texel_m, over a given world
//    rectangle); each frame warps it through the exact floor -> image
//    homography of this pinhole camera (vision::floor_homography_from_pose)
//    at supersample x the resolution and area-averages down (the same NxN
//    anti-aliasing), then adds the same Gaussian pixel noise. Exact only for
//    a camera without lens distortion, which is what the scenario builds. A
//    test compares it with kRayCast image against image.
//
// NOT real-time code (allocates at construction; render() uses OpenCV calls on
// preallocated buffers, and kRayCast allocates inside sim::render).
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/sim/scenario.hpp"

namespace coopnav::sim {

enum class FloorImageMode { kRayCast, kFloorTexture };

// Pinhole intrinsics from width, height and horizontal field of view (square pixels, centred).
CameraIntrinsics floor_camera_intrinsics(const CameraFloorSpec& spec) noexcept;

// Pose of the camera on the robot: at (x, y, z), looking forward and pitched
// down by pitch_rad; image x to the robot's right, image up = forward.
Eigen::Isometry3d floor_camera_mount(const CameraMount& mount) noexcept;

// World rectangle of the floor, for the texture.
struct FloorArea {
  double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;
};

class FloorCamera {
 public:
  // kFloorTexture needs `area` (what the camera may see) and texel_m; throws
  // std::invalid_argument on a degenerate camera or an oversized texture.
  FloorCamera(const Scenario& scenario, FloorImageMode mode, const FloorArea& area = {}, double texel_m = 0.001);

  // Gray image (CV_8UC1, width x height, reused) seen at T_world_robot.
  // `noise_seed` seeds this frame's pixel noise.
  void render(const coopnav::Pose2D& T_world_robot, std::uint32_t noise_seed, cv::Mat& gray);

  const CameraIntrinsics& intrinsics() const noexcept { return k_; }
  const Eigen::Isometry3d& T_robot_camera() const noexcept { return T_robot_camera_; }
  FloorImageMode mode() const noexcept { return mode_; }

 private:
  void render_texture(const coopnav::Pose2D& T_world_robot, std::uint32_t noise_seed, cv::Mat& gray);

  FloorImageMode mode_;
  CameraIntrinsics k_;
  Eigen::Isometry3d T_robot_camera_;
  Scene scene_;
  int supersample_;
  double noise_sigma_gray_;
  // kFloorTexture
  FloorArea area_;
  double texel_m_;
  cv::Mat texture_;  // CV_32FC1, gray 0..255, row = y, column = x
  cv::Mat big_;      // CV_32FC1, supersampled frame
  cv::Mat small_;    // CV_32FC1, frame
  cv::Mat noise_;    // CV_32FC1
};

}  // namespace coopnav::sim
