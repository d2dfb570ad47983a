#include "coopnav/sim/marker_renderer.hpp"

#include <cmath>

namespace coopnav::sim {

ScenePlane make_marker_plane(const Eigen::Isometry3d& T_world_marker, const RhombusMarkerLook& look) {
  const double half_w = look.geometry.width_m / 2, half_h = look.geometry.height_m / 2;
  ScenePlane p;
  p.T_world_plane = T_world_marker;
  p.bounds = PlaneBounds::rectangle(-half_w - look.card_margin_m, half_w + look.card_margin_m,
                                    -half_h - look.card_margin_m, half_h + look.card_margin_m);
  const cv::Vec3f marker = look.marker_bgr, card = look.card_bgr;
  p.shade = [half_w, half_h, marker, card](double x_m, double y_m) {
    return std::abs(x_m) / half_w + std::abs(y_m) / half_h <= 1.0 ? marker : card;
  };
  return p;
}

Eigen::Isometry3d T_world_marker_on_humanoid(const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body) {
  return T_world_humanoid * pose::T_humanoid_marker(body.mount);
}

void add_humanoid_with_marker(Scene& scene, const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body,
                              const RhombusMarkerLook& look) {
  const Eigen::Isometry3d T_world_marker = T_world_marker_on_humanoid(T_world_humanoid, body);
  // The body patch: parallel to the card, 1 cm further into the humanoid
  // (marker -z), spanning the torso. In marker coordinates: x across, y up.
  Eigen::Isometry3d T_world_back = T_world_marker;
  T_world_back.translate(Eigen::Vector3d(0.0, 0.0, -0.01));
  const double centre_m = body.mount.centre_height_m;
  ScenePlane back;
  back.T_world_plane = T_world_back;
  back.bounds = PlaneBounds::rectangle(-body.torso_width_m / 2, body.torso_width_m / 2,
                                       body.torso_bottom_m - centre_m, body.torso_top_m - centre_m);
  const cv::Vec3f body_bgr = body.body_bgr;
  back.shade = [body_bgr](double, double) { return body_bgr; };
  scene.planes.push_back(back);
  scene.planes.push_back(make_marker_plane(T_world_marker, look));
}

ScenePlane make_plain_floor(cv::Vec3f bgr) {
  ScenePlane p;
  p.shade = [bgr](double, double) { return bgr; };
  return p;
}

ScenePlane make_blob_plane(const Eigen::Isometry3d& T_world_plane, BlobShape shape, double width_m,
                           double height_m, const RhombusMarkerLook& look) {
  const double a = width_m / 2, b = height_m / 2;
  ScenePlane p;
  p.T_world_plane = T_world_plane;
  p.bounds = PlaneBounds::rectangle(-a - look.card_margin_m, a + look.card_margin_m, -b - look.card_margin_m,
                                    b + look.card_margin_m);
  const cv::Vec3f blob = look.marker_bgr, card = look.card_bgr;
  switch (shape) {
    case BlobShape::kEllipse:
      p.shade = [a, b, blob, card](double x, double y) { return (x * x) / (a * a) + (y * y) / (b * b) <= 1.0 ? blob : card; };
      break;
    case BlobShape::kRectangle:
      p.shade = [a, b, blob, card](double x, double y) { return std::abs(x) <= a && std::abs(y) <= b ? blob : card; };
      break;
    case BlobShape::kTriangle:  // apex up, base at the bottom
      p.shade = [a, b, blob, card](double x, double y) {
        return y >= -b && y <= b && std::abs(x) <= a * (b - y) / (2.0 * b) ? blob : card;
      };
      break;
  }
  return p;
}

bool true_vertices_px(const CameraIntrinsics& k, const Eigen::Isometry3d& T_world_camera,
                      const Eigen::Isometry3d& T_world_marker, const pose::RhombusGeometry& geometry,
                      std::array<Eigen::Vector2d, 4>& uv_px) {
  const pose::ModelPoints p = pose::rhombus_model_points(geometry);
  const Eigen::Isometry3d T_camera_marker = T_world_camera.inverse() * T_world_marker;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!project(k, T_camera_marker * p[i], uv_px[i])) return false;
  }
  return true;
}

}  // namespace coopnav::sim
