#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <string>

#include "calibration_fixtures.hpp"
#include "coopnav/calibration/homography.hpp"
#include "coopnav/calibration/zhang_closed_form.hpp"

using namespace coopnav::calibration;

namespace {

std::vector<Eigen::Matrix3d> homographiesOf(const std::vector<PlanarView>& views) {
  std::vector<Eigen::Matrix3d> H(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    CHECK(estimate_view_homography(views[i].pattern_xy_m, views[i].image_px, H[i]) == HomographyStatus::kOk);
  }
  return H;
}

coopnav::CameraIntrinsics pinholeTruth() { return calib_test::withoutDistortion(calib_test::truthCamera()); }

}  // namespace

TEST_GROUP(Homography){};

TEST(Homography, MapsNoiseFreePatternPointsOntoTheirImages) {
  const auto k = pinholeTruth();
  const auto views = calib_test::syntheticViews(k, calib_test::viewPoses(k, 1));
  Eigen::Matrix3d H;
  CHECK(estimate_view_homography(views[0].pattern_xy_m, views[0].image_px, H) == HomographyStatus::kOk);
  DOUBLES_EQUAL(1.0, H(2, 2), 1e-15);
  for (std::size_t i = 0; i < views[0].pattern_xy_m.size(); ++i) {
    Eigen::Vector2d uv;
    CHECK(coopnav::vision::apply_homography(H, views[0].pattern_xy_m[i], uv));
    CHECK((uv - views[0].image_px[i]).norm() < 1e-8);
  }
}

TEST(Homography, RefusesFewerThanFourPoints) {
  const std::vector<Eigen::Vector2d> xy{{0, 0}, {1, 0}, {0, 1}}, uv{{10, 10}, {20, 10}, {10, 20}};
  Eigen::Matrix3d H;
  CHECK(estimate_view_homography(xy, uv, H) == HomographyStatus::kTooFewPoints);
}

TEST(Homography, RefusesCollinearPoints) {
  std::vector<Eigen::Vector2d> xy, uv;
  for (int i = 0; i < 8; ++i) {
    xy.emplace_back(0.01 * i, 0.0);
    uv.emplace_back(100.0 + 7.0 * i, 50.0 + 3.0 * i);
  }
  Eigen::Matrix3d H;
  CHECK(estimate_view_homography(xy, uv, H) == HomographyStatus::kDegenerate);
}

// The Gauss-Newton step is what this adds to the plain DLT: on noisy image
// points its image-space error is no larger (and here smaller).
TEST(Homography, RefinementLowersTheImageErrorOfTheDlt) {
  const auto k = pinholeTruth();
  auto views = calib_test::syntheticViews(k, calib_test::viewPoses(k, 1));
  std::uint32_t state = 12345;
  for (auto& p : views[0].image_px) {
    state = state * 1664525u + 1013904223u;
    p.x() += 0.5 * (static_cast<double>(state >> 8) / 16777216.0 - 0.5);
    state = state * 1664525u + 1013904223u;
    p.y() += 0.5 * (static_cast<double>(state >> 8) / 16777216.0 - 0.5);
  }
  Eigen::Matrix3d H_dlt, H_ml;
  CHECK(coopnav::vision::estimate_homography(views[0].pattern_xy_m, views[0].image_px, H_dlt) == HomographyStatus::kOk);
  CHECK(estimate_view_homography(views[0].pattern_xy_m, views[0].image_px, H_ml) == HomographyStatus::kOk);
  auto cost = [&](const Eigen::Matrix3d& H) {
    double c = 0.0;
    for (std::size_t i = 0; i < views[0].pattern_xy_m.size(); ++i) {
      c += ((H * views[0].pattern_xy_m[i].homogeneous()).hnormalized() - views[0].image_px[i]).squaredNorm();
    }
    return c;
  };
  CHECK_TEXT(cost(H_ml) < cost(H_dlt), (std::to_string(cost(H_ml)) + " vs " + std::to_string(cost(H_dlt))).c_str());
}

