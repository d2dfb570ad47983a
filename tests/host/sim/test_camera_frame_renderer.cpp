// Fast camera frames (CameraFrameRenderer, CameraRayCache) against the
// reference ray caster sim::render over the same scenes, and the world's
// cameras on the bundled mission scenario.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <CppUTest/TestHarness.h>
#include <opencv2/core.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/sim/camera_frame_renderer.hpp"
#include "coopnav/sim/camera_ray_cache.hpp"
#include "coopnav/sim/flat_patch.hpp"
#include "coopnav/sim/floor_renderer.hpp"
#include "coopnav/sim/marker_renderer.hpp"
#include "coopnav/sim/scene_renderer.hpp"
#include "coopnav/sim/world.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace sim = coopnav::sim;
using coopnav::CameraIntrinsics;

namespace {

CameraIntrinsics camera(int w, int h, double hfov_rad, double k1 = 0.0, double k2 = 0.0, double p1 = 0.0) {
  CameraIntrinsics k;
  k.width_px = w;
  k.height_px = h;
  k.fx = k.fy = (w / 2.0) / std::tan(hfov_rad / 2.0);
  k.cx = (w - 1) / 2.0;
  k.cy = (h - 1) / 2.0;
  k.k1 = k1;
  k.k2 = k2;
  k.p1 = p1;
  return k;
}

// Camera at (x, y, z) looking along yaw (CCW from world x), pitched down by pitch_rad.
Eigen::Isometry3d camera_pose(double x, double y, double z, double yaw_rad, double pitch_rad) {
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  Eigen::Matrix3d R_body_camera;  // body: x forward, y left, z up
  R_body_camera.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R_body_camera.col(1) = Eigen::Vector3d(-s, 0.0, -c);
  R_body_camera.col(2) = Eigen::Vector3d(c, 0.0, -s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_body_camera;
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

sim::FloorAppearance appearance() {
  sim::FloorAppearance a;
  a.line_width_m = 0.02;
  a.tile_bgr = cv::Vec3f(0.80f, 0.82f, 0.85f);
  a.line_bgr = cv::Vec3f(0.20f, 0.15f, 0.10f);
  return a;
}

std::vector<sim::FloorLine> lines() {
  sim::FloorGrid g;
  g.spacing_x_m = g.spacing_y_m = 0.5;
  g.count_x = g.count_y = 9;
  g.origin_x_m = g.origin_y_m = -2.0;
  g.rotation_rad = 0.2;  // not aligned with the world axes
  return sim::grid_lines(g);
}

sim::FlatPatch uniform(const Eigen::Isometry3d& T_world_patch, sim::PlaneBounds b, cv::Vec3f bgr) {
  sim::FlatPatch p;
  p.T_world_patch = T_world_patch;
  p.bounds = b;
  p.bgr = bgr;
  return p;
}

// Upright patch at (x, y): Rx(pi/2) puts plane y along world z, then yaw about z.
Eigen::Isometry3d upright(double x, double y, double yaw_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(coopnav::kPi / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0.0);
  return T;
}

// The scene: a humanoid (back + marker card, overlapping), a box-like slab,
// a tilted patch that goes through the floor and one behind/beside the camera.
std::vector<sim::FlatPatch> patches() {
  std::vector<sim::FlatPatch> p;
  Eigen::Isometry3d T_world_humanoid = Eigen::Isometry3d::Identity();
  T_world_humanoid.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_humanoid.translation() = Eigen::Vector3d(1.2, 0.1, 0.0);
  for (const sim::FlatPatch& h : sim::humanoid_patches(T_world_humanoid, sim::HumanoidLook{}, sim::RhombusMarkerLook{}))
    p.push_back(h);
  p.push_back(uniform(upright(0.9, 0.6, 1.0), sim::PlaneBounds::rectangle(-0.15, 0.15, 0.0, 0.25),
                      cv::Vec3f(0.4f, 0.5f, 0.6f)));
  Eigen::Isometry3d tilted = Eigen::Isometry3d::Identity();
  tilted.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()).toRotationMatrix();
  tilted.translation() = Eigen::Vector3d(0.7, -0.35, 0.0);  // half of it below the floor
  p.push_back(uniform(tilted, sim::PlaneBounds::rectangle(-0.1, 0.1, -0.1, 0.1), cv::Vec3f(0.9f, 0.1f, 0.9f)));
  p.push_back(uniform(upright(0.0, 0.3, 0.1), sim::PlaneBounds::rectangle(-0.4, 0.4, 0.0, 0.5),
                      cv::Vec3f(0.1f, 0.6f, 0.3f)));  // crosses the camera's plane: partly behind it
  return p;
}

sim::Scene reference_scene(const std::vector<sim::FlatPatch>& p, cv::Vec3f background) {
  sim::Scene s;
  s.planes.push_back(sim::make_floor_plane(lines(), appearance()));
  for (const sim::FlatPatch& f : p) s.planes.push_back(sim::to_scene_plane(f));
  s.background_bgr = background;
  return s;
}

struct Difference {
  double mean_abs = 0.0;
  double fraction_over_1 = 0.0;  // of the channel values differing by more than one level
  int max_abs = 0;
};

Difference difference(const cv::Mat& a, const cv::Mat& b) {
  CHECK(a.size() == b.size() && a.type() == b.type());
  cv::Mat d;
  cv::absdiff(a, b, d);
  d = d.reshape(1);
  Difference r;
  r.mean_abs = cv::mean(d)[0];
  r.fraction_over_1 = static_cast<double>(cv::countNonZero(d > 1)) / static_cast<double>(d.total());
  double max_abs = 0.0;
  cv::minMaxLoc(d, nullptr, &max_abs);
  r.max_abs = static_cast<int>(max_abs);
  return r;
}

const cv::Vec3f kBackground(0.55f, 0.50f, 0.45f);

sim::CameraFrameOptions options(int n, bool gray) {
  sim::CameraFrameOptions o;
  o.supersample = n;
  o.gray_output = gray;
  o.background_bgr = kBackground;
  return o;
}

void check_matches_reference(const CameraIntrinsics& k, int n, bool gray, const Eigen::Isometry3d& T_world_camera) {
  const std::vector<sim::FlatPatch> p = patches();
  sim::CameraFrameRenderer fast(k, options(n, gray), lines(), appearance());
  cv::Mat mine, reference;
  fast.render(T_world_camera, p, 0.0, 1, mine);
  sim::RenderOptions o;
  o.supersample = n;
  o.gray_output = gray;
  sim::render(k, T_world_camera, reference_scene(p, kBackground), o, reference);
  const Difference d = difference(mine, reference);
  // Float rounding moves at most a few sub-samples at edges across them.
  CHECK_TEXT(d.fraction_over_1 < 0.002, "too many pixels differ from the reference");
  CHECK_TEXT(d.mean_abs < 0.1, "mean difference from the reference too large");
  // The scene really is varied here: it is not a uniform image.
  cv::Scalar mean, stddev;
  cv::meanStdDev(reference.reshape(1), mean, stddev);
  CHECK(stddev[0] > 10.0);
}

}  // namespace

TEST_GROUP(CameraRayCache){};

TEST(CameraRayCache, RaysAreTheUnprojectedSubSampleCentresOfAnUndistortedCamera) {
  const CameraIntrinsics k = camera(16, 12, 1.0);
  const sim::CameraRayCache cache(k, 3);
  LONGS_EQUAL(48, cache.sample_cols());
  LONGS_EQUAL(36, cache.sample_rows());
  LONGS_EQUAL(CV_64FC2, cache.rays64().type());
  LONGS_EQUAL(CV_32FC2, cache.rays32().type());
  for (int r = 0; r < cache.sample_rows(); ++r) {
    for (int c = 0; c < cache.sample_cols(); ++c) {
      // Sample (c, r) is sub-sample (c mod 3, r mod 3) of pixel (c / 3, r / 3).
      const Eigen::Vector3d ray = coopnav::unproject(k, Eigen::Vector2d((c + 0.5) / 3.0 - 0.5, (r + 0.5) / 3.0 - 0.5));
      const cv::Vec2d got = cache.rays64().at<cv::Vec2d>(r, c);
      DOUBLES_EQUAL(ray.x(), got[0], 1e-12);
      DOUBLES_EQUAL(ray.y(), got[1], 1e-12);
      DOUBLES_EQUAL(ray.x(), static_cast<double>(cache.rays32().at<cv::Vec2f>(r, c)[0]), 1e-6);
    }
  }
}

TEST(CameraRayCache, DistortedRaysProjectBackToTheirSubSamples) {
  const CameraIntrinsics k = camera(40, 30, 1.2, -0.3, 0.08, 0.004);
  const sim::CameraRayCache cache(k, 2);
  const sim::CornerRays corners = sim::corner_rays(k);
  double worst_px = 0.0;
  for (int r = 0; r < cache.sample_rows(); ++r) {
    for (int c = 0; c < cache.sample_cols(); ++c) {
      const cv::Vec2d ray = cache.rays64().at<cv::Vec2d>(r, c);
      // Bit for bit the reference renderer's ray (sim::render uses sub_sample_ray too).
      double rx = 0.0, ry = 0.0;
      sim::sub_sample_ray(corners, c / 2, r / 2, c % 2, r % 2, 2, rx, ry);
      CHECK(rx == ray[0] && ry == ray[1]);
      Eigen::Vector2d uv;
      CHECK(coopnav::project(k, Eigen::Vector3d(ray[0], ray[1], 1.0), uv));
      worst_px = std::max(worst_px, (uv - Eigen::Vector2d((c + 0.5) / 2.0 - 0.5, (r + 0.5) / 2.0 - 0.5)).norm());
    }
  }
  // Bilinear interpolation between corner rays and unproject's fixed
  // iterations: a few thousandths of a pixel on this strongly distorted lens.
  CHECK(worst_px < 0.02);
}

TEST(CameraRayCache, SampleBoxHoldsEverySampleInTheRangeAndLittleElse) {
  const CameraIntrinsics k = camera(40, 30, 1.2, -0.3, 0.08, 0.004);
  const sim::CameraRayCache cache(k, 2);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> centre(-0.7, 0.7), half(0.01, 0.2);
  int tight = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const double cx = centre(rng), cy = centre(rng) * 0.75, hx = half(rng), hy = half(rng);
    cv::Rect box;
    const bool any = cache.sample_box(cx - hx, cx + hx, cy - hy, cy + hy, box);
    int inside = 0, outside_box = 0;
    for (int r = 0; r < cache.sample_rows(); ++r)
      for (int c = 0; c < cache.sample_cols(); ++c) {
        const cv::Vec2d ray = cache.rays64().at<cv::Vec2d>(r, c);
        if (std::abs(ray[0] - cx) <= hx && std::abs(ray[1] - cy) <= hy) {
          ++inside;
          if (!box.contains(cv::Point(c, r))) ++outside_box;
        }
      }
    LONGS_EQUAL(0, outside_box);
    if (inside > 0) CHECK(any);
    if (any && inside > 0 && box.area() < 3 * inside + 8 * (box.width + box.height)) ++tight;
  }
  CHECK(tight >= 40);  // the box follows the range, not the whole image
  cv::Rect box;
  CHECK_FALSE(cache.sample_box(5.0, 6.0, 0.0, 0.1, box));  // far outside the view
}

