// End to end: render the humanoid with its marker at known poses, detect the
// rhombus, solve Kamata's P4P, compose through robot and pan-tilt, and compare
// the humanoid's floor pose with the truth (within 2 cm, 2° at
// 1.5 m, 640x480).
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>

#include "coopnav/sim/marker_renderer.hpp"
#include "coopnav/sim/scene_renderer.hpp"
#include "coopnav/vision/rhombus_detector.hpp"
#include "humanoid_test_rig.hpp"

using coopnav::deg_to_rad;
using coopnav::rad_to_deg;
using coopnav::wrap_angle;
using namespace coopnav::pose;
using namespace coopnav::test;
namespace sim = coopnav::sim;
namespace vision = coopnav::vision;

namespace {

struct Case {
  double lateral_m, relative_yaw_deg, pan_deg;
};

// Humanoids 1.5 m ahead, turned up to 40° away from the line of sight, the
// camera panned towards them.
const Case kCases[] = {{0.0, 0.0, 0.0}, {0.15, 25.0, 5.0}, {-0.10, -40.0, -8.0}};

const Pose2D kRobot{0.4, 0.2, deg_to_rad(15.0)};
constexpr double kTilt_rad = 0.0;

cv::Mat render_humanoid(const HumanoidPoseSetup& s, const Eigen::Isometry3d& T_world_camera, const Pose2D& humanoid,
                        std::uint32_t seed) {
  sim::HumanoidLook body;
  body.mount = s.marker_mount;
  sim::RhombusMarkerLook look;
  look.geometry = s.marker;
  sim::Scene scene;
  scene.background_bgr = cv::Vec3f(0.75f, 0.72f, 0.70f);
  scene.planes.push_back(sim::make_plain_floor(cv::Vec3f(0.55f, 0.55f, 0.55f)));
  sim::add_humanoid_with_marker(scene, to_isometry(humanoid), body, look);
  sim::RenderOptions o;
  o.supersample = 3;
  o.noise_sigma_gray_levels = 2.0;
  o.blur_sigma_px = 0.7;
  o.lighting_gradient_u = 0.2;
  o.noise_seed = seed;
  cv::Mat img;
  sim::render(s.camera, T_world_camera, scene, o, img);
  return img;
}

}  // namespace

TEST_GROUP(HumanoidEndToEnd){};

TEST(HumanoidEndToEnd, RecoversTheHumanoidsFloorPoseWithin2cmAnd2DegAt1p5m) {
  HumanoidPoseSetup s = vga_setup();
  s.vertex_sigma_px = 0.5;
  vision::RhombusDetector detector;
  std::uint32_t seed = 11;
  for (const Case& c : kCases) {
    const double pan_rad = deg_to_rad(c.pan_deg);
    const Pose2D truth = humanoid_ahead(kRobot, pan_rad, 1.5, c.lateral_m, deg_to_rad(c.relative_yaw_deg));
    const cv::Mat img = render_humanoid(s, T_world_camera_of(s, kRobot, pan_rad, kTilt_rad), truth, seed++);

    vision::RhombusDetection d;
    if (detector.detect(img, d) != vision::RhombusStatus::kFound) FAIL(vision::to_string(detector.last_reject()));
    HumanoidPoseEstimate e;
    CHECK(HumanoidPoseStatus::kOk ==
          estimate_humanoid_pose(s, d.vertices_px, kRobot, pan_rad, kTilt_rad, Eigen::Matrix3d::Zero(), e));

    const double position_error_m = std::hypot(e.world_humanoid.x_m - truth.x_m, e.world_humanoid.y_m - truth.y_m);
    const double yaw_error_rad = std::abs(wrap_angle(e.world_humanoid.yaw_rad - truth.yaw_rad));
    std::printf(
        "\n  humanoid at 1.5 m, turned %+.0f deg: position error %.2f cm, yaw error %.2f deg"
        " (predicted 1-sigma for 0.5 px vertex noise: %.2f cm, %.2f deg)",
        c.relative_yaw_deg, 100.0 * position_error_m, rad_to_deg(yaw_error_rad),
        100.0 * std::sqrt(e.covariance(0, 0) + e.covariance(1, 1)), rad_to_deg(std::sqrt(e.covariance(2, 2))));
    CHECK(position_error_m <= 0.02);
    CHECK(yaw_error_rad <= deg_to_rad(2.0));
  }
  std::printf("\n");
}
