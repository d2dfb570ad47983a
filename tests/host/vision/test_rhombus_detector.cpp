// The rhombus detector (thesis Tables 4.1, 4.2) on rendered views with known vertices.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "allocation_counter.hpp"
#include "coopnav/vision/rhombus_detector.hpp"
#include "rhombus_test_scenes.hpp"

using coopnav::CameraIntrinsics;
using coopnav::deg_to_rad;
using namespace coopnav::vision;
using namespace coopnav::test;
namespace sim = coopnav::sim;

namespace {

struct View {
  double distance_m, lateral_m, humanoid_yaw_deg, camera_pitch_deg, camera_roll_deg;
};

// Views of the marker 1.0 .. 1.8 m away (at 640x480: 67 .. 120 px across),
// humanoid turned up to 35°, camera pitched and off to the side.
const View kViews[] = {
    {1.0, 0.00, 0.0, 0.0, 0.0},  {1.2, 0.10, 20.0, 5.0, 0.0},   {1.4, -0.15, -30.0, -4.0, 0.0},
    {1.6, 0.05, 35.0, 8.0, 0.0}, {1.8, -0.05, -10.0, 0.0, 0.0}, {1.3, 0.20, 10.0, 12.0, 0.0},
};
// At 640x480 (rendering dominates the test's run time) three of them: the
// nearest, a turned one and the farthest (60 px across).
const View kViews640[] = {kViews[0], kViews[3], kViews[4]};

struct Rendered {
  cv::Mat image;
  std::array<Eigen::Vector2d, 4> truth_px;
};

Rendered render_view(const CameraIntrinsics& k, const View& v, const sim::RenderOptions& o) {
  const sim::HumanoidLook body;
  const sim::RhombusMarkerLook look;
  const Eigen::Isometry3d T_world_humanoid = humanoid_at(0.0, 0.0, deg_to_rad(v.humanoid_yaw_deg));
  const Eigen::Isometry3d T_world_marker = sim::T_world_marker_on_humanoid(T_world_humanoid, body);
  // Camera `distance_m` behind the marker, `lateral_m` to the side, turned
  // towards it, raised so that pitching down by camera_pitch_deg keeps it centred.
  const double pitch_rad = deg_to_rad(v.camera_pitch_deg);
  const Eigen::Isometry3d T_world_camera = camera_behind_marker(
      v.distance_m, v.lateral_m, T_world_marker.translation().z() + v.distance_m * std::tan(pitch_rad),
      std::atan2(v.lateral_m, v.distance_m), pitch_rad);
  Rendered r;
  sim::render(k, T_world_camera, humanoid_scene(T_world_humanoid, body, look), o, r.image);
  CHECK(sim::true_vertices_px(k, T_world_camera, T_world_marker, look.geometry, r.truth_px));
  return r;
}

double squared_vertex_error(const RhombusDetection& d, const std::array<Eigen::Vector2d, 4>& truth) {
  double s = 0.0;
  for (std::size_t i = 0; i < 4; ++i) s += (d.vertices_px[i] - truth[i]).squaredNorm();
  return s;
}

// RMS vertex error over `views` at one resolution; every view must be found.
template <std::size_t N>
double rms_vertex_error_px(int width_px, double min_size_px, const View (&views)[N]) {
  const CameraIntrinsics k = camera_of_width(width_px);
  double sum_sq = 0.0;
  int n = 0;
  std::uint32_t seed = 1;
  for (const View& v : views) {
    sim::RenderOptions o = harsh_options(seed++);
    o.supersample = width_px >= 640 ? 3 : 4;
    const Rendered r = render_view(k, v, o);
    CHECK((r.truth_px[2] - r.truth_px[0]).norm() >= min_size_px);
    RhombusDetector detector;
    RhombusDetection d;
    const RhombusStatus s = detector.detect(r.image, d);
    if (s != RhombusStatus::kFound) FAIL(to_string(detector.last_reject()));
    sum_sq += squared_vertex_error(d, r.truth_px);
    n += 4;
  }
  return std::sqrt(sum_sq / n);
}

}  // namespace

TEST_GROUP(RhombusDetectorAccuracy){};

TEST(RhombusDetectorAccuracy, RmsVertexErrorAtMost0p3PxAt640x480WithNoiseBlurAndLightingGradient) {
  const double rms = rms_vertex_error_px(640, 60.0, kViews640);
  std::printf("\n  rhombus vertices, 640x480, noise 2 gray levels, blur 0.7 px, gradient 30 %%: RMS %.3f px\n", rms);
  CHECK(rms <= 0.3);
}