TEST(CameraRayCache, BadSizeThrows) {
  CHECK_THROWS(std::invalid_argument, sim::CameraRayCache(camera(0, 10, 1.0), 2));
  CHECK_THROWS(std::invalid_argument, sim::CameraRayCache(camera(10, 10, 1.0), 0));
}

TEST_GROUP(CameraFrameRenderer){};

TEST(CameraFrameRenderer, MarkerCameraWithDistortionMatchesTheReference) {
  // Looking across the floor towards the horizon: the humanoid, the slab, the
  // tilted patch through the floor, the patch partly behind the camera.
  check_matches_reference(camera(80, 60, 1.2, -0.25, 0.05, 0.003), 2, false, camera_pose(-0.1, 0.0, 0.35, 0.15, 0.1));
}

TEST(CameraFrameRenderer, FloorCameraGrayMatchesTheReference) {
  check_matches_reference(camera(64, 48, 1.0), 2, true, camera_pose(0.45, -0.2, 0.3, 0.0, 1.0));
}

TEST(CameraFrameRenderer, SupersampleOneAndThreeMatchTheReference) {
  check_matches_reference(camera(48, 36, 1.0), 1, false, camera_pose(0.2, 0.1, 0.4, 0.3, 0.3));
  check_matches_reference(camera(48, 36, 1.0, 0.1), 3, true, camera_pose(0.2, 0.1, 0.4, 0.3, 0.3));
}

