// World simulator: camera images against projected truth, and determinism.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <CppUTest/TestHarness.h>
#include <opencv2/core.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/ir/ir_link.hpp"
#include "coopnav/shared/crc32.hpp"
#include "coopnav/sim/marker_renderer.hpp"
#include "coopnav/sim/world.hpp"
#include "world_test_support.hpp"

namespace sim = coopnav::sim;

namespace {

sim::SimWorldOptions no_ir() {
  sim::SimWorldOptions o;
  o.irtrans = false;
  return o;
}

void point_head(sim::SimWorld& world, float pan_rad, float tilt_rad, double seconds) {
  const int cycles = static_cast<int>(std::lround(seconds / 0.02));
  for (int i = 0; i < cycles; ++i) {
    CHECK(sim::test::send_pan_tilt(world.host_bus_node(), pan_rad, tilt_rad));
    world.step(0.02);
  }
}

// Marker-red coverage of a BGR pixel: R above max(G, B), 0 on the card, ~179 inside.
int redness(const cv::Vec3b& p) {
  return static_cast<int>(p[2]) - std::max(static_cast<int>(p[0]), static_cast<int>(p[1]));
}

// The pixel nearest to uv; false (test failure) when it is outside the image.
bool pixel_at(const cv::Mat& bgr, const Eigen::Vector2d& uv, cv::Vec3b& out) {
  const long u = std::lround(uv.x()), v = std::lround(uv.y());
  if (u < 0 || v < 0 || u >= bgr.cols || v >= bgr.rows) return false;
  out = bgr.at<cv::Vec3b>(static_cast<int>(v), static_cast<int>(u));
  return true;
}

}  // namespace

TEST_GROUP(WorldRender){};

TEST(WorldRender, MarkerVerticesAppearWhereTheCameraModelProjectsThem) {
  sim::SimWorld world(sim::test::world_scenario(), 9, no_ir());
  for (const float pan : {0.0F, 0.15F}) {
    point_head(world, pan, 0.05F, 0.5);
    cv::Mat bgr;
    world.render_marker(bgr);
    LONGS_EQUAL(80, bgr.cols);
    LONGS_EQUAL(60, bgr.rows);
    std::array<Eigen::Vector2d, 4> uv;
    CHECK(sim::true_vertices_px(world.marker_camera_intrinsics(), world.T_world_marker_camera(), world.T_world_marker(),
                                sim::RhombusMarkerLook{}.geometry, uv));
    // Extent of the pixels more than half covered by the rhombus.
    int u_min = 1000, u_max = -1, v_min = 1000, v_max = -1;
    for (int v = 0; v < bgr.rows; ++v)
      for (int u = 0; u < bgr.cols; ++u)
        if (redness(bgr.at<cv::Vec3b>(v, u)) > 90) {
          u_min = std::min(u_min, u);
          u_max = std::max(u_max, u);
          v_min = std::min(v_min, v);
          v_max = std::max(v_max, v);
        }
    CHECK(u_max - u_min > 10);  // the rhombus is there, ~18 px wide
    // Vertices: left (0), top (1), right (2), bottom (3). A vertex pixel is at most ~half covered: within 1.5 px.
    DOUBLES_EQUAL(uv[0].x(), u_min, 1.5);
    DOUBLES_EQUAL(uv[2].x(), u_max, 1.5);
    DOUBLES_EQUAL(uv[1].y(), v_min, 1.5);
    DOUBLES_EQUAL(uv[3].y(), v_max, 1.5);
    // Independently of the world's camera pose: the humanoid is dead ahead at
    // the camera's height, so at pan 0 the rhombus centre is on the middle
    // column, and tilting down by 0.05 rad lifts it by ~fy * tan(0.05) rows.
    const coopnav::CameraIntrinsics& k = world.marker_camera_intrinsics();
    if (pan == 0.0F) {
      DOUBLES_EQUAL(k.cx, 0.5 * (u_min + u_max), 1.0);
      DOUBLES_EQUAL(k.cy - k.fy * std::tan(0.05), 0.5 * (v_min + v_max), 1.5);
    }
    // Panning left moves the view left: the marker (dead ahead) shifts right by ~fx * tan(pan).
    if (pan > 0.0F) {
      const double fx = world.marker_camera_intrinsics().fx;
      const double centre_u = 0.5 * (uv[0].x() + uv[2].x());
      CHECK(centre_u > world.marker_camera_intrinsics().cx + 0.7 * fx * std::tan(0.15));
    }
  }
}

