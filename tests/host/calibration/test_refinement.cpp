#include <CppUTest/TestHarness.h>

#include <cmath>

#include "calibration_fixtures.hpp"
#include "coopnav/calibration/calibrate.hpp"

using namespace coopnav::calibration;

namespace {

// k2 is the least well determined parameter (the pattern does not reach the
// image corners), so it gets its own tolerance.
void checkIntrinsicsEqual(const coopnav::CameraIntrinsics& truth, const coopnav::CameraIntrinsics& k, double pixel_tol,
                          double distortion_tol, double k2_tol) {
  DOUBLES_EQUAL(truth.fx, k.fx, pixel_tol);
  DOUBLES_EQUAL(truth.fy, k.fy, pixel_tol);
  DOUBLES_EQUAL(truth.cx, k.cx, pixel_tol);
  DOUBLES_EQUAL(truth.cy, k.cy, pixel_tol);
  DOUBLES_EQUAL(truth.k1, k.k1, distortion_tol);
  DOUBLES_EQUAL(truth.k2, k.k2, k2_tol);
  DOUBLES_EQUAL(truth.p1, k.p1, distortion_tol);
  DOUBLES_EQUAL(truth.p2, k.p2, distortion_tol);
}

}  // namespace

TEST_GROUP(Calibrate){};

TEST(Calibrate, RecoversIntrinsicsAndDistortionExactlyFromNoiseFreePoints) {
  const auto truth = calib_test::truthCamera();
  const auto views = calib_test::syntheticViews(truth, calib_test::viewPoses(truth, 5));
  const CalibrationResult r = calibrate_camera(views, truth.width_px, truth.height_px);
  CHECK(r.status == CalibrationStatus::kOk);
  CHECK(r.refinement.status == RefinementStatus::kConverged);
  checkIntrinsicsEqual(truth, r.camera, 1e-5, 1e-7, 1e-7);
  CHECK(r.rms_px < 1e-6);
}

TEST(Calibrate, RefinementLowersTheClosedFormErrorToTheNoiseLevel) {
  const auto truth = calib_test::truthCamera();
  const double sigma_px = 0.2;
  const auto views = calib_test::syntheticViews(truth, calib_test::viewPoses(truth, 6), sigma_px);
  const CalibrationResult r = calibrate_camera(views, truth.width_px, truth.height_px);
  CHECK(r.status == CalibrationStatus::kOk);
  // The closed form ignores distortion, so it starts far above the noise.
  CHECK(r.refinement.initial_rms_px > 1.0);
  // Residual of a 2-D Gaussian of sigma per axis: rms ~ sigma * sqrt(2 (1 - params / residuals)).
  const double expected = sigma_px * std::sqrt(2.0 * (1.0 - (8.0 + 6.0 * 6) / (2.0 * 81 * 6)));
  DOUBLES_EQUAL(expected, r.rms_px, 0.15 * expected);
  checkIntrinsicsEqual(truth, r.camera, 1.5, 0.02, 0.15);
}

TEST(Calibrate, PerViewErrorsAddUpToTheOverallRms) {
  const auto truth = calib_test::truthCamera();
  const auto views = calib_test::syntheticViews(truth, calib_test::viewPoses(truth, 4), 0.3);
  const CalibrationResult r = calibrate_camera(views, truth.width_px, truth.height_px);
  CHECK(r.status == CalibrationStatus::kOk);
  LONGS_EQUAL(4, r.view_rms_px.size());
  double sum_sq = 0.0;
  for (double e : r.view_rms_px) sum_sq += e * e * 81.0;
  DOUBLES_EQUAL(r.rms_px, std::sqrt(sum_sq / (4.0 * 81.0)), 1e-12);
}

TEST(Calibrate, RefusesFewerThanThreeViews) {
  const auto truth = calib_test::truthCamera();
  const auto views = calib_test::syntheticViews(truth, calib_test::viewPoses(truth, 2));
  CHECK(calibrate_camera(views, truth.width_px, truth.height_px).status == CalibrationStatus::kTooFewViews);
}

TEST(Calibrate, RefusesNearParallelViews) {
  const auto truth = calib_test::truthCamera();
  coopnav::sim::ViewPoseOptions o;
  o.count = 4;
  o.min_tilt_deg = 0.5;  // every pattern within 1.5 degrees of fronto-parallel
  o.max_tilt_deg = 1.5;
  const auto poses = coopnav::sim::generate_view_poses(
      truth, coopnav::sim::make_line_grid_plane(calib_test::thesisPattern()).bounds, o);
  const auto views = calib_test::syntheticViews(truth, poses, 0.1);
  // Refused either by the normal-spread gate or, when the noise makes Zhang's
  // B indefinite first, by the closed form; never calibrated.
  const CalibrationResult r = calibrate_camera(views, truth.width_px, truth.height_px);
  CHECK(r.status == CalibrationStatus::kNearParallelViews || r.status == CalibrationStatus::kClosedFormFailed);
  CHECK(r.view_rms_px.empty());
}

TEST(Calibrate, NamesAViewWithTooFewPoints) {
  const auto truth = calib_test::truthCamera();
  auto views = calib_test::syntheticViews(truth, calib_test::viewPoses(truth, 3));
  views[1].pattern_xy_m.resize(5);
  views[1].image_px.resize(5);
  const CalibrationResult r = calibrate_camera(views, truth.width_px, truth.height_px);
  CHECK(r.status == CalibrationStatus::kTooFewPoints);
  LONGS_EQUAL(1, r.bad_view);
}
