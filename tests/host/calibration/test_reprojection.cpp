#include <CppUTest/TestHarness.h>

#include "calibration_fixtures.hpp"
#include "coopnav/calibration/reprojection.hpp"

using namespace coopnav::calibration;

namespace {

Eigen::Isometry3d aTiltedPose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, 1.0, 0.2).normalized())).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.05, -0.04, 0.35);
  return T;
}

const Eigen::Vector2d kPointNearTheCorner(0.16, 0.14);

Eigen::Vector2d projected(const coopnav::CameraIntrinsics& k, const Eigen::Isometry3d& T) {
  Eigen::Vector2d uv;
  CHECK(project_pattern_point(k, T, kPointNearTheCorner, uv, nullptr, nullptr));
  return uv;
}

}  // namespace

TEST_GROUP(Reprojection){};

TEST(Reprojection, AgreesWithTheCommonCameraModel) {
  const auto k = calib_test::truthCamera();
  const Eigen::Isometry3d T = aTiltedPose();
  Eigen::Vector2d expected;
  CHECK(coopnav::project(k, T * Eigen::Vector3d(kPointNearTheCorner.x(), kPointNearTheCorner.y(), 0), expected));
  CHECK((projected(k, T) - expected).norm() < 1e-12);
}

TEST(Reprojection, IntrinsicJacobianMatchesCentralDifferences) {
  const auto k = calib_test::truthCamera();
  const Eigen::Isometry3d T = aTiltedPose();
  Eigen::Vector2d uv;
  IntrinsicJacobian J;
  CHECK(project_pattern_point(k, T, kPointNearTheCorner, uv, &J, nullptr));
  for (int p = 0; p < kIntrinsicParams; ++p) {
    const double h = p < 4 ? 1e-4 : 1e-7;
    Eigen::Matrix<double, kIntrinsicParams, 1> d = Eigen::Matrix<double, kIntrinsicParams, 1>::Zero();
    d(p) = h;
    auto kp = k, km = k;
    apply_intrinsic_increment(kp, d);
    apply_intrinsic_increment(km, -d);
    const Eigen::Vector2d numeric = (projected(kp, T) - projected(km, T)) / (2.0 * h);
    CHECK_TEXT((numeric - J.col(p)).norm() < 1e-5 * (1.0 + J.col(p).norm()), "intrinsic column");
  }
}

TEST(Reprojection, PoseJacobianMatchesCentralDifferences) {
  const auto k = calib_test::truthCamera();
  const Eigen::Isometry3d T = aTiltedPose();
  Eigen::Vector2d uv;
  PoseJacobian J;
  CHECK(project_pattern_point(k, T, kPointNearTheCorner, uv, nullptr, &J));
  for (int p = 0; p < kPoseParams; ++p) {
    const double h = 1e-7;
    Eigen::Matrix<double, kPoseParams, 1> d = Eigen::Matrix<double, kPoseParams, 1>::Zero();
    d(p) = h;
    Eigen::Isometry3d Tp = T, Tm = T;
    apply_pose_increment(Tp, d);
    apply_pose_increment(Tm, -d);
    const Eigen::Vector2d numeric = (projected(k, Tp) - projected(k, Tm)) / (2.0 * h);
    CHECK_TEXT((numeric - J.col(p)).norm() < 1e-5 * (1.0 + J.col(p).norm()), "pose column");
  }
}

TEST(Reprojection, RefusesAPointBehindTheCamera) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, -0.5);
  Eigen::Vector2d uv(-7, -7);
  CHECK_FALSE(project_pattern_point(calib_test::truthCamera(), T, {0.0, 0.0}, uv, nullptr, nullptr));
  DOUBLES_EQUAL(-7.0, uv.x(), 0.0);
}
