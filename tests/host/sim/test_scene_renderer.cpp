// Scene renderer: coverage, occlusion, bounds, distortion, options.
#include <stdexcept>

#include <CppUTest/TestHarness.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "coopnav/sim/scene_renderer.hpp"

namespace {

using coopnav::CameraIntrinsics;
using coopnav::sim::PlaneBounds;
using coopnav::sim::render;
using coopnav::sim::RenderOptions;
using coopnav::sim::Scene;
using coopnav::sim::ScenePlane;

constexpr double kFocalPx = 100.0;
constexpr double kHeightM = 1.0;  // camera above the floor, looking straight down

CameraIntrinsics small_camera() {
  CameraIntrinsics k;
  k.fx = k.fy = kFocalPx;
  k.cx = 19.5;
  k.cy = 14.5;
  k.width_px = 40;
  k.height_px = 30;
  return k;
}

// Camera at height kHeightM looking down: camera z = world -z, camera x = world x,
// camera y = world -y.
Eigen::Isometry3d T_world_camera_looking_down() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  T.linear() = R;
  T.translation() = Eigen::Vector3d(0, 0, kHeightM);
  return T;
}

ScenePlane uniform_plane(float gray, double z_m, PlaneBounds bounds = PlaneBounds::unbounded()) {
  ScenePlane p;
  p.T_world_plane.translation() = Eigen::Vector3d(0, 0, z_m);
  p.bounds = bounds;
  p.shade = [gray](double, double) { return cv::Vec3f(gray, gray, gray); };
  return p;
}

// World x of the floor point that images at column u (camera looking down).
double floor_x_at_column(const CameraIntrinsics& k, double u) { return (u - k.cx) / k.fx * kHeightM; }

RenderOptions no_aa() {
  RenderOptions o;
  o.supersample = 1;
  return o;
}

}  // namespace

TEST_GROUP(SceneRenderer){};

TEST(SceneRenderer, EdgeInsidePixelGivesPartialCoverageOfSubSamples) {
  const CameraIntrinsics k = small_camera();
  // White for world x < edge, black beyond; the edge images at u = 10.25, so
  // with 4x4 sub-samples at u = 9.625, 9.875, 10.125, 10.375 pixel 10 is 3/4 white.
  const double edge_x_m = floor_x_at_column(k, 10.25);
  Scene scene;
  ScenePlane p;
  p.shade = [edge_x_m](double x, double) { return x < edge_x_m ? cv::Vec3f(1, 1, 1) : cv::Vec3f(0, 0, 0); };
  scene.planes.push_back(p);
  RenderOptions o;
  o.supersample = 4;
  cv::Mat img;
  render(k, T_world_camera_looking_down(), scene, o, img);
  CHECK_EQUAL(CV_8UC3, img.type());
  const int v = 15;
  LONGS_EQUAL(255, img.at<cv::Vec3b>(v, 9)[1]);
  LONGS_EQUAL(191, img.at<cv::Vec3b>(v, 10)[1]);  // round(0.75 * 255)
  LONGS_EQUAL(0, img.at<cv::Vec3b>(v, 11)[1]);
}

TEST(SceneRenderer, NearestPlaneOccludesFartherPlane) {
  Scene scene;
  scene.planes.push_back(uniform_plane(0.2f, 0.0));
  scene.planes.push_back(uniform_plane(0.8f, 0.5));  // nearer to the camera at z = 1
  cv::Mat img;
  render(small_camera(), T_world_camera_looking_down(), scene, no_aa(), img);
  LONGS_EQUAL(204, img.at<cv::Vec3b>(15, 20)[0]);
}

TEST(SceneRenderer, RayOutsidePlaneBoundsSeesWhatIsBehindOrTheBackground) {
  Scene scene;
  scene.background_bgr = cv::Vec3f(0.0f, 0.0f, 1.0f);  // red
  // A patch covering only world x >= 0 (image columns u >= cx).
  scene.planes.push_back(uniform_plane(1.0f, 0.0, PlaneBounds::rectangle(0.0, 10.0, -10.0, 10.0)));
  cv::Mat img;
  render(small_camera(), T_world_camera_looking_down(), scene, no_aa(), img);
  CHECK(img.at<cv::Vec3b>(15, 5) == cv::Vec3b(0, 0, 255));
  CHECK(img.at<cv::Vec3b>(15, 35) == cv::Vec3b(255, 255, 255));
}