TEST(CameraFrameRenderer, CameraBelowTheFloorSeesItsUnderside) {
  // Looking up from below: the reference hits the floor from underneath too.
  check_matches_reference(camera(40, 30, 1.0), 2, false, camera_pose(0.3, 0.0, -0.4, 0.0, -1.2));
}

TEST(CameraFrameRenderer, APatchReachingBehindTheCameraIsDrawnWhereItIsInFront) {
  // A wall 0.31 m to the left of the camera, from 1 m behind it to 2 m
  // ahead: its corners behind the camera cannot be projected; clipped, the
  // wall still fills the left of the view. (Not 0.3 m, the camera's height:
  // the wall's foot would then image on the diagonal of the sub-sample grid,
  // every sample there an exact tie between wall and floor.)
  const CameraIntrinsics k = camera(48, 36, 1.2);
  const std::vector<sim::FlatPatch> wall = {
      uniform(upright(0.5, 0.31, 0.0), sim::PlaneBounds::rectangle(-1.5, 1.5, 0.0, 0.57), cv::Vec3f(0.1f, 0.9f, 0.1f))};
  const Eigen::Isometry3d T = camera_pose(0.0, 0.0, 0.3, 0.0, 0.0);
  sim::CameraFrameRenderer fast(k, options(2, false), lines(), appearance());
  cv::Mat mine, reference;
  fast.render(T, wall, 0.0, 1, mine);
  sim::RenderOptions o;
  o.supersample = 2;
  sim::render(k, T, reference_scene(wall, kBackground), o, reference);
  const Difference d = difference(mine, reference);
  CHECK(d.fraction_over_1 < 0.002);
  cv::Mat green;
  cv::inRange(mine, cv::Scalar(0, 200, 0), cv::Scalar(60, 255, 60), green);
  CHECK(cv::countNonZero(green) > k.width_px * k.height_px / 10);
  CHECK(cv::countNonZero(green.colRange(k.width_px / 2, k.width_px)) == 0);  // only on the left
}

