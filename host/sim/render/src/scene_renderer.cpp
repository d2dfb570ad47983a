#include "coopnav/sim/scene_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

#include "coopnav/sim/camera_ray_cache.hpp"

namespace coopnav::sim {
namespace {

// A plane prepared for ray casting: the plane frame's origin, normal and
// world->plane rotation, computed once per render().
struct PreparedPlane {
  double origin[3];  // plane frame origin, world
  double normal[3];  // plane z axis, world
  double R_plane_world[3][3];
  const ScenePlane* plane;
};

PreparedPlane prepare(const ScenePlane& p) {
  PreparedPlane pp{};
  const Eigen::Matrix3d R = p.T_world_plane.linear();
  for (int i = 0; i < 3; ++i) {
    pp.origin[i] = p.T_world_plane.translation()(i);
    pp.normal[i] = R(i, 2);
    for (int j = 0; j < 3; ++j) pp.R_plane_world[i][j] = R(j, i);
  }
  pp.plane = &p;
  return pp;
}

// Plain-double ray casting (the inner loop of render(); Eigen temporaries
// would dominate its cost in unoptimised sanitizer builds).
bool trace_prepared(const std::vector<PreparedPlane>& planes, const double o[3], const double d[3], cv::Vec3f& colour) {
  double best_t = std::numeric_limits<double>::infinity();
  const PreparedPlane* best = nullptr;
  double best_x = 0.0, best_y = 0.0;
  for (const PreparedPlane& pp : planes) {
    const double denom = pp.normal[0] * d[0] + pp.normal[1] * d[1] + pp.normal[2] * d[2];
    if (std::abs(denom) < 1e-12) continue;  // ray parallel to the plane
    const double q[3] = {pp.origin[0] - o[0], pp.origin[1] - o[1], pp.origin[2] - o[2]};
    const double t = (pp.normal[0] * q[0] + pp.normal[1] * q[1] + pp.normal[2] * q[2]) / denom;
    if (!(t > 1e-9) || t >= best_t) continue;
    const double r[3] = {t * d[0] - q[0], t * d[1] - q[1], t * d[2] - q[2]};  // hit - origin
    const double x = pp.R_plane_world[0][0] * r[0] + pp.R_plane_world[0][1] * r[1] + pp.R_plane_world[0][2] * r[2];
    const double y = pp.R_plane_world[1][0] * r[0] + pp.R_plane_world[1][1] * r[1] + pp.R_plane_world[1][2] * r[2];
    if (!pp.plane->bounds.contains(x, y)) continue;
    best_t = t;
    best = &pp;
    best_x = x;
    best_y = y;
  }
  if (best == nullptr) return false;
  colour = best->plane->shade(best_x, best_y);
  return true;
}

void check_arguments(const CameraIntrinsics& k, const Scene& scene, const RenderOptions& options) {
  if (k.width_px <= 0 || k.height_px <= 0) {
    throw std::invalid_argument("render: camera image size must be positive (width_px=" + std::to_string(k.width_px) +
                                ", height_px=" + std::to_string(k.height_px) + ")");
  }
  if (options.supersample < 1) {
    throw std::invalid_argument("render: supersample must be >= 1 (got " + std::to_string(options.supersample) + ")");
  }
  for (const ScenePlane& p : scene.planes) {
    if (!p.shade) throw std::invalid_argument("render: a scene plane has no shade function");
  }
}

double lighting_gain(const RenderOptions& o, int u, int v, int w, int h) {
  const double su = w > 1 ? static_cast<double>(u) / (w - 1) - 0.5 : 0.0;
  const double sv = h > 1 ? static_cast<double>(v) / (h - 1) - 0.5 : 0.0;
  return 1.0 + o.lighting_gradient_u * su + o.lighting_gradient_v * sv;
}

}  // namespace

bool trace_ray(const Scene& scene, const Eigen::Vector3d& origin_world, const Eigen::Vector3d& direction_world,
               cv::Vec3f& colour_bgr) {
  std::vector<PreparedPlane> planes;
  planes.reserve(scene.planes.size());
  for (const ScenePlane& p : scene.planes) planes.push_back(prepare(p));
  const double o[3] = {origin_world.x(), origin_world.y(), origin_world.z()};
  const double d[3] = {direction_world.x(), direction_world.y(), direction_world.z()};
  return trace_prepared(planes, o, d, colour_bgr);
}

void render(const CameraIntrinsics& k, const Eigen::Isometry3d& T_world_camera, const Scene& scene,
            const RenderOptions& options, cv::Mat& out) {
  check_arguments(k, scene, options);
  const int w = k.width_px, h = k.height_px, n = options.supersample;

  std::vector<PreparedPlane> planes;
  planes.reserve(scene.planes.size());
  for (const ScenePlane& p : scene.planes) planes.push_back(prepare(p));

  const CornerRays corners = corner_rays(k);
  const double o[3] = {T_world_camera.translation().x(), T_world_camera.translation().y(),
                       T_world_camera.translation().z()};
  double R[3][3];
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) R[i][j] = T_world_camera.linear()(i, j);
  }
  const double inv_samples = 1.0 / (n * n);

  cv::Mat work(h, w, CV_32FC3);
  for (int v = 0; v < h; ++v) {
    auto* row = work.ptr<cv::Vec3f>(v);
    for (int u = 0; u < w; ++u) {
      double acc[3] = {0.0, 0.0, 0.0};
      for (int sy = 0; sy < n; ++sy) {
        for (int sx = 0; sx < n; ++sx) {
          double rx = 0.0, ry = 0.0;
          sub_sample_ray(corners, u, v, sx, sy, n, rx, ry);
          const double d[3] = {R[0][0] * rx + R[0][1] * ry + R[0][2], R[1][0] * rx + R[1][1] * ry + R[1][2],
                               R[2][0] * rx + R[2][1] * ry + R[2][2]};
          cv::Vec3f c = scene.background_bgr;
          trace_prepared(planes, o, d, c);
          for (int ch = 0; ch < 3; ++ch) acc[ch] += static_cast<double>(c[ch]);
        }
      }
      const double gain = lighting_gain(options, u, v, w, h) * 255.0 * inv_samples;
      row[u] = cv::Vec3f(static_cast<float>(acc[0] * gain), static_cast<float>(acc[1] * gain),
                         static_cast<float>(acc[2] * gain));
    }
  }

  if (options.blur_sigma_px > 0.0) {
    cv::GaussianBlur(work, work, cv::Size(0, 0), options.blur_sigma_px, options.blur_sigma_px, cv::BORDER_REPLICATE);
  }
  if (options.gray_output) cv::cvtColor(work, work, cv::COLOR_BGR2GRAY);

  if (options.noise_sigma_gray_levels > 0.0) {
    std::mt19937 rng(options.noise_seed);
    std::normal_distribution<float> noise(0.0f, static_cast<float>(options.noise_sigma_gray_levels));
    for (int v = 0; v < work.rows; ++v) {
      auto* p = work.ptr<float>(v);
      const int count = work.cols * work.channels();
      for (int i = 0; i < count; ++i) p[i] += noise(rng);
    }
  }
  // convertTo rounds and saturates to [0, 255].
  work.convertTo(out, options.gray_output ? CV_8UC1 : CV_8UC3);
}

}  // namespace coopnav::sim