TEST(RhombusDetectorAccuracy, ReportsTheFigureAt320x240) {
  const double rms = rms_vertex_error_px(320, 30.0, kViews);
  std::printf("\n  rhombus vertices, 320x240 (markers 33..60 px): RMS %.3f px\n", rms);
  CHECK(rms <= 0.6);
}

TEST(RhombusDetectorAccuracy, ReportsTheFigureAt160x120) {
  const double rms = rms_vertex_error_px(160, 15.0, kViews);
  std::printf("\n  rhombus vertices, 160x120 (markers 17..30 px): RMS %.3f px\n", rms);
  CHECK(rms <= 1.5);
}

namespace {

CameraIntrinsics kQvga = camera_of_width(320);

sim::RenderOptions mild_options() {
  sim::RenderOptions o;
  o.supersample = 2;
  o.noise_sigma_gray_levels = 2.0;
  return o;
}

cv::Mat render_scene(const sim::Scene& scene, const Eigen::Isometry3d& T_world_camera) {
  cv::Mat img;
  sim::render(kQvga, T_world_camera, scene, mild_options(), img);
  return img;
}

const Eigen::Isometry3d kHumanoid = humanoid_at(0.0, 0.0, 0.0);
const double kMarkerHeight_m = sim::HumanoidLook{}.mount.centre_height_m;

// A marker-coloured blob on a card where the marker would be, facing the camera.
sim::Scene blob_scene(sim::BlobShape shape, double width_m, double height_m) {
  sim::Scene scene;
  scene.background_bgr = cv::Vec3f(0.75f, 0.72f, 0.70f);
  scene.planes.push_back(sim::make_plain_floor(cv::Vec3f(0.55f, 0.55f, 0.55f)));
  const Eigen::Isometry3d T_world_blob = sim::T_world_marker_on_humanoid(kHumanoid, sim::HumanoidLook{});
  scene.planes.push_back(sim::make_blob_plane(T_world_blob, shape, width_m, height_m, sim::RhombusMarkerLook{}));
  return scene;
}

RhombusStatus detect_once(const cv::Mat& img, RhombusDetector& detector) {
  RhombusDetection d;
  return detector.detect(img, d);
}

}  // namespace

TEST_GROUP(RhombusDetectorRejects){};

TEST(RhombusDetectorRejects, FrameWithoutMarkerGivesNotFound) {
  sim::Scene scene;
  scene.background_bgr = cv::Vec3f(0.75f, 0.72f, 0.70f);
  scene.planes.push_back(sim::make_plain_floor(cv::Vec3f(0.55f, 0.55f, 0.55f)));
  RhombusDetector detector;
  CHECK(RhombusStatus::kNotFound ==
        detect_once(render_scene(scene, camera_behind_marker(1.2, 0.0, kMarkerHeight_m)), detector));
  CHECK(RhombusReject::kNoMemberPixel == detector.last_reject());
}

TEST(RhombusDetectorRejects, MarkerCutByTheImageBorderGivesNotFound) {
  const sim::Scene scene = humanoid_scene(kHumanoid, sim::HumanoidLook{}, sim::RhombusMarkerLook{});
  // Turned 26° right: the marker's centre (half-width 25 px) sits 13 px inside the left border.
  const cv::Mat img = render_scene(scene, camera_behind_marker(1.2, 0.0, kMarkerHeight_m, coopnav::deg_to_rad(-26.0)));
  RhombusDetector detector;
  CHECK(RhombusStatus::kNotFound == detect_once(img, detector));
  CHECK(RhombusReject::kTouchesBorder == detector.last_reject());
}

TEST(RhombusDetectorRejects, SimilarColouredEllipseGivesNotFound) {
  RhombusDetector detector;
  CHECK(RhombusStatus::kNotFound == detect_once(render_scene(blob_scene(sim::BlobShape::kEllipse, 0.20, 0.16),
                                                             camera_behind_marker(1.2, 0.0, kMarkerHeight_m)),
                                                detector));
  CHECK(RhombusReject::kEdgesNotStraight == detector.last_reject());
}

TEST(RhombusDetectorRejects, SimilarColouredRectangleGivesNotFound) {
  RhombusDetector detector;
  CHECK(RhombusStatus::kNotFound == detect_once(render_scene(blob_scene(sim::BlobShape::kRectangle, 0.20, 0.16),
                                                             camera_behind_marker(1.2, 0.0, kMarkerHeight_m)),
                                                detector));
  CHECK(RhombusReject::kNoMemberPixel != detector.last_reject());  // the blob was seen and examined
}

