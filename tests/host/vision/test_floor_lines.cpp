// Image -> floor (§3.4.2): the analytic floor homography of a camera on the
// robot (Eq. 3.28) against the DLT on rendered points, and image lines to
// (rho_M, alpha_M) in the robot frame against the renderer's known geometry.
#include <algorithm>
#include <cstdio>
#include <vector>

#include <CppUTest/TestHarness.h>
#include <opencv2/imgproc.hpp>

#include "allocation_counter.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/homography.hpp"
#include "coopnav/vision/hough.hpp"
#include "coopnav/vision/threshold.hpp"
#include "floor_test_scenes.hpp"

namespace {

using coopnav::deg_to_rad;
using coopnav::kPi;
using coopnav::vision::apply_homography;
using coopnav::vision::floor_homography_from_pose;
using coopnav::vision::FloorHomographyStatus;
using coopnav::vision::LineConversionStatus;
using coopnav::vision::RobotFloorLine;

constexpr int kW = 160, kH = 120;

struct FloorMaps {
  Eigen::Matrix3d H_image_floor, H_floor_image;
};

FloorMaps analytic_maps(const coopnav::CameraIntrinsics& k, const Eigen::Isometry3d& T_robot_camera) {
  FloorMaps m;
  CHECK(floor_homography_from_pose(k, T_robot_camera, m.H_image_floor, m.H_floor_image) == FloorHomographyStatus::kOk);
  return m;
}

// A world line (Eq. 3.18) seen from the robot at T_world_robot (planar pose).
RobotFloorLine world_line_in_robot(const coopnav::sim::FloorLine& l, double x_m, double y_m, double yaw_rad) {
  const coopnav::sim::FloorLine in_robot = coopnav::sim::canonical_line(
      {l.rho_m - (x_m * std::cos(l.alpha_rad) + y_m * std::sin(l.alpha_rad)), l.alpha_rad - yaw_rad});
  return {in_robot.rho_m, in_robot.alpha_rad, 0};
}

double angle_difference(double a, double b) { return std::abs(coopnav::wrap_angle(a - b)); }

// Centroids of the bright blobs of a gray image, in pixels.
std::vector<Eigen::Vector2d> blob_centroids(const cv::Mat& gray) {
  cv::Mat binary, labels, stats, centroids;
  cv::threshold(gray, binary, 40, 255, cv::THRESH_BINARY);
  const int n = cv::connectedComponentsWithStats(binary, labels, stats, centroids);
  std::vector<Eigen::Vector2d> out;
  for (int i = 1; i < n; ++i) {
    const cv::Rect box(stats.at<int>(i, 0), stats.at<int>(i, 1), stats.at<int>(i, 2), stats.at<int>(i, 3));
    const cv::Moments m = cv::moments(gray(box));  // intensity-weighted: sub-pixel
    out.emplace_back(box.x + m.m10 / m.m00, box.y + m.m01 / m.m00);
  }
  return out;
}

}  // namespace

TEST_GROUP(FloorLines){};

TEST(FloorLines, AnalyticHomographyMapsFloorPointsWhereTheCameraModelProjectsThem) {
  const coopnav::CameraIntrinsics k = floor_test::floor_camera(kW, kH);
  const Eigen::Isometry3d T_robot_camera = floor_test::T_robot_floor_camera();
  const FloorMaps m = analytic_maps(k, T_robot_camera);
  DOUBLES_EQUAL(1.0, m.H_image_floor(2, 2), 1e-15);  // footnote 7
  DOUBLES_EQUAL(1.0, m.H_floor_image(2, 2), 1e-15);
  const std::vector<Eigen::Vector2d> points = {{0.3, 0.0}, {0.5, 0.2}, {0.7, -0.25}};
  for (const Eigen::Vector2d& p : points) {
    Eigen::Vector2d uv_expected, uv, back;
    CHECK(coopnav::project(k, T_robot_camera.inverse() * Eigen::Vector3d(p.x(), p.y(), 0.0), uv_expected));
    CHECK(apply_homography(m.H_image_floor, p, uv));
    CHECK((uv - uv_expected).norm() < 1e-9);
    CHECK(apply_homography(m.H_floor_image, uv, back));
    CHECK((back - p).norm() < 1e-12);
  }
}

