// loop::FloorObserver with a distorted floor camera: the frame is undistorted
// before the threshold (FloorObserverConfig::lens), so the lines it maps from
// a webcam-like lens (k1 = -0.3) land where the true floor lines are; the same
// frame taken as a pinhole frame (no lens given) is measurably biased.
// observe() stays allocation-free with the lens.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "allocation_counter.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/estimation/line_model.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/undistort_map.hpp"
#include "floor_test_scenes.hpp"

using namespace coopnav;

namespace {

constexpr double kX = 1.5, kY = 0.7, kYawDeg = 30.0;  // robot pose in the world (lines in view)

CameraIntrinsics webcam(int w, int h) {
  CameraIntrinsics k = floor_test::floor_camera(w, h);
  k.k1 = -0.30;
  k.k2 = 0.09;
  return k;
}

estimation::EkfSlamConfig filter_at_pose() {
  estimation::EkfSlamConfig c;
  c.geometry = {0.03, 0.03, 0.25};
  c.initial_pose = {kX, kY, deg_to_rad(kYawDeg)};
  c.initial_pose_covariance = Eigen::Matrix3d::Identity() * 1e-12;
  return c;
}

// Largest |rho error| (m) of the filter's landmarks against the nearest true
// line of the same direction (within 5 degrees); -1 when a landmark has none.
double worst_landmark_error_m(const estimation::EkfSlam& f, const std::vector<sim::FloorLine>& truth) {
  double worst = 0.0;
  for (int i = 0; i < f.landmark_count(); ++i) {
    const estimation::Line2D e = estimation::canonical(f.landmark(i));
    double best = -1.0;
    for (const sim::FloorLine& t : truth) {
      const estimation::Line2D c = estimation::canonical({t.rho_m, t.alpha_rad});
      if (std::abs(wrap_angle(c.alpha_rad - e.alpha_rad)) > deg_to_rad(5.0)) continue;
      const double d = std::abs(c.rho_m - e.rho_m);
      if (best < 0.0 || d < best) best = d;
    }
    if (best < 0.0) return -1.0;
    worst = std::max(worst, best);
  }
  return worst;
}

loop::FloorObserverConfig observer_config(const CameraIntrinsics& k, bool give_lens, int decimation = 1) {
  loop::FloorObserverConfig c;
  c.width_px = k.width_px;
  c.height_px = k.height_px;
  c.threshold = 110;
  c.hough_votes = loop::default_hough_votes(k.width_px, k.height_px);
  Eigen::Matrix3d H_image_floor;
  CHECK(vision::floor_homography_from_pose(vision::pinhole_part(k), floor_test::T_robot_floor_camera(), H_image_floor,
                                           c.H_floor_image) == vision::FloorHomographyStatus::kOk);
  if (give_lens) c.lens = k;
  c.decimation = decimation;
  return c;
}

}  // namespace

TEST_GROUP(FloorObserverLens){};

TEST(FloorObserverLens, LinesFromADistortedLensMapToTheTrueFloorLines) {
  const CameraIntrinsics k = webcam(320, 240);
  const auto truth = floor_test::thesis_floor_lines();
  const cv::Mat frame = floor_test::render_floor_gray(k, floor_test::T_world_robot(kX, kY, kYawDeg), truth,
                                                      floor_test::thesis_floor_appearance());
  double errors[2] = {0.0, 0.0};
  int found[2] = {0, 0};
  for (const bool give_lens : {true, false}) {
    loop::FloorObserver observer(observer_config(k, give_lens));
    estimation::EkfSlam filter(filter_at_pose());
    const loop::FloorObservation o = observer.observe(frame, filter);
    CHECK_TRUE(o.frame_ok);
    found[give_lens ? 0 : 1] = filter.landmark_count();
    errors[give_lens ? 0 : 1] = worst_landmark_error_m(filter, truth);
  }
  CHECK(found[0] >= 2);
  CHECK_TEXT(errors[0] >= 0.0 && errors[0] < 0.01, "undistorted: a landmark more than 1 cm off its true line");
  // Without the lens the bias is several times larger (or a line is not found at all).
  CHECK(errors[1] < 0.0 || errors[1] > 2.0 * errors[0]);
}

TEST(FloorObserverLens, ObserveWithALensDoesNotAllocate) {
  const CameraIntrinsics k = webcam(160, 120);
  const cv::Mat frame =
      floor_test::render_floor_gray(k, floor_test::T_world_robot(kX, kY, kYawDeg), floor_test::thesis_floor_lines(),
                                    floor_test::thesis_floor_appearance());
  loop::FloorObserver observer(observer_config(k, true));
  estimation::EkfSlam filter(filter_at_pose());
  observer.observe(frame, filter);  // first frame: landmarks added
  coopnav::test::CountAllocations count;
  for (int i = 0; i < 3; ++i) CHECK_TRUE(observer.observe(frame, filter).frame_ok);
  LONGS_EQUAL(0, count.stop().total());
}

TEST(FloorObserverLens, ADecimatedFrameGivesTheSameLines) {
  // 640x480 through the lens, processed at 320x240 (decimation 2): the
  // landmarks are still within 1 cm of the true lines.
  const CameraIntrinsics k = webcam(640, 480);
  const auto truth = floor_test::thesis_floor_lines();
  const cv::Mat frame = floor_test::render_floor_gray(k, floor_test::T_world_robot(kX, kY, kYawDeg), truth,
                                                      floor_test::thesis_floor_appearance());
  loop::FloorObserver observer(observer_config(k, true, 2));
  estimation::EkfSlam filter(filter_at_pose());
  CHECK_TRUE(observer.observe(frame, filter).frame_ok);
  CHECK(filter.landmark_count() >= 2);
  const double e = worst_landmark_error_m(filter, truth);
  CHECK_TEXT(e >= 0.0 && e < 0.01, "decimated: a landmark more than 1 cm off its true line");
  LONGS_EQUAL(1, loop::floor_decimation(640));
  LONGS_EQUAL(2, loop::floor_decimation(1280));
  CHECK_THROWS(std::invalid_argument, loop::FloorObserver(observer_config(k, true, 0)));
}