TEST(SceneRenderer, LensDistortionMovesImageOfAPointToWhereProjectPutsIt) {
  CameraIntrinsics k = small_camera();
  k.width_px = 80;
  k.height_px = 60;
  k.cx = 39.5;
  k.cy = 29.5;
  k.k1 = -0.3;
  k.k2 = 0.08;
  k.p1 = 0.004;
  // A small bright square on the floor, off-centre where distortion is strong.
  const double x0 = 0.3, y0 = -0.2, half = 0.01;
  Scene scene;
  ScenePlane p;
  p.shade = [&](double x, double y) {
    return (std::abs(x - x0) < half && std::abs(y - y0) < half) ? cv::Vec3f(1, 1, 1) : cv::Vec3f(0, 0, 0);
  };
  scene.planes.push_back(p);
  RenderOptions o;
  o.supersample = 8;
  o.gray_output = true;
  cv::Mat img;
  const Eigen::Isometry3d T_world_camera = T_world_camera_looking_down();
  render(k, T_world_camera, scene, o, img);
  const cv::Moments m = cv::moments(img);
  Eigen::Vector2d expected;
  CHECK(coopnav::project(k, T_world_camera.inverse() * Eigen::Vector3d(x0, y0, 0), expected));
  DOUBLES_EQUAL(expected.x(), m.m10 / m.m00, 0.1);
  DOUBLES_EQUAL(expected.y(), m.m01 / m.m00, 0.1);
  // Without distortion the image of the point would be elsewhere by more than a pixel.
  CHECK(std::abs(expected.x() - (k.cx + kFocalPx * x0)) > 1.0);
}

TEST(SceneRenderer, SameNoiseSeedGivesSameImageAndSigmaIsHonoured) {
  Scene scene;
  scene.planes.push_back(uniform_plane(0.5f, 0.0));
  RenderOptions o = no_aa();
  o.gray_output = true;
  o.noise_sigma_gray_levels = 8.0;
  o.noise_seed = 7;
  cv::Mat a, b, c;
  render(small_camera(), T_world_camera_looking_down(), scene, o, a);
  render(small_camera(), T_world_camera_looking_down(), scene, o, b);
  o.noise_seed = 8;
  render(small_camera(), T_world_camera_looking_down(), scene, o, c);
  LONGS_EQUAL(0, cv::norm(a, b, cv::NORM_L1));
  CHECK(cv::norm(a, c, cv::NORM_L1) > 0);
  cv::Scalar mean, stddev;
  cv::meanStdDev(a, mean, stddev);
  DOUBLES_EQUAL(127.5, mean[0], 1.5);
  DOUBLES_EQUAL(8.0, stddev[0], 1.0);
}

TEST(SceneRenderer, LightingGradientScalesBrightnessAcrossTheImage) {
  Scene scene;
  scene.planes.push_back(uniform_plane(0.5f, 0.0));
  RenderOptions o = no_aa();
  o.gray_output = true;
  o.lighting_gradient_u = 0.4;  // -20 % at the left edge, +20 % at the right edge
  cv::Mat img;
  const CameraIntrinsics k = small_camera();
  render(k, T_world_camera_looking_down(), scene, o, img);
  CHECK_EQUAL(CV_8UC1, img.type());
  LONGS_EQUAL(102, img.at<std::uint8_t>(10, 0));               // 0.5 * 0.8 * 255
  LONGS_EQUAL(153, img.at<std::uint8_t>(10, k.width_px - 1));  // 0.5 * 1.2 * 255
}

TEST(SceneRenderer, BlurSpreadsASharpEdge) {
  const CameraIntrinsics k = small_camera();
  const double edge_x_m = floor_x_at_column(k, 19.5);  // between columns 19 and 20
  Scene scene;
  ScenePlane p;
  p.shade = [edge_x_m](double x, double) { return x < edge_x_m ? cv::Vec3f(1, 1, 1) : cv::Vec3f(0, 0, 0); };
  scene.planes.push_back(p);
  RenderOptions o = no_aa();
  o.gray_output = true;
  cv::Mat sharp, blurred;
  render(k, T_world_camera_looking_down(), scene, o, sharp);
  o.blur_sigma_px = 1.5;
  render(k, T_world_camera_looking_down(), scene, o, blurred);
  LONGS_EQUAL(255, sharp.at<std::uint8_t>(15, 19));
  LONGS_EQUAL(0, sharp.at<std::uint8_t>(15, 20));
  CHECK(blurred.at<std::uint8_t>(15, 19) < 230);
  CHECK(blurred.at<std::uint8_t>(15, 20) > 25);
}

TEST(SceneRenderer, BadArgumentsThrow) {
  Scene scene;
  scene.planes.push_back(ScenePlane{});  // no shade function
  cv::Mat img;
  CHECK_THROWS(std::invalid_argument,
               render(small_camera(), T_world_camera_looking_down(), scene, RenderOptions{}, img));
  scene.planes.clear();
  RenderOptions o;
  o.supersample = 0;
  CHECK_THROWS(std::invalid_argument, render(small_camera(), T_world_camera_looking_down(), scene, o, img));
  CameraIntrinsics k = small_camera();
  k.width_px = 0;
  CHECK_THROWS(std::invalid_argument, render(k, T_world_camera_looking_down(), scene, RenderOptions{}, img));
}