TEST(FloorLines, AnalyticHomographyAgreesWithDltOnRenderedPoints) {
  // Bright 1 cm squares on a black floor at known robot-frame points,
  // rendered through the renderer; their centroids feed the DLT.
  const coopnav::CameraIntrinsics k = floor_test::floor_camera(320, 240);
  const Eigen::Isometry3d T_robot_camera = floor_test::T_robot_floor_camera();
  std::vector<Eigen::Vector2d> floor;
  for (double x = 0.22; x < 0.70; x += 0.12) {
    for (double y = -0.15; y <= 0.151; y += 0.1) floor.emplace_back(x, y);
  }
  coopnav::sim::Scene scene;
  coopnav::sim::ScenePlane plane;
  plane.shade = [&floor](double x, double y) {
    for (const auto& p : floor) {
      if (std::abs(x - p.x()) < 0.005 && std::abs(y - p.y()) < 0.005) return cv::Vec3f(1, 1, 1);
    }
    return cv::Vec3f(0, 0, 0);
  };
  scene.planes.push_back(plane);
  coopnav::sim::RenderOptions o;
  o.supersample = 4;
  o.gray_output = true;
  cv::Mat gray;
  coopnav::sim::render(k, T_robot_camera, scene, o, gray);  // robot at the world origin
  const FloorMaps m = analytic_maps(k, T_robot_camera);
  // Pair each floor point with the blob nearest to its analytic image.
  const std::vector<Eigen::Vector2d> blobs = blob_centroids(gray);
  LONGS_EQUAL(floor.size(), blobs.size());
  std::vector<Eigen::Vector2d> image;
  for (const auto& p : floor) {
    Eigen::Vector2d uv;
    CHECK(apply_homography(m.H_image_floor, p, uv));
    const auto nearest = std::min_element(
        blobs.begin(), blobs.end(), [&](const auto& a, const auto& b) { return (a - uv).norm() < (b - uv).norm(); });
    image.push_back(*nearest);
  }
  Eigen::Matrix3d H_dlt;
  CHECK(coopnav::vision::estimate_homography(floor, image, H_dlt) == coopnav::vision::HomographyStatus::kOk);
  // The two maps agree to a small fraction of a pixel over the area the points
  // span (a square's centroid is not exactly its centre's image under
  // perspective, and 4x4 supersampling quantises its coverage).
  double worst_px = 0.0;
  for (double x = 0.22; x <= 0.581; x += 0.04) {
    for (double y = -0.15; y <= 0.151; y += 0.05) {
      Eigen::Vector2d a, b;
      CHECK(apply_homography(m.H_image_floor, {x, y}, a));
      CHECK(apply_homography(H_dlt, {x, y}, b));
      worst_px = std::max(worst_px, (a - b).norm());
    }
  }
  std::printf("\n  analytic vs DLT homography: worst %.4f px over the calibrated area\n", worst_px);
  CHECK(worst_px < 0.15);  // measured: 0.097 px
}

TEST(FloorLines, FloorLineThroughTwoPointsIsCanonical) {
  RobotFloorLine l;
  CHECK(coopnav::vision::floor_line_through({1.0, -1.0}, {1.0, 1.0}, l));  // x = 1
  DOUBLES_EQUAL(1.0, l.rho_m, 1e-12);
  DOUBLES_EQUAL(0.0, l.alpha_rad, 1e-12);
  CHECK(coopnav::vision::floor_line_through({-2.0, 3.0}, {-2.0, -3.0}, l));  // x = -2
  DOUBLES_EQUAL(2.0, l.rho_m, 1e-12);
  DOUBLES_EQUAL(kPi, l.alpha_rad, 1e-12);
  CHECK(coopnav::vision::floor_line_through({0.0, -0.5}, {1.0, -0.5}, l));  // y = -0.5
  DOUBLES_EQUAL(0.5, l.rho_m, 1e-12);
  DOUBLES_EQUAL(-kPi / 2, l.alpha_rad, 1e-12);
  CHECK_FALSE(coopnav::vision::floor_line_through({0.3, 0.3}, {0.3, 0.3}, l));
}

TEST(FloorLines, RenderedFloorLinesComeOutInTheRobotFrameWhereTheGeometryPutsThem) {
  const coopnav::CameraIntrinsics k = floor_test::floor_camera(kW, kH);
  const FloorMaps m = analytic_maps(k, floor_test::T_robot_floor_camera());
  coopnav::vision::HoughConfig hc;
  hc.width_px = kW;
  hc.height_px = kH;
  hc.vote_threshold = 40;
  coopnav::vision::HoughDetector hough(hc);
  cv::Mat binary(kH, kW, CV_8UC1);
  coopnav::vision::ThresholdConfig tc;
  tc.threshold = 120;
  const auto world_lines = floor_test::thesis_floor_lines();
  const double poses[][3] = {{1.5, 0.7, 30.0}, {2.0, 1.7, 80.0}, {3.0, 2.6, -110.0}, {2.5, 2.1, 200.0}};
  std::size_t matched = 0;
  double worst_rho_m = 0.0, worst_alpha_rad = 0.0;
  for (const auto& p : poses) {
    const cv::Mat gray = floor_test::render_floor_gray(k, floor_test::T_world_robot(p[0], p[1], p[2]), world_lines,
                                                       floor_test::thesis_floor_appearance());
    CHECK(coopnav::vision::binarize(gray, tc, binary) == coopnav::vision::ThresholdStatus::kOk);
    coopnav::vision::HoughLines image_lines;
    CHECK(hough.detect(binary, image_lines) == coopnav::vision::HoughStatus::kOk);
    coopnav::vision::RobotFloorLines lines;
    coopnav::vision::image_lines_to_robot_floor(m.H_floor_image, image_lines, kW, kH, lines);
    LONGS_EQUAL(image_lines.lines.size(), lines.lines.size());
    LONGS_EQUAL(0, lines.rejected);
    CHECK(lines.lines.size() > 0);
    for (std::size_t i = 0; i < lines.lines.size(); ++i) {
      // The nearest true line, in the robot frame.
      double best = 1e9, best_rho = 0, best_alpha = 0;
      for (const auto& wl : world_lines) {
        const RobotFloorLine t = world_line_in_robot(wl, p[0], p[1], deg_to_rad(p[2]));
        const double d =
            std::abs(t.rho_m - lines.lines[i].rho_m) + 0.3 * angle_difference(t.alpha_rad, lines.lines[i].alpha_rad);
        if (d < best) {
          best = d;
          best_rho = std::abs(t.rho_m - lines.lines[i].rho_m);
          best_alpha = angle_difference(t.alpha_rad, lines.lines[i].alpha_rad);
        }
      }
      worst_rho_m = std::max(worst_rho_m, best_rho);
      worst_alpha_rad = std::max(worst_alpha_rad, best_alpha);
      ++matched;
    }
  }
  std::printf("\n  floor lines: %zu matched, worst rho error %.4f m, worst alpha error %.3f deg\n", matched,
              worst_rho_m, coopnav::rad_to_deg(worst_alpha_rad));
  CHECK(matched >= 6);
  CHECK(worst_rho_m < 0.005);
  CHECK(worst_alpha_rad < deg_to_rad(0.5));
}