TEST(WorldRender, AFloorLineAppearsWhereTheFloorCameraProjectsIt) {
  sim::SimWorld world(sim::test::world_scenario(), 9, no_ir());
  cv::Mat gray;
  world.render_floor(gray);
  LONGS_EQUAL(CV_8UC1, gray.type());
  const coopnav::CameraIntrinsics& k = world.floor_camera_intrinsics();
  const Eigen::Isometry3d T_camera_world = world.T_world_floor_camera().inverse();
  // The grid line x = 0.5 m crosses the view (robot at x = 0.1, looking ahead
  // and down). The camera has no distortion, so its image is the straight
  // line through the projections of two of its points.
  Eigen::Vector2d a, b;
  CHECK(coopnav::project(k, T_camera_world * Eigen::Vector3d(0.5, -0.5, 0.0), a));
  CHECK(coopnav::project(k, T_camera_world * Eigen::Vector3d(0.5, 0.9, 0.0), b));
  // Independently: the line is 0.3 m ahead of the camera (x 0.2) and 0.3 m
  // below it, 45 deg down, i.e. 15 deg above the 60 deg optical axis; the
  // robot faces +x, so it runs level across the image.
  DOUBLES_EQUAL(k.cy - k.fy * std::tan(coopnav::deg_to_rad(15.0)), a.y(), 1e-6);
  DOUBLES_EQUAL(a.y(), b.y(), 1e-6);
  int columns_checked = 0;
  for (int u = 2; u < gray.cols - 2; ++u) {
    const double v_line = a.y() + (u - a.x()) * (b.y() - a.y()) / (b.x() - a.x());
    if (v_line < 6 || v_line > gray.rows - 7) continue;
    // Skip the columns where a grid line y = j * 0.5 m crosses (the depth is
    // constant along this line, so y is linear in u).
    const double y_m = -0.5 + 1.4 * (u - a.x()) / (b.x() - a.x());
    if (std::abs(y_m - 0.5 * std::round(y_m / 0.5)) < 0.04) continue;
    // Darkness centroid across the line in this column, against the tile level.
    const int v0 = static_cast<int>(std::lround(v_line));
    double tile = 0.0;
    for (int dv : {-6, 6}) tile += 0.5 * gray.at<std::uint8_t>(v0 + dv, u);
    double weight = 0.0, moment = 0.0;
    for (int v = v0 - 4; v <= v0 + 4; ++v) {
      const double w = std::max(0.0, tile - gray.at<std::uint8_t>(v, u));
      weight += w;
      moment += w * v;
    }
    CHECK(weight > 100.0);  // a dark joint is there
    DOUBLES_EQUAL(v_line, moment / weight, 0.5);
    ++columns_checked;
  }
  CHECK(columns_checked >= 30);
}

