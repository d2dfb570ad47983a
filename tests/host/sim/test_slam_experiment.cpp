// The thesis experiment (§3.5) as tests: the fast floor camera against the
// scene renderer, bad frames, and the SLAM goals (docs/slam.md) over 20 seeds.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/line_visibility.hpp"
#include "coopnav/sim/slam_experiment.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {

constexpr int kSeeds = 20;

Scenario thesis_scenario() { return load_scenario(std::string(COOPNAV_SCENARIO_DIR) + "/thesis-3.5.yaml"); }

// The 20 runs are shared by the goal tests (computed once, ~2-5 s per seed under ASan).
const std::vector<ExperimentResult>& twenty_runs() {
  static const std::vector<ExperimentResult> runs = [] {
    SlamExperiment e(thesis_scenario(), FloorImageMode::kFloorTexture);
    std::vector<ExperimentResult> r;
    for (int s = 1; s <= kSeeds; ++s) r.push_back(e.run(static_cast<std::uint32_t>(s)));
    return r;
  }();
  return runs;
}

}  // namespace

TEST_GROUP(SlamExperiment){};

TEST(SlamExperiment, TextureCameraMatchesTheSceneRenderer) {
  Scenario s = thesis_scenario();
  s.camera_floor.noise_sigma_gray = 0.0;
  FloorCamera reference(s, FloorImageMode::kRayCast);
  FloorCamera fast(s, FloorImageMode::kFloorTexture, {0.0, 4.0, 0.0, 4.0}, 0.0015);
  cv::Mat a, b, diff;
  for (const coopnav::Pose2D& p :
       {coopnav::Pose2D{3.2, 3.0, deg_to_rad(-110.0)}, coopnav::Pose2D{2.0, 2.2, deg_to_rad(-135.0)}}) {
    reference.render(p, 1, a);
    fast.render(p, 1, b);
    cv::absdiff(a, b, diff);
    const double mean_diff = cv::mean(diff)[0];
    // Differences only in the one-pixel rims of the joints (bilinear texture
    // vs exact sub-pixel coverage): few pixels differ by more than 20 levels.
    const double rim_fraction = cv::countNonZero(diff > 20) / static_cast<double>(diff.total());
    CHECK_TEXT(mean_diff < 1.5, cv::format("mean |diff| %.2f gray levels", mean_diff).c_str());
    CHECK_TEXT(rim_fraction < 0.02, cv::format("%.2f %% of pixels differ by > 20 levels", 100 * rim_fraction).c_str());
  }
}