TEST(FloorLines, LineMissingTheImageIsRejected) {
  const FloorMaps m = analytic_maps(floor_test::floor_camera(kW, kH), floor_test::T_robot_floor_camera());
  RobotFloorLine l{9.0, 9.0, 0};
  CHECK(coopnav::vision::image_line_to_robot_floor(m.H_floor_image, 500.0, 0.3, kW, kH, l) ==
        LineConversionStatus::kOutsideImage);
  DOUBLES_EQUAL(9.0, l.rho_m, 0.0);
}

TEST(FloorLines, LineCrossingTheHorizonIsRejected) {
  // Camera pitched only 5 degrees down: the horizon crosses the upper image.
  const coopnav::CameraIntrinsics k = floor_test::floor_camera(kW, kH);
  const FloorMaps m = analytic_maps(k, floor_test::T_robot_floor_camera(5.0));
  RobotFloorLine l;
  // A vertical image line (theta = 0) at the centre column spans both sides of the horizon.
  CHECK(coopnav::vision::image_line_to_robot_floor(m.H_floor_image, k.cx, 0.0, kW, kH, l) ==
        LineConversionStatus::kBeyondHorizon);
}

TEST(FloorLines, BadCameraGivesAnErrorNotAHomography) {
  Eigen::Matrix3d A, A_inv;
  coopnav::CameraIntrinsics k = floor_test::floor_camera(kW, kH);
  k.fx = 0.0;
  CHECK(floor_homography_from_pose(k, floor_test::T_robot_floor_camera(), A, A_inv) ==
        FloorHomographyStatus::kBadIntrinsics);
  Eigen::Isometry3d on_floor = floor_test::T_robot_floor_camera();
  on_floor.translation().z() = 0.0;  // camera centre on the floor plane
  CHECK(floor_homography_from_pose(floor_test::floor_camera(kW, kH), on_floor, A, A_inv) ==
        FloorHomographyStatus::kFloorNotImaged);
}

TEST(FloorLines, FrameFrontEndThresholdHoughConversionDoesNotAllocate) {
  const coopnav::CameraIntrinsics k = floor_test::floor_camera(kW, kH);
  const FloorMaps m = analytic_maps(k, floor_test::T_robot_floor_camera());
  const cv::Mat gray =
      floor_test::render_floor_gray(k, floor_test::T_world_robot(2.0, 1.7, 80.0), floor_test::thesis_floor_lines(),
                                    floor_test::thesis_floor_appearance());
  coopnav::vision::HoughConfig hc;
  hc.width_px = kW;
  hc.height_px = kH;
  coopnav::vision::HoughDetector hough(hc);
  cv::Mat binary(kH, kW, CV_8UC1);  // start-up allocations end here
  coopnav::vision::ThresholdConfig tc;
  tc.use_otsu = true;
  coopnav::vision::HoughLines image_lines;
  coopnav::vision::RobotFloorLines lines;
  coopnav::test::CountAllocations counter;
  CHECK(coopnav::vision::binarize(gray, tc, binary) == coopnav::vision::ThresholdStatus::kOk);
  CHECK(hough.detect(binary, image_lines) == coopnav::vision::HoughStatus::kOk);
  coopnav::vision::image_lines_to_robot_floor(m.H_floor_image, image_lines, kW, kH, lines);
  LONGS_EQUAL(0, counter.stop().allocations);
  CHECK(lines.lines.size() > 0);
}