TEST(WorldRender, ABoxObstacleIsDrawnInFrontOfTheFloor) {
  sim::SimWorld world(sim::test::world_scenario(), 9, no_ir());
  const sim::BoxObstacle& box = world.scenario().world.obstacles.at(0);
  // Point the head at the box (bearing from the robot, pan positive left), slightly down.
  const double bearing = std::atan2(box.y_m - world.T_world_robot().y_m, box.x_m - world.T_world_robot().x_m);
  point_head(world, static_cast<float>(bearing), 0.2F, 1.0);
  cv::Mat bgr;
  world.render_marker(bgr);
  const coopnav::CameraIntrinsics& k = world.marker_camera_intrinsics();
  const Eigen::Isometry3d T_camera_world = world.T_world_marker_camera().inverse();
  // The face towards the robot is the box's -x face (box yaw 30 deg, robot to its lower left):
  // points on it, away from its edges, are the side gray (80 % of 0.5), not the floor.
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  T_world_box.linear() = Eigen::AngleAxisd(box.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_box.translation() = Eigen::Vector3d(box.x_m, box.y_m, 0.0);
  int checked = 0;
  for (const double y_box : {-0.05, 0.0, 0.05})
    for (const double z : {0.08, 0.125, 0.17}) {
      Eigen::Vector2d uv;
      CHECK(coopnav::project(k, T_camera_world * (T_world_box * Eigen::Vector3d(-box.length_m / 2, y_box, z)), uv));
      cv::Vec3b p;
      CHECK(pixel_at(bgr, uv, p));
      for (int c = 0; c < 3; ++c) DOUBLES_EQUAL(0.8 * 0.5 * 255.0, p[c], 8.0);
      ++checked;
    }
  LONGS_EQUAL(9, checked);
  // Just above the box: the floor beyond it (tile 0.85 or a joint), not the box.
  Eigen::Vector2d above;
  CHECK(coopnav::project(k, T_camera_world * (T_world_box * Eigen::Vector3d(-box.length_m / 2, 0.0, 0.30)), above));
  cv::Vec3b beyond;
  CHECK(pixel_at(bgr, above, beyond));
  CHECK(std::abs(static_cast<double>(beyond[1]) - 0.8 * 0.5 * 255.0) > 20.0);
}

namespace {

sim::WorldScenario noise_free(double k1 = 0.0, double k2 = 0.0) {
  sim::WorldScenario ws = sim::test::world_scenario();
  ws.scenario.camera_floor.noise_sigma_gray = 0.0;
  ws.world.camera_marker.noise_sigma_gray = 0.0;
  ws.world.camera_marker.k1 = k1;
  ws.world.camera_marker.k2 = k2;
  return ws;
}

// The fast image equals the reference's but for rare edge sub-samples that
// float rounding moves across an edge, and one level of 8-bit rounding.
void check_matches_reference(const cv::Mat& fast, const cv::Mat& reference) {
  CHECK(fast.size() == reference.size() && fast.type() == reference.type());
  cv::Mat d;
  cv::absdiff(fast, reference, d);
  d = d.reshape(1);
  const double over_1 = static_cast<double>(cv::countNonZero(d > 1)) / static_cast<double>(d.total());
  CHECK_TEXT(over_1 < 0.003, "too many pixels differ from the reference ray caster");
  CHECK_TEXT(cv::mean(d)[0] < 0.15, "mean difference from the reference ray caster too large");
  cv::Scalar mean, stddev;
  cv::meanStdDev(reference.reshape(1), mean, stddev);
  CHECK(stddev[0] > 10.0);  // a scene with edges, not a flat image
}

void check_both_cameras_match(sim::SimWorld& world, const sim::BoxObstacle& box) {
  const double bearing = std::atan2(box.y_m - world.T_world_robot().y_m, box.x_m - world.T_world_robot().x_m);
  for (const float pan : {0.0F, 0.5F * static_cast<float>(bearing), static_cast<float>(bearing)}) {
    point_head(world, pan, 0.1F, 0.5);
    cv::Mat fast, reference;
    world.render_marker(fast);
    world.render_reference(sim::SimCamera::kMarker, reference);
    check_matches_reference(fast, reference);
  }
  cv::Mat fast, reference;
  world.render_floor(fast);
  world.render_reference(sim::SimCamera::kFloor, reference);
  LONGS_EQUAL(CV_8UC1, reference.type());
  check_matches_reference(fast, reference);
}

}  // namespace

TEST(WorldRender, BothCamerasMatchTheReferenceRayCaster) {
  // Humanoid ahead, half-way to the box, the box: floor, box faces, body and marker card.
  sim::SimWorld world(noise_free(), 9, no_ir());
  check_both_cameras_match(world, world.scenario().world.obstacles.at(0));
}

TEST(WorldRender, ADistortedMarkerCameraMatchesTheReferenceRayCaster) {
  sim::SimWorld world(noise_free(-0.25, 0.06), 9, no_ir());
  check_both_cameras_match(world, world.scenario().world.obstacles.at(0));
}

TEST(WorldRender, PixelNoiseHasTheScenarioSigmaAndTheReferenceCountsNoFrame) {
  sim::SimWorld clean(noise_free(), 3, no_ir());
  sim::SimWorld noisy(sim::test::world_scenario(), 3, no_ir());  // noise_sigma_gray 2 on both cameras
  cv::Mat a, b, diff;
  noisy.render_reference(sim::SimCamera::kFloor, a);
  LONGS_EQUAL(0, noisy.frames_rendered());
  for (const bool floor : {true, false}) {
    if (floor) {
      clean.render_floor(a);
      noisy.render_floor(b);
    } else {
      clean.render_marker(a);
      noisy.render_marker(b);
    }
    cv::subtract(b, a, diff, cv::noArray(), CV_32F);
    cv::Scalar mean, stddev;
    cv::meanStdDev(diff.reshape(1), mean, stddev);
    DOUBLES_EQUAL(0.0, mean[0], 0.2);
    DOUBLES_EQUAL(2.0, stddev[0], 0.25);  // sigma 2 plus the 8-bit rounding (1/12 level^2)
  }
  LONGS_EQUAL(2, noisy.frames_rendered());
}

TEST(WorldRender, RenderingReusesTheCallersBuffer) {
  sim::SimWorld world(sim::test::world_scenario(), 9, no_ir());
  cv::Mat gray, bgr;
  world.render_floor(gray);
  world.render_marker(bgr);
  const std::uint8_t* gray_data = gray.data;
  const std::uint8_t* bgr_data = bgr.data;
  world.step(0.1);
  world.render_floor(gray);
  world.render_marker(bgr);
  CHECK(gray_data == gray.data);
  CHECK(bgr_data == bgr.data);
  LONGS_EQUAL(CV_8UC3, bgr.type());
}

namespace {

struct Outputs {
  coopnav::Pose2D robot, humanoid;
  double pan = 0, tilt = 0;
  std::uint32_t can_crc = 0, floor_crc = 0, marker_crc = 0;  // CAN frames received (data, timestamps), images
  std::uint64_t frames_received = 0;
};

std::uint32_t crc(const cv::Mat& m) { return coopnav::crc32(m.data, m.total() * m.elemSize()); }

// A scripted host: wheels, head and humanoid commands, frames read back, images rendered.
Outputs run_scripted(std::uint32_t seed) {
  sim::SimWorld world(sim::test::world_scenario(0.01, -0.01, 0.02, 0.02), seed);
  coopnav::ir::IrLink link(sim::test::lockstep_link(world.irtrans_port()));
  CHECK(sim::test::start_link(world, link));
  Outputs out;
  std::uint8_t counter = 0;
  std::uint64_t ir_sent = 1;  // the client's initial stop
  cv::Mat floor, marker;
  for (int cycle = 0; cycle < 60; ++cycle) {  // 1.2 s at 20 ms
    CHECK(sim::test::send_wheel_velocity(world.host_bus_node(), 1, cycle < 30 ? 5.0F : 2.0F, counter));
    CHECK(sim::test::send_wheel_velocity(world.host_bus_node(), 2, cycle < 30 ? 5.0F : 6.0F, counter));
    CHECK(sim::test::send_pan_tilt(world.host_bus_node(), 0.01F * static_cast<float>(cycle), 0.05F));
    ++counter;
    if (cycle == 5 || cycle == 40) {
      CHECK(link.request(cycle == 5 ? coopnav::ir::HumanoidCommand::kWalkForward
                                    : coopnav::ir::HumanoidCommand::kTurnLeft));
      ++ir_sent;
      CHECK(world.wait_ir_commands(ir_sent, 5000));
    }
    world.step(0.02);
    coopnav::CanFrame frame;
    while (world.host_bus_node().receive(frame, 0) == coopnav::CanStatus::kOk) {
      out.frames_received += 1;
      out.can_crc = coopnav::crc32(frame.data, frame.dlc, out.can_crc) ^
                    static_cast<std::uint32_t>(frame.timestamp_ns) ^ frame.id;
    }
    if (cycle % 20 == 19) {
      world.render_floor(floor);
      world.render_marker(marker);
      out.floor_crc = out.floor_crc * 31u ^ crc(floor);
      out.marker_crc = out.marker_crc * 31u ^ crc(marker);
    }
  }
  out.robot = world.T_world_robot();
  out.humanoid = world.T_world_humanoid();
  out.pan = world.pan_rad();
  out.tilt = world.tilt_rad();
  return out;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(WorldRender, SameScenarioAndSeedGiveBitIdenticalRunsAndImages) {
  const Outputs a = run_scripted(42), b = run_scripted(42);
  CHECK(a.frames_received > 300);  // odometry, status and heartbeats came back
  CHECK(same_bits(a.robot.x_m, b.robot.x_m));
  CHECK(same_bits(a.robot.y_m, b.robot.y_m));
  CHECK(same_bits(a.robot.yaw_rad, b.robot.yaw_rad));
  CHECK(same_bits(a.humanoid.x_m, b.humanoid.x_m));
  CHECK(same_bits(a.humanoid.y_m, b.humanoid.y_m));
  CHECK(same_bits(a.humanoid.yaw_rad, b.humanoid.yaw_rad));
  CHECK(same_bits(a.pan, b.pan));
  CHECK(same_bits(a.tilt, b.tilt));
  LONGS_EQUAL(a.frames_received, b.frames_received);
  LONGS_EQUAL(a.can_crc, b.can_crc);
  LONGS_EQUAL(a.floor_crc, b.floor_crc);
  LONGS_EQUAL(a.marker_crc, b.marker_crc);
  // Another seed: other slip, foot slip and pixel noise (the seed is really used).
  const Outputs c = run_scripted(43);
  CHECK(!same_bits(a.robot.x_m, c.robot.x_m));
  CHECK(!same_bits(a.humanoid.yaw_rad, c.humanoid.yaw_rad));
  CHECK(a.marker_crc != c.marker_crc);
}