TEST(CameraFrameRenderer, FloorCameraTestsOnlyTheLinesNearItsView) {
  sim::CameraFrameRenderer fast(camera(64, 48, 1.0), options(2, true), lines(), appearance());
  cv::Mat img;
  fast.render(camera_pose(0.45, -0.2, 0.3, 0.0, 1.0), {}, 0.0, 1, img);
  const std::size_t looking_down = fast.lines_tested();
  CHECK(looking_down >= 1);  // a joint is in view ...
  CHECK(looking_down <= 6);  // ... but most of the 18 lines are not
  // Towards the horizon more lines reach the view, but each joint is tested
  // only over the box of its band, far fewer samples than the whole image each.
  fast.render(camera_pose(0.45, -0.2, 0.3, 0.0, 0.1), {}, 0.0, 1, img);
  CHECK(fast.lines_tested() > looking_down);
  const std::size_t samples = static_cast<std::size_t>(fast.rays().sample_cols() * fast.rays().sample_rows());
  CHECK(fast.line_samples() < fast.lines_tested() * samples / 2);
}

TEST(CameraFrameRenderer, APatchCostsOnlyTheSamplesItCanCover) {
  sim::CameraFrameRenderer fast(camera(80, 60, 1.0), options(2, false), lines(), appearance());
  const std::vector<sim::FlatPatch> p = {uniform(upright(3.0, 0.0, coopnav::kPi / 2.0),
                                                 sim::PlaneBounds::rectangle(-0.2, 0.2, 0.1, 0.5),
                                                 cv::Vec3f(0, 0, 1))};  // red
  cv::Mat img;
  fast.render(camera_pose(0.0, 0.0, 0.3, 0.0, 0.0), p, 0.0, 1, img);
  // Facing the camera 3 m ahead, 0.4 m square: ~10 x 10 px (fx = 73 px), i.e.
  // ~400 of the 19,200 samples.
  CHECK(fast.patch_samples() > 300);
  CHECK(fast.patch_samples() < 700);
  cv::Mat red;
  cv::inRange(img, cv::Scalar(0, 0, 200), cv::Scalar(60, 60, 255), red);
  CHECK(cv::countNonZero(red) >= 64);  // and it is drawn
  // Out of view (behind the camera): nothing.
  fast.render(camera_pose(0.0, 0.0, 0.3, coopnav::kPi, 0.0), p, 0.0, 1, img);
  LONGS_EQUAL(0, fast.patch_samples());
}