TEST(RhombusDetectorRejects, SimilarColouredTriangleGivesNotFound) {
  RhombusDetector detector;
  CHECK(RhombusStatus::kNotFound == detect_once(render_scene(blob_scene(sim::BlobShape::kTriangle, 0.20, 0.16),
                                                             camera_behind_marker(1.2, 0.0, kMarkerHeight_m)),
                                                detector));
  CHECK(RhombusReject::kNoMemberPixel != detector.last_reject());  // the blob was seen and examined
}

TEST(RhombusDetectorRejects, UnsupportedImageTypeGivesNotFound) {
  const cv::Mat float_image(240, 320, CV_32FC1, cv::Scalar(0.5));
  RhombusDetector detector;
  CHECK(RhombusStatus::kNotFound == detect_once(float_image, detector));
  CHECK(RhombusReject::kUnsupportedImage == detector.last_reject());
}

TEST_GROUP(RhombusDetectorTracking){};

TEST(RhombusDetectorTracking, NextFrameStartsFromTheCentroidInOneAttempt) {
  const cv::Mat img = render_scene(humanoid_scene(kHumanoid, sim::HumanoidLook{}, sim::RhombusMarkerLook{}),
                                   camera_behind_marker(1.2, 0.0, kMarkerHeight_m));
  RhombusDetector detector;
  RhombusDetection first, second;
  CHECK(RhombusStatus::kFound == detector.detect(img, first));
  CHECK(detector.tracking());
  CHECK(RhombusStatus::kFound == detector.detect(img, second));
  LONGS_EQUAL(1, second.attempts);
  CHECK((first.centroid_px - second.centroid_px).norm() < 1e-9);
}

TEST(RhombusDetectorTracking, SeedOutsideTheMarkerIsReacquiredByTheBoundedSearch) {
  const cv::Mat img = render_scene(humanoid_scene(kHumanoid, sim::HumanoidLook{}, sim::RhombusMarkerLook{}),
                                   camera_behind_marker(1.2, 0.0, kMarkerHeight_m));
  RhombusDetector detector;
  RhombusDetection d;
  detector.set_seed(Eigen::Vector2d(160.0 + 35.0, 120.0));  // beside the marker (half-width ~25 px)
  CHECK(RhombusStatus::kFound == detector.detect(img, d));
  CHECK(d.attempts >= 1);
  CHECK((d.centroid_px - Eigen::Vector2d(159.5, 119.5)).norm() < 1.0);
}

TEST(RhombusDetectorTracking, LosingTheMarkerDropsTheTrack) {
  RhombusDetector detector;
  detector.set_seed(Eigen::Vector2d(100.0, 100.0));
  const cv::Mat empty(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  CHECK(RhombusStatus::kNotFound == detect_once(empty, detector));
  CHECK_FALSE(detector.tracking());
}

TEST(RhombusDetectorTracking, GrayImageWithDarkMarkerIsDetected) {
  sim::RhombusMarkerLook dark;
  dark.marker_bgr = cv::Vec3f(0.1f, 0.1f, 0.1f);
  sim::RenderOptions o = mild_options();
  o.gray_output = true;
  cv::Mat img;
  const Eigen::Isometry3d T_world_camera = camera_behind_marker(1.2, 0.0, kMarkerHeight_m);
  sim::render(kQvga, T_world_camera, humanoid_scene(kHumanoid, sim::HumanoidLook{}, dark), o, img);
  RhombusDetectorConfig config;
  config.membership = RhombusMembership::dark_on_light_gray(200.0f);  // gray level < 55: the marker, not the body
  RhombusDetector detector(config);
  RhombusDetection d;
  CHECK(RhombusStatus::kFound == detector.detect(img, d));
  std::array<Eigen::Vector2d, 4> truth;
  CHECK(sim::true_vertices_px(kQvga, T_world_camera, sim::T_world_marker_on_humanoid(kHumanoid, sim::HumanoidLook{}),
                              dark.geometry, truth));
  for (std::size_t i = 0; i < 4; ++i) CHECK((d.vertices_px[i] - truth[i]).norm() < 0.5);
}

TEST(RhombusDetectorTracking, DetectDoesNotAllocate) {
  const cv::Mat img = render_scene(humanoid_scene(kHumanoid, sim::HumanoidLook{}, sim::RhombusMarkerLook{}),
                                   camera_behind_marker(1.2, 0.0, kMarkerHeight_m));
  RhombusDetector detector;
  RhombusDetection d;
  CountAllocations allocations;
  const RhombusStatus found = detector.detect(img, d);    // acquisition by grid
  const RhombusStatus tracked = detector.detect(img, d);  // tracking
  const std::size_t count = allocations.stop().allocations;
  CHECK(RhombusStatus::kFound == found);
  CHECK(RhombusStatus::kFound == tracked);
  LONGS_EQUAL(0, count);
}
