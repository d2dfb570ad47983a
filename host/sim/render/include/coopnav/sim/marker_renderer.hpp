// coopnav/sim/marker_renderer.hpp — the humanoid with its rhombus marker, and
// look-alike distractors, as planes for the shared scene renderer
// (scene_renderer.hpp), plus the ground truth the tests compare with.
//
// Geometry comes from coopnav/pose/rhombus_marker_model.hpp (marker frame,
// mount on the humanoid's back). NOT real-time code: building a scene
// allocates (std::function shade callbacks); it is a test/simulation tool.
// The flat-patch forms (make_marker_patch, humanoid_patches) are O(1) and
// allocation free.
#pragma once

#include <array>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/pose/rhombus_marker_model.hpp"
#include "coopnav/sim/flat_patch.hpp"
#include "coopnav/sim/scene_renderer.hpp"

namespace coopnav::sim {

struct RhombusMarkerLook {
  pose::RhombusGeometry geometry{};
  double card_margin_m = 0.03;                // light card around the rhombus's bounding box
  cv::Vec3f marker_bgr{0.10f, 0.10f, 0.80f};  // saturated red
  cv::Vec3f card_bgr{0.92f, 0.92f, 0.92f};
};

struct HumanoidLook {
  pose::MarkerMount mount{};
  double torso_width_m = 0.32;
  double torso_bottom_m = 0.12;  // above the floor
  double torso_top_m = 0.55;
  cv::Vec3f body_bgr{0.30f, 0.30f, 0.32f};  // dark gray
};

// The marker card: plane z = 0 of T_world_marker, the rhombus in marker colour
// on a card of card colour, bounded by the card. As a flat patch (for the
// fast camera renderer) and as a scene plane (the same shade, for sim::render).
FlatPatch make_marker_patch(const Eigen::Isometry3d& T_world_marker, const RhombusMarkerLook& look);
ScenePlane make_marker_plane(const Eigen::Isometry3d& T_world_marker, const RhombusMarkerLook& look);

// The humanoid's back (a body patch 1 cm behind the card) and the marker on
// it: as flat patches {back, marker card}, or appended to a scene as planes.
std::array<FlatPatch, 2> humanoid_patches(const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body,
                                          const RhombusMarkerLook& look);
void add_humanoid_with_marker(Scene& scene, const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body,
                              const RhombusMarkerLook& look);

Eigen::Isometry3d T_world_marker_on_humanoid(const Eigen::Isometry3d& T_world_humanoid, const HumanoidLook& body);

// A flat floor at z = 0 of uniform colour (the floor renderer draws tiled ones).
ScenePlane make_plain_floor(cv::Vec3f bgr);

// Distractors: marker-coloured shapes that are not a rhombus, on a card.
enum class BlobShape { kEllipse, kRectangle, kTriangle };
ScenePlane make_blob_plane(const Eigen::Isometry3d& T_world_plane, BlobShape shape, double width_m, double height_m,
                           const RhombusMarkerLook& look);

// True image positions of the four vertices (left, top, right, bottom); false
// when a vertex is not in front of the camera.
bool true_vertices_px(const CameraIntrinsics& k, const Eigen::Isometry3d& T_world_camera,
                      const Eigen::Isometry3d& T_world_marker, const pose::RhombusGeometry& geometry,
                      std::array<Eigen::Vector2d, 4>& uv_px);

}  // namespace coopnav::sim