TEST(CameraFrameRenderer, SameSeedSameBytesAndTheNoiseHasItsSigma) {
  sim::CameraFrameRenderer fast(camera(64, 48, 1.0), options(2, true), lines(), appearance());
  const Eigen::Isometry3d T = camera_pose(0.45, -0.2, 0.3, 0.0, 1.0);
  cv::Mat clean, a, b, c;
  fast.render(T, {}, 0.0, 1, clean);
  fast.render(T, {}, 6.0, 11, a);
  fast.render(T, {}, 6.0, 11, b);
  fast.render(T, {}, 6.0, 12, c);
  LONGS_EQUAL(0, cv::norm(a, b, cv::NORM_L1));
  CHECK(cv::norm(a, c, cv::NORM_L1) > 0);
  cv::Mat diff;
  cv::subtract(a, clean, diff, cv::noArray(), CV_32F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(diff, mean, stddev);
  DOUBLES_EQUAL(0.0, mean[0], 0.3);
  DOUBLES_EQUAL(6.0, stddev[0], 0.4);
}

TEST(CameraFrameRenderer, OutputBufferIsReusedAndTypesAreRight) {
  sim::CameraFrameRenderer bgr(camera(40, 30, 1.0), options(2, false), lines(), appearance());
  sim::CameraFrameRenderer gray(camera(40, 30, 1.0), options(2, true), lines(), appearance());
  cv::Mat out;
  bgr.render(camera_pose(0.0, 0.0, 0.3, 0.0, 0.5), {}, 2.0, 1, out);
  LONGS_EQUAL(CV_8UC3, out.type());
  LONGS_EQUAL(40, out.cols);
  LONGS_EQUAL(30, out.rows);
  const std::uint8_t* data = out.data;
  bgr.render(camera_pose(0.1, 0.0, 0.3, 0.0, 0.5), {}, 2.0, 2, out);
  CHECK(data == out.data);
  cv::Mat g;
  gray.render(camera_pose(0.0, 0.0, 0.3, 0.0, 0.5), {}, 0.0, 1, g);
  LONGS_EQUAL(CV_8UC1, g.type());
}

TEST(CameraFrameRenderer, BadPatchesThrow) {
  sim::CameraFrameRenderer fast(camera(40, 30, 1.0), options(2, false), lines(), appearance());
  cv::Mat out;
  const std::vector<sim::FlatPatch> unbounded = {
      uniform(Eigen::Isometry3d::Identity(), sim::PlaneBounds::unbounded(), cv::Vec3f(1, 1, 1))};
  CHECK_THROWS(std::invalid_argument, fast.render(camera_pose(0, 0, 0.3, 0, 0.5), unbounded, 0.0, 1, out));
  std::vector<sim::FlatPatch> rhombus = {
      uniform(upright(1, 0, 0), sim::PlaneBounds::rectangle(-0.1, 0.1, 0, 0.2), cv::Vec3f(1, 1, 1))};
  rhombus[0].shade = sim::FlatPatch::Shade::kRhombus;  // half diagonals left at 0
  CHECK_THROWS(std::invalid_argument, fast.render(camera_pose(0, 0, 0.3, 0, 0.5), rhombus, 0.0, 1, out));
}

TEST_GROUP(MissionCameras){};

TEST(MissionCameras, TheBundledMissionScenarioFramesMatchTheReference) {
  // straight5m: 160x120 floor camera, 320x240 marker camera, 29 floor lines,
  // the humanoid 1.2 m ahead: the frames the host loop sees in the main job.
  sim::WorldScenario ws = sim::load_world_scenario(std::string(COOPNAV_SCENARIO_DIR) + "/straight5m.yaml");
  ws.scenario.camera_floor.noise_sigma_gray = 0.0;
  ws.world.camera_marker.noise_sigma_gray = 0.0;
  sim::SimWorldOptions options;
  options.irtrans = false;
  sim::SimWorld world(ws, 1, options);
  for (const sim::SimCamera camera : {sim::SimCamera::kFloor, sim::SimCamera::kMarker}) {
    cv::Mat fast, reference;
    if (camera == sim::SimCamera::kFloor) {
      world.render_floor(fast);
    } else {
      world.render_marker(fast);
    }
    world.render_reference(camera, reference);
    const Difference d = difference(fast, reference);
    CHECK_TEXT(d.fraction_over_1 < 0.002, "too many pixels differ from the reference");
    CHECK_TEXT(d.mean_abs < 0.1, "mean difference from the reference too large");
    cv::Scalar mean, stddev;
    cv::meanStdDev(reference.reshape(1), mean, stddev);
    CHECK(stddev[0] > 10.0);
  }
  // The marker is in the marker camera's view: red pixels (R well above G, B).
  cv::Mat bgr, red;
  world.render_marker(bgr);
  cv::inRange(bgr, cv::Scalar(0, 0, 120), cv::Scalar(90, 90, 255), red);
  CHECK(cv::countNonZero(red) > 200);
}
