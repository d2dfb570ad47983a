#include "coopnav/sim/floor_camera.hpp"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "coopnav/vision/floor_lines.hpp"

#include "camera_section.hpp"

namespace coopnav::sim {
namespace {

Eigen::Isometry3d world_from_pose(const coopnav::Pose2D& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(p.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p.x_m, p.y_m, 0.0);
  return T;
}

}  // namespace

CameraIntrinsics floor_camera_intrinsics(const CameraFloorSpec& spec) noexcept {
  return detail::centred_intrinsics(spec);
}

Eigen::Isometry3d floor_camera_mount(const CameraMount& mount) noexcept {
  return pitched_camera_mount(mount.x_m, mount.y_m, mount.z_m, mount.pitch_rad);
}

FloorCamera::FloorCamera(const Scenario& scenario, FloorImageMode mode, const FloorArea& area, double texel_m)
    : mode_(mode),
      k_(floor_camera_intrinsics(scenario.camera_floor)),
      T_robot_camera_(floor_camera_mount(scenario.camera_floor.mount)),
      scene_(make_floor_scene(scenario.floor.lines, scenario.floor.appearance)),
      supersample_(scenario.camera_floor.supersample),
      noise_sigma_gray_(scenario.camera_floor.noise_sigma_gray),
      area_(area),
      texel_m_(texel_m) {
  if (mode_ != FloorImageMode::kFloorTexture) return;
  if (k_.k1 != 0.0 || k_.k2 != 0.0 || k_.p1 != 0.0 || k_.p2 != 0.0 || k_.k3 != 0.0)
    throw std::invalid_argument("floor texture: exact for a pinhole camera only (the scenario's lens is distorted)");
  const double cols = (area.x_max_m - area.x_min_m) / texel_m, rows = (area.y_max_m - area.y_min_m) / texel_m;
  if (!(texel_m > 0.0) || !(cols >= 1.0) || !(rows >= 1.0) || cols * rows > 64e6)
    throw std::invalid_argument("floor texture: empty area or more than 64 M texels");
  texture_.create(static_cast<int>(std::ceil(rows)), static_cast<int>(std::ceil(cols)), CV_32FC1);
  const ShadeFn shade = make_floor_shade(scenario.floor.lines, scenario.floor.appearance);
  for (int r = 0; r < texture_.rows; ++r) {
    float* row = texture_.ptr<float>(r);
    const double y_m = area.y_min_m + (r + 0.5) * texel_m;
    for (int c = 0; c < texture_.cols; ++c) {
      const cv::Vec3f bgr = shade(area.x_min_m + (c + 0.5) * texel_m, y_m);
      // OpenCV's BGR -> gray weights, as sim::render's gray output.
      row[c] = 255.0f * (0.114f * bgr[0] + 0.587f * bgr[1] + 0.299f * bgr[2]);
    }
  }
  big_.create(k_.height_px * supersample_, k_.width_px * supersample_, CV_32FC1);
  small_.create(k_.height_px, k_.width_px, CV_32FC1);
  noise_.create(k_.height_px, k_.width_px, CV_32FC1);
}

void FloorCamera::render(const coopnav::Pose2D& T_world_robot, std::uint32_t noise_seed, cv::Mat& gray) {
  if (mode_ == FloorImageMode::kFloorTexture) {
    render_texture(T_world_robot, noise_seed, gray);
    return;
  }
  RenderOptions o;
  o.supersample = supersample_;
  o.noise_sigma_gray_levels = noise_sigma_gray_;
  o.noise_seed = noise_seed;
  o.gray_output = true;
  sim::render(k_, world_from_pose(T_world_robot) * T_robot_camera_, scene_, o, gray);
}

void FloorCamera::render_texture(const coopnav::Pose2D& T_world_robot, std::uint32_t noise_seed, cv::Mat& gray) {
  // Image -> world floor: the camera's homography, with the camera posed in the world.
  Eigen::Matrix3d H_image_floor, H_floor_image;
  const Eigen::Isometry3d T_world_camera = world_from_pose(T_world_robot) * T_robot_camera_;
  if (vision::floor_homography_from_pose(k_, T_world_camera, H_image_floor, H_floor_image) !=
      vision::FloorHomographyStatus::kOk) {
    throw std::invalid_argument("floor camera does not image the floor");
  }
  // Supersampled pixel (U, V) -> pixel ((U + 0.5)/N - 0.5, (V + 0.5)/N - 0.5) -> world -> texel.
  const double n = supersample_;
  Eigen::Matrix3d S;
  S << 1.0 / n, 0.0, 0.5 / n - 0.5, 0.0, 1.0 / n, 0.5 / n - 0.5, 0.0, 0.0, 1.0;
  Eigen::Matrix3d Tex;
  Tex << 1.0 / texel_m_, 0.0, -area_.x_min_m / texel_m_ - 0.5, 0.0, 1.0 / texel_m_, -area_.y_min_m / texel_m_ - 0.5,
      0.0, 0.0, 1.0;
  const Eigen::Matrix3d M = Tex * H_floor_image * S;
  cv::Matx33d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = M(r, c);
  cv::warpPerspective(texture_, big_, m, big_.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT,
                      cv::Scalar(0));
  cv::resize(big_, small_, small_.size(), 0, 0, cv::INTER_AREA);
  if (noise_sigma_gray_ > 0.0) {
    cv::RNG rng(noise_seed);
    rng.fill(noise_, cv::RNG::NORMAL, 0.0, noise_sigma_gray_);
    small_ += noise_;
  }
  small_.convertTo(gray, CV_8UC1);  // rounds and saturates
}

}  // namespace coopnav::sim
