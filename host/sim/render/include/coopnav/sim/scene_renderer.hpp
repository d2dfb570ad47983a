// coopnav/sim/scene_renderer.hpp — the one renderer of synthetic camera images.
//
// A scene is a list of textured planar patches plus a background colour. For
// every pixel, render() casts NxN sub-sample rays through coopnav::unproject
// (so the camera's lens distortion is honoured; unproject runs at the pixel
// corners and sub-sample rays interpolate bilinearly between them, exact for
// an undistorted camera, under 0.02 px off (with unproject's own error) on a
// strongly distorted one (k1 = -0.3); camera_ray_cache.hpp's sub_sample_ray()),
// takes the nearest plane hit,
// shades it, and averages the sub-samples (anti-aliasing: an edge crossing a
// pixel gives it a partial, sub-pixel accurate coverage). Then, in this order:
// linear lighting gradient, optional Gaussian blur, Gaussian pixel noise
// (seeded std::mt19937, deterministic), 8-bit quantisation, optional gray.
//
// NOT real-time code: render() allocates (float work image, noise), runs in
// O(width * height * N^2 * planes) and may throw std::invalid_argument on bad
// arguments. Cost measured: 160x120 at N = 2 with the world simulator's ~13
// planes (floor with 18 lines, a box, the humanoid) ~0.6 s in the ASan debug
// build (bench_sim_render). It is the reference: the world simulator's
// cameras use the much faster CameraFrameRenderer (camera_frame_renderer.hpp)
// and are tested against it; tests and benchmarks call it directly.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"

namespace coopnav::sim {

// Colour of a surface point, BGR, each channel in [0, 1].
// Arguments are the point's coordinates in the plane's own frame, metres.
using ShadeFn = std::function<cv::Vec3f(double x_m, double y_m)>;

// Axis-aligned rectangle in plane coordinates; the default is unbounded.
struct PlaneBounds {
  double x_min_m = -std::numeric_limits<double>::infinity();
  double x_max_m = std::numeric_limits<double>::infinity();
  double y_min_m = -std::numeric_limits<double>::infinity();
  double y_max_m = std::numeric_limits<double>::infinity();

  static PlaneBounds unbounded() noexcept { return {}; }
  static PlaneBounds rectangle(double x_min_m, double x_max_m, double y_min_m, double y_max_m) noexcept {
    return {x_min_m, x_max_m, y_min_m, y_max_m};
  }
  bool contains(double x_m, double y_m) const noexcept {
    return x_m >= x_min_m && x_m <= x_max_m && y_m >= y_min_m && y_m <= y_max_m;
  }
};

// A planar patch: the plane is z = 0 of the frame T_world_plane (its pose in
// the world); it is visible from both sides.
struct ScenePlane {
  Eigen::Isometry3d T_world_plane = Eigen::Isometry3d::Identity();
  PlaneBounds bounds;
  ShadeFn shade;
};

struct Scene {
  std::vector<ScenePlane> planes;
  cv::Vec3f background_bgr{0.0f, 0.0f, 0.0f};  // where a ray hits no plane
};

struct RenderOptions {
  int supersample = 4;  // N: N x N rays per pixel (1 = no anti-aliasing)
  // Gain multiplying the shaded colour: 1 + lighting_gradient_u * (u / (w - 1) - 0.5)
  //                                      + lighting_gradient_v * (v / (h - 1) - 0.5),
  // i.e. the relative brightness change across the full image width / height.
  double lighting_gradient_u = 0.0;
  double lighting_gradient_v = 0.0;
  double blur_sigma_px = 0.0;            // Gaussian blur (0 = none)
  double noise_sigma_gray_levels = 0.0;  // Gaussian pixel noise on the 0..255 scale (0 = none)
  std::uint32_t noise_seed = 1;          // std::mt19937 seed: same seed, same image
  bool gray_output = false;              // CV_8UC1 (OpenCV's BGR->gray weights) instead of CV_8UC3
};

// Renders `scene` as seen by a camera with intrinsics `k` (image size
// k.width_px x k.height_px) at pose T_world_camera (camera frame: z forward,
// x right, y down). `out` is (re)allocated as CV_8UC3 BGR, or CV_8UC1 when
// options.gray_output; it keeps its buffer when already of that size and type.
// Pixel (u, v) has its centre at integer coordinates (OpenCV convention).
// Throws std::invalid_argument when the image size or supersample is not
// positive or a plane has no shade function.
void render(const CameraIntrinsics& k, const Eigen::Isometry3d& T_world_camera, const Scene& scene,
            const RenderOptions& options, cv::Mat& out);

// Nearest intersection of the ray origin_world + t * direction_world (t > 0)
// with the scene's planes. On a hit returns true and the shaded colour.
// O(planes), no allocation (apart from what the shade functions do).
bool trace_ray(const Scene& scene, const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
               cv::Vec3f& colour_bgr);

}  // namespace coopnav::sim