TEST_GROUP(ZhangClosedForm){};

TEST(ZhangClosedForm, RecoversThePinholeIntrinsicsFromNoiseFreeViews) {
  const auto k = pinholeTruth();
  const auto H = homographiesOf(calib_test::syntheticViews(k, calib_test::viewPoses(k, 4)));
  ClosedFormIntrinsics out;
  CHECK(zhang_intrinsics(H, k.width_px, k.height_px, out) == ClosedFormStatus::kOk);
  DOUBLES_EQUAL(k.fx, out.A(0, 0), 1e-6);
  DOUBLES_EQUAL(k.fy, out.A(1, 1), 1e-6);
  DOUBLES_EQUAL(k.cx, out.A(0, 2), 1e-6);
  DOUBLES_EQUAL(k.cy, out.A(1, 2), 1e-6);
  DOUBLES_EQUAL(0.0, out.A(0, 1), 1e-6);
}

TEST(ZhangClosedForm, RecoversASkewedCameraWithThreeViews) {
  auto k = pinholeTruth();
  k.skew = -1.04;  // the thesis's own gamma (Eq. 4.4)
  const auto H = homographiesOf(calib_test::syntheticViews(k, calib_test::viewPoses(k, 3)));
  ClosedFormIntrinsics out;
  CHECK(zhang_intrinsics(H, k.width_px, k.height_px, out) == ClosedFormStatus::kOk);
  DOUBLES_EQUAL(-1.04, out.A(0, 1), 1e-6);
  DOUBLES_EQUAL(k.fx, out.A(0, 0), 1e-6);
}

TEST(ZhangClosedForm, SolvesTwoViewsWithTheZeroSkewConstraint) {
  const auto k = pinholeTruth();
  const auto H = homographiesOf(calib_test::syntheticViews(k, calib_test::viewPoses(k, 2)));
  ClosedFormIntrinsics out;
  CHECK(zhang_intrinsics(H, k.width_px, k.height_px, out) == ClosedFormStatus::kOk);
  DOUBLES_EQUAL(0.0, out.A(0, 1), 1e-9);
  DOUBLES_EQUAL(k.fx, out.A(0, 0), 1e-6);
  DOUBLES_EQUAL(k.cy, out.A(1, 2), 1e-6);
}

TEST(ZhangClosedForm, RefusesASingleView) {
  const auto k = pinholeTruth();
  const auto H = homographiesOf(calib_test::syntheticViews(k, calib_test::viewPoses(k, 1)));
  ClosedFormIntrinsics out;
  CHECK(zhang_intrinsics(H, k.width_px, k.height_px, out) == ClosedFormStatus::kTooFewViews);
}

TEST(ZhangClosedForm, RefusesParallelViews) {
  const auto k = pinholeTruth();
  auto poses = calib_test::viewPoses(k, 3);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    poses[i].linear() = poses[0].linear();  // same orientation, different positions
  }
  const auto H = homographiesOf(calib_test::syntheticViews(k, poses));
  ClosedFormIntrinsics out;
  CHECK(zhang_intrinsics(H, k.width_px, k.height_px, out) == ClosedFormStatus::kDegenerateViews);
}

TEST(ZhangClosedForm, ExtrinsicsReproduceTheTruePose) {
  const auto k = pinholeTruth();
  const auto poses = calib_test::viewPoses(k, 3);
  const auto H = homographiesOf(calib_test::syntheticViews(k, poses));
  ClosedFormIntrinsics out;
  CHECK(zhang_intrinsics(H, k.width_px, k.height_px, out) == ClosedFormStatus::kOk);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Isometry3d T = zhang_extrinsics(out.A, H[i]);
    CHECK((T.translation() - poses[i].translation()).norm() < 1e-7);
    CHECK((T.linear() - poses[i].linear()).norm() < 1e-7);
  }
}
