// The humanoid, its rhombus marker and the distractors as scene planes.
#include <CppUTest/TestHarness.h>

#include "coopnav/sim/marker_renderer.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {

CameraIntrinsics small_camera() {
  CameraIntrinsics k;
  k.width_px = 160;
  k.height_px = 120;
  k.fx = k.fy = 300.0;  // narrow field of view: the marker spans ~40 px at 1.5 m
  k.cx = 79.5;
  k.cy = 59.5;
  return k;
}

// Camera looking along world +x from (x_m, 0, height), level.
Eigen::Isometry3d camera_at(double x_m, double height_m, bool looking_back = false) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (looking_back) {
    T.linear() << 0, 0, -1, 1, 0, 0, 0, -1, 0;  // camera z = world -x
  } else {
    T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z = world +x
  }
  T.translation() = Eigen::Vector3d(x_m, 0.0, height_m);
  return T;
}

RenderOptions plain() {
  RenderOptions o;
  o.supersample = 1;
  return o;
}

cv::Vec3b expected(const cv::Vec3f& bgr) {
  return cv::Vec3b(cv::saturate_cast<uchar>(bgr[0] * 255.0f), cv::saturate_cast<uchar>(bgr[1] * 255.0f),
                   cv::saturate_cast<uchar>(bgr[2] * 255.0f));
}

bool pixel_is(const cv::Mat& img, const Eigen::Vector2d& uv, const cv::Vec3f& bgr) {
  const cv::Vec3b p = img.at<cv::Vec3b>(static_cast<int>(std::lround(uv.y())), static_cast<int>(std::lround(uv.x())));
  const cv::Vec3b e = expected(bgr);
  for (int c = 0; c < 3; ++c) {
    if (std::abs(int(p[c]) - int(e[c])) > 1) return false;
  }
  return true;
}

const HumanoidLook kBody;
const RhombusMarkerLook kLook;

}  // namespace

TEST_GROUP(MarkerRenderer){};

TEST(MarkerRenderer, RhombusAppearsBetweenItsProjectedVertices) {
  Scene scene;
  add_humanoid_with_marker(scene, Eigen::Isometry3d::Identity(), kBody, kLook);
  const CameraIntrinsics k = small_camera();
  const Eigen::Isometry3d T_world_camera = camera_at(-1.5, kBody.mount.centre_height_m);
  cv::Mat img;
  render(k, T_world_camera, scene, plain(), img);
  std::array<Eigen::Vector2d, 4> v;
  CHECK(true_vertices_px(k, T_world_camera, T_world_marker_on_humanoid(Eigen::Isometry3d::Identity(), kBody),
                         kLook.geometry, v));
  const Eigen::Vector2d centre = 0.25 * (v[0] + v[1] + v[2] + v[3]);
  CHECK(pixel_is(img, centre, kLook.marker_bgr));
  // Three pixels inside each vertex: marker; three pixels beyond: card.
  for (const auto& vertex : v) {
    const Eigen::Vector2d towards_centre = (centre - vertex).normalized();
    CHECK(pixel_is(img, vertex + 3.0 * towards_centre, kLook.marker_bgr));
    CHECK(pixel_is(img, vertex - 3.0 * towards_centre, kLook.card_bgr));
  }
  // Left vertex on the left (marker x = the viewer's right = humanoid -y).
  CHECK(v[0].x() < v[2].x());
  CHECK(v[1].y() < v[3].y());
}

TEST(MarkerRenderer, BodyPatchSurroundsTheCard) {
  Scene scene;
  add_humanoid_with_marker(scene, Eigen::Isometry3d::Identity(), kBody, kLook);
  const CameraIntrinsics k = small_camera();
  cv::Mat img;
  render(k, camera_at(-1.5, kBody.mount.centre_height_m), scene, plain(), img);
  // 0.14 m to the side of the marker centre: beyond the card (0.13 m), on the torso (0.16 m).
  const double offset_px = k.fx * 0.14 / (1.5 - kBody.mount.back_offset_m);
  CHECK(pixel_is(img, Eigen::Vector2d(k.cx + offset_px, k.cy), kBody.body_bgr));
  CHECK(pixel_is(img, Eigen::Vector2d(k.cx - offset_px, k.cy), kBody.body_bgr));
}

TEST(MarkerRenderer, MarkerIsOnTheBackNotSeenFromTheFront) {
  Scene scene;
  add_humanoid_with_marker(scene, Eigen::Isometry3d::Identity(), kBody, kLook);
  cv::Mat img;
  render(small_camera(), camera_at(1.5, kBody.mount.centre_height_m, true), scene, plain(), img);
  CHECK(pixel_is(img, Eigen::Vector2d(79.5, 59.5), kBody.body_bgr));
}

TEST(MarkerRenderer, DistractorShapesAreMarkerColouredWhereTheirShapeSays) {
  Eigen::Isometry3d T_world_plane = Eigen::Isometry3d::Identity();
  const double a = 0.10, b = 0.08;
  const ScenePlane ellipse = make_blob_plane(T_world_plane, BlobShape::kEllipse, 2 * a, 2 * b, kLook);
  CHECK(ellipse.shade(0.95 * a * 0.7071, 0.95 * b * 0.7071) == kLook.marker_bgr);
  CHECK(ellipse.shade(0.98 * a, 0.98 * b) == kLook.card_bgr);  // inside the bounding box, outside the ellipse
  const ScenePlane rectangle = make_blob_plane(T_world_plane, BlobShape::kRectangle, 2 * a, 2 * b, kLook);
  CHECK(rectangle.shade(0.98 * a, 0.98 * b) == kLook.marker_bgr);
  CHECK(rectangle.shade(1.02 * a, 0.0) == kLook.card_bgr);
  const ScenePlane triangle = make_blob_plane(T_world_plane, BlobShape::kTriangle, 2 * a, 2 * b, kLook);
  CHECK(triangle.shade(0.0, 0.95 * b) == kLook.marker_bgr);       // near the apex
  CHECK(triangle.shade(0.9 * a, -0.95 * b) == kLook.marker_bgr);  // near a base corner
  CHECK(triangle.shade(0.9 * a, 0.9 * b) == kLook.card_bgr);
}
