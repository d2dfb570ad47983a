#include "coopnav/sim/marker_renderer.hpp"

#include <cmath>

namespace coopnav::sim {

FlatPatch make_marker_patch(const Eigen::Isometry3d& T_world_marker, const RhombusMarkerLook& look) {
  const double half_w = look.geometry.width_m / 2, half_h = look.geometry.height_m / 2;
  FlatPatch p;
  p.T_world_patch = T_world_marker;
  p.bounds = PlaneBounds::rectangle(-half_w - look.card_margin_m, half_w + look.card_margin_m,
                                    -half_h - look.card_margin_m, half_h + look.card_margin_m);
  p.shade = FlatPatch::Shade::kRhombus;
  p.bgr = look.card_bgr;
  p.inside_bgr = look.marker_bgr;
  p.half_w_m = half_w;
  p.half_h_m = half_h;
  return p;
}

ScenePlane make_marker_plane(const Eigen::Isometry3d& T_world_marker, const RhombusMarkerLook& look) {
  return to_scene_plane(make_marker_patch(T_world_marker, look));
}

Eigen::Isometry3d T_world_marker_on_humanoid(const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body) {
  return T_world_humanoid * pose::T_humanoid_marker(body.mount);
}

std::array<FlatPatch, 2> humanoid_patches(const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body,
                                          const RhombusMarkerLook& look) {
  const Eigen::Isometry3d T_world_marker = T_world_marker_on_humanoid(T_world_humanoid, body);
  // The body patch: parallel to the card, 1 cm further into the humanoid
  // (marker -z), spanning the torso. In marker coordinates: x across, y up.
  FlatPatch back;
  back.T_world_patch = T_world_marker;
  back.T_world_patch.translate(Eigen::Vector3d(0.0, 0.0, -0.01));
  const double centre_m = body.mount.centre_height_m;
  back.bounds = PlaneBounds::rectangle(-body.torso_width_m / 2, body.torso_width_m / 2, body.torso_bottom_m - centre_m,
                                       body.torso_top_m - centre_m);
  back.shade = FlatPatch::Shade::kUniform;
  back.bgr = body.body_bgr;
  return {back, make_marker_patch(T_world_marker, look)};
}

void add_humanoid_with_marker(Scene& scene, const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body,
                              const RhombusMarkerLook& look) {
  for (const FlatPatch& p : humanoid_patches(T_world_humanoid, body, look)) scene.planes.push_back(to_scene_plane(p));
}

ScenePlane make_plain_floor(cv::Vec3f bgr) {
  ScenePlane p;
  p.shade = [bgr](double, double) { return bgr; };
  return p;
}

ScenePlane make_blob_plane(const Eigen::Isometry3d& T_world_plane, BlobShape shape, double width_m, double height_m,
                           const RhombusMarkerLook& look) {
  const double a = width_m / 2, b = height_m / 2;
  ScenePlane p;
  p.T_world_plane = T_world_plane;
  p.bounds = PlaneBounds::rectangle(-a - look.card_margin_m, a + look.card_margin_m, -b - look.card_margin_m,
                                    b + look.card_margin_m);
  const cv::Vec3f blob = look.marker_bgr, card = look.card_bgr;
  switch (shape) {
    case BlobShape::kEllipse:
      p.shade = [a, b, blob, card](double x, double y) {
        return (x * x) / (a * a) + (y * y) / (b * b) <= 1.0 ? blob : card;
      };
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
