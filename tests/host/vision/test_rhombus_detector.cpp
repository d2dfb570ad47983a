// The rhombus detector (thesis Tables 4.1, 4.2) on rendered views with known vertices.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "allocation_counter.hpp"
#include "coopnav/vision/rhombus_detector.hpp"
#include "rhombus_test_scenes.hpp"

using coopnav::deg_to_rad;
using coopnav::CameraIntrinsics;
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

struct Rendered {
  cv::Mat image;
  std::array<Eigen::Vector2d, 4> truth_px;
};

Rendered render_view(const CameraIntrinsics& k, const View& v, const sim::RenderOptions& o) {
  const sim::HumanoidLook body;
  const sim::RhombusMarkerLook look;
  const Eigen::Isometry3d T_world_humanoid = humanoid_at(0.0, 0.0, deg_to_rad(v.humanoid_yaw_deg));
  const Eigen::Isometry3d T_world_marker = sim::T_world_marker_on_humanoid(T_world_humanoid, body);
  // Camera `distance_m` behind the marker, aimed at it.
  const Eigen::Vector3d marker_centre = T_world_marker.translation();
  const Eigen::Isometry3d T_world_camera =
      camera_behind_marker(v.distance_m, v.lateral_m, marker_centre.z(), std::atan2(-v.lateral_m, v.distance_m),
                           deg_to_rad(v.camera_pitch_deg)) *
      Eigen::Translation3d(0.0, -v.distance_m * std::tan(deg_to_rad(v.camera_pitch_deg)), 0.0);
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

// RMS vertex error over kViews at one resolution; every view must be found.
double rms_vertex_error_px(int width_px, double min_size_px) {
  const CameraIntrinsics k = camera_of_width(width_px);
  double sum_sq = 0.0;
  int n = 0;
  std::uint32_t seed = 1;
  for (const View& v : kViews) {
    const Rendered r = render_view(k, v, harsh_options(seed++));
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
  const double rms = rms_vertex_error_px(640, 60.0);
  std::printf("\n  rhombus vertices, 640x480, noise 2 gray levels, blur 0.7 px, gradient 30 %%: RMS %.3f px\n", rms);
  CHECK(rms <= 0.3);
}

TEST(RhombusDetectorAccuracy, ReportsTheFigureAt320x240) {
  const double rms = rms_vertex_error_px(320, 30.0);
  std::printf("\n  rhombus vertices, 320x240 (markers 33..60 px): RMS %.3f px\n", rms);
  CHECK(rms <= 0.6);
}

TEST(RhombusDetectorAccuracy, ReportsTheFigureAt160x120) {
  const double rms = rms_vertex_error_px(160, 15.0);
  std::printf("\n  rhombus vertices, 160x120 (markers 17..30 px): RMS %.3f px\n", rms);
  CHECK(rms <= 1.5);
}