TEST(SlamExperiment, BadFramesYieldNoLandmarkAndNoNan) {
  SlamExperiment e(thesis_scenario(), FloorImageMode::kFloorTexture);
  const CameraIntrinsics& k = e.camera().intrinsics();
  cv::Mat black(k.height_px, k.width_px, CV_8UC1, cv::Scalar(0));
  cv::Mat white(k.height_px, k.width_px, CV_8UC1, cv::Scalar(255));
  cv::Mat noise(k.height_px, k.width_px, CV_8UC1);
  cv::RNG rng(3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  ExperimentResult r;
  e.reset_filter();
  for (const cv::Mat* frame : {&black, &white, &noise}) {
    e.observe(*frame, r);
    LONGS_EQUAL(0, e.filter().landmark_count());
    CHECK(e.filter().covariance().allFinite());
    CHECK(e.filter().mean().allFinite());
  }
}

TEST(SlamExperiment, EverySeedMeetsTheMapGoalsAt160x120) {
  int failures = 0;
  for (const ExperimentResult& r : twenty_runs()) {
    // The errors are over the lines found: every line must also be found (none missed, none out of view).
    const bool ok = r.max_rho_error_m <= 0.02 && rad_to_deg(r.max_alpha_error_rad) <= 1.0 && r.lines_missed == 0 &&
                    r.lines_unobserved == 0 && r.spurious_landmarks == 0;
    std::printf("\n  seed %2u: max rho error %.4f m, max alpha error %.3f deg, found %zu lines, spurious %d %s", r.seed,
                r.max_rho_error_m, rad_to_deg(r.max_alpha_error_rad),
                static_cast<std::size_t>(std::count_if(r.landmarks.begin(), r.landmarks.end(),
                                                       [](const LandmarkResult& l) { return l.found; })),
                r.spurious_landmarks, ok ? "" : "<-- FAILS the goal");
    failures += ok ? 0 : 1;
  }
  std::printf("\n");
  LONGS_EQUAL(0, failures);
}

TEST(SlamExperiment, EverySeedHalvesTheOdometryOnlyPositionError) {
  int failures = 0;
  for (const ExperimentResult& r : twenty_runs()) {
    const double ratio = r.robot_position_rmse_m / r.odometry_only_position_rmse_m;
    std::printf("\n  seed %2u: RMSE SLAM %.4f m, odometry only %.4f m, ratio %.2f%s", r.seed, r.robot_position_rmse_m,
                r.odometry_only_position_rmse_m, ratio, ratio <= 0.5 ? "" : " <-- FAILS the goal");
    failures += ratio <= 0.5 ? 0 : 1;
  }
  std::printf("\n");
  LONGS_EQUAL(0, failures);
}

TEST(SlamExperiment, TimeAveragedNeesIsInsideThe95PercentInterval) {
  // Per step, the NEES averaged over the N = 20 runs is chi-square(3N)/N: its
  // 95 % two-sided interval is [40.48, 83.30] / 20 (chi-square quantiles, 60 dof).
  const double lo = 40.482 / kSeeds, hi = 83.298 / kSeeds;
  const std::vector<ExperimentResult>& runs = twenty_runs();
  const std::size_t steps = runs.front().steps.size();
  double sum = 0.0;
  std::size_t inside = 0;
  for (std::size_t k = 0; k < steps; ++k) {
    double avg = 0.0;
    for (const ExperimentResult& r : runs) avg += r.steps[k].nees / kSeeds;
    sum += avg;
    inside += (avg >= lo && avg <= hi) ? 1 : 0;
  }
  const double time_avg = sum / static_cast<double>(steps);
  std::printf("\n  time-averaged NEES %.3f (interval [%.3f, %.3f]), steps inside %.1f %%\n", time_avg, lo, hi,
              100.0 * static_cast<double>(inside) / static_cast<double>(steps));
  CHECK(time_avg >= lo);
  CHECK(time_avg <= hi);
}

TEST(SlamExperiment, MapEvaluationCountsSpuriousLandmarksAndSplitsTheLinesNotFound) {
  const std::vector<FloorLine> truth = {{1.0, 0.0}, {2.0, kPi / 2}, {3.0, 0.0}};
  const std::vector<estimation::Line2D> map = {
      {1.0, 0.0},             // line 0, exact
      {2.03, kPi / 2},        // line 1, 0.03 m off: found, within 0.05 m, not spurious
      {1.10, 0.0},            // 0.10 m from line 0 (its closest is the exact one): spurious
      {-2.0, -kPi / 2 + 0.1}  // line 1's (-ρ, α + π) twin rotated by 5.7°: spurious (> 3°)
  };
  ExperimentResult r;
  evaluate_map(map, {0.0, 0.0, 0.0}, truth, r);
  LONGS_EQUAL(2, r.spurious_landmarks);
  DOUBLES_EQUAL(0.03, r.max_rho_error_m, 1e-9);  // over the lines found (line 2 is not)
  CHECK(std::isfinite(r.max_alpha_error_rad));
  count_observed_lines({true, true, false}, r);
  LONGS_EQUAL(1, r.lines_unobserved);
  LONGS_EQUAL(0, r.lines_missed);
  count_observed_lines({true, true, true}, r);
  LONGS_EQUAL(0, r.lines_unobserved);
  LONGS_EQUAL(1, r.lines_missed);
  // No line found at all: no error to report (null in summary.json), every line counted.
  evaluate_map({}, {0.0, 0.0, 0.0}, truth, r);
  CHECK(std::isnan(r.max_rho_error_m));
  const telemetry::SlamMapFigures f = map_figures(r, estimation::EkfSlamCounters{});
  CHECK(std::isnan(f.max_rho_error_m));
  LONGS_EQUAL(3, f.lines_total);
}

TEST(SlamExperiment, ALineFarFromThePathIsUnobservedAndLeavesTheErrorsFinite) {
  Scenario s = thesis_scenario();
  s.floor.lines.push_back({9.0, 0.0});  // 6 m beyond the path
  SlamExperiment e(s, FloorImageMode::kFloorTexture);
  const ExperimentResult r = e.run(1);
  LONGS_EQUAL(1, r.lines_unobserved);
  LONGS_EQUAL(0, r.lines_missed);
  CHECK(r.landmarks.back().in_view == false);
  CHECK(std::isfinite(r.max_rho_error_m));
  CHECK(r.max_rho_error_m <= 0.02);
  // Its band: one run, χ²₃ / 1.
  CHECK(r.nees_band_95.low < 0.3);
  CHECK(r.nees_band_95.high > 9.0);
}

TEST(SlamExperiment, LineVisibilityFollowsTheCameraFootprint) {
  const Scenario s = thesis_scenario();
  const CameraIntrinsics k = floor_camera_intrinsics(s.camera_floor);
  const Eigen::Isometry3d T = floor_camera_mount(s.camera_floor.mount);
  // The robot at the origin facing +x: the camera looks at the floor ahead, about 0.2-0.5 m.
  LineVisibility v(k, T, {{0.25, 0.0}, {5.0, 0.0}, {0.25, kPi}}, 40.0);
  CHECK(v.length_in_image_px({0.0, 0.0, 0.0}, {0.25, 0.0}) > 40.0);  // across the view
  DOUBLES_EQUAL(0.0, v.length_in_image_px({0.0, 0.0, 0.0}, {5.0, 0.0}), 0.0);
  DOUBLES_EQUAL(0.0, v.length_in_image_px({0.0, 0.0, 0.0}, {0.25, kPi}), 0.0);  // x = -0.25: behind the robot
  v.add_pose({0.0, 0.0, 0.0});
  CHECK(v.in_view()[0]);
  CHECK_FALSE(v.in_view()[1]);
  CHECK_FALSE(v.in_view()[2]);
  v.add_pose({0.0, 0.0, kPi});  // turned around: now x = -0.25 is ahead
  CHECK(v.in_view()[2]);
}

namespace {

// A floor for the failure cases: thesis-3.5's camera and path, other lines.
ExperimentResult run_on_floor(std::vector<FloorLine> lines, int max_landmarks = estimation::kMaxLandmarks,
                              const std::vector<PathSegment>* path = nullptr, double line_width_m = 0.0) {
  Scenario s = thesis_scenario();
  s.floor.lines = std::move(lines);
  if (path != nullptr) s.robot.path = *path;
  if (line_width_m > 0.0) s.floor.appearance.line_width_m = line_width_m;
  SlamExperiment e(s, FloorImageMode::kFloorTexture);
  if (max_landmarks != estimation::kMaxLandmarks) {
    estimation::EkfSlamConfig c = filter_config(s);
    c.max_landmarks = max_landmarks;
    e.mutable_filter() = estimation::EkfSlam(c);
  }
  return e.run(1);
}

// The robot-pose covariance's trace at each step.
std::vector<double> pose_variance_trace(const ExperimentResult& r) {
  std::vector<double> t;
  for (const StepRecord& s : r.steps) t.push_back(s.covariance(0, 0) + s.covariance(1, 1));
  return t;
}

}  // namespace

TEST(SlamExperiment, FloorWithNoLinesInViewFallsBackToOdometryWithAGrowingCovariance) {
  // One line 20 m away (a floor needs one): nothing is ever in view.
  const ExperimentResult r = run_on_floor({{20.0, 0.0}});
  LONGS_EQUAL(0, r.steps.back().landmarks);
  LONGS_EQUAL(0, r.counters.landmarks_added);
  LONGS_EQUAL(1, r.lines_unobserved);
  CHECK(std::isnan(r.max_rho_error_m));  // the summary says: no map to judge (null)
  // The estimate is dead reckoning (no update moved the calibration from 0):
  // the odometry-only path, step by step, with a covariance that grew from
  // the start (it need not grow at every step: on the way back the heading
  // and calibration errors of the way out partly cancel, and Σ knows it).
  for (const StepRecord& s : r.steps) {
    DOUBLES_EQUAL(s.odometry_only.x_m, s.estimate.x_m, 1e-9);
    DOUBLES_EQUAL(s.odometry_only.y_m, s.estimate.y_m, 1e-9);
    DOUBLES_EQUAL(s.odometry_only.yaw_rad, s.estimate.yaw_rad, 1e-9);
  }
  const std::vector<double> t = pose_variance_trace(r);
  CHECK(t.back() > 100.0 * t.front());
  CHECK(r.steps.back().covariance(2, 2) > 100.0 * r.steps.front().covariance(2, 2));
  CHECK(std::isfinite(r.nees_mean));
}

TEST(SlamExperiment, LinesTooDenseToSeparateInventNoLandmark) {
  // Joints 3 mm wide every 8 mm in both directions around the start (a fine
  // mesh, ~3 px pitch in the 160x120 image): no joint stands out. A short
  // path (0.4 m, a 90° turn, 0.3 m) keeps the floor texture small.
  std::vector<FloorLine> lines;
  for (int i = 0; i < 200; ++i) {
    lines.push_back({2.5 + 0.008 * i, 0.0});
    lines.push_back({2.3 + 0.008 * i, kPi / 2});
  }
  const std::vector<PathSegment> path = {{PathSegment::Kind::kForward, 0.4, 0.0, 0.0},
                                         {PathSegment::Kind::kRotate, 0.0, kPi / 2, 0.0},
                                         {PathSegment::Kind::kForward, 0.3, 0.0, 0.0}};
  const ExperimentResult r = run_on_floor(lines, estimation::kMaxLandmarks, &path, 0.003);
  // Whatever the filter keeps must be a true line (all lines here are within
  // 8 mm of another, so this only says nothing far off was made up) and the
  // estimate must stay sound.
  std::printf("\n  dense floor: %d landmarks, %d spurious, %llu updates, %llu ambiguous\n", r.steps.back().landmarks,
              r.spurious_landmarks, static_cast<unsigned long long>(r.counters.updates),
              static_cast<unsigned long long>(r.counters.ambiguous_rejected));
  LONGS_EQUAL(0, r.spurious_landmarks);
  for (const StepRecord& s : r.steps) CHECK(s.covariance.allFinite());
}

TEST(SlamExperiment, OneDirectionOfLinesLeavesTheAlongLineDirectionToOdometry) {
  // Only the thesis's three lines at alpha = 0 (x = const in the world): the
  // world y (along them) is never observed, and its variance grows.
  const ExperimentResult r = run_on_floor({{1.08, 0.0}, {2.16, 0.0}, {3.24, 0.0}});
  LONGS_EQUAL(0, r.spurious_landmarks);
  CHECK(r.steps.back().landmarks <= 3);
  CHECK(std::isfinite(r.max_rho_error_m));
  // The filter's frame is rotated by the start's -110°: project Σ on the world's y.
  const double a = deg_to_rad(-110.0);
  const Eigen::Vector2d world_y_in_filter(std::sin(a), std::cos(a));  // R(-a) (0, 1)
  const auto var_along = [&](const StepRecord& s) {
    return world_y_in_filter.dot(s.covariance.topLeftCorner<2, 2>() * world_y_in_filter);
  };
  const Eigen::Vector2d world_x_in_filter(world_y_in_filter.y(), -world_y_in_filter.x());
  const StepRecord& last = r.steps.back();
  const double along = var_along(last);
  const double across = world_x_in_filter.dot(last.covariance.topLeftCorner<2, 2>() * world_x_in_filter);
  std::printf("\n  one direction: sigma along the lines %.4f m, across %.4f m\n", std::sqrt(along), std::sqrt(across));
  CHECK(along > var_along(r.steps.front()));
  CHECK(along > 4.0 * across);  // the lines bound the across direction only
}

TEST(SlamExperiment, MoreLinesThanCapacityAreCountedAndNeverWrittenPastTheState) {
  // The thesis floor with a capacity of 3: the other lines are rejected and counted.
  const ExperimentResult r = run_on_floor(thesis_scenario().floor.lines, 3);
  LONGS_EQUAL(3, r.steps.back().landmarks);
  CHECK(r.counters.landmarks_rejected > 0);
  LONGS_EQUAL(0, r.spurious_landmarks);
  CHECK(std::isfinite(r.max_rho_error_m));
  CHECK(r.lines_missed >= 3);
  for (const StepRecord& s : r.steps) CHECK(s.covariance.allFinite());
}
