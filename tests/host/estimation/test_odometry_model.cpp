// Motion model of thesis §3.3.1: Eq. 3.8/3.10 switch, G (Eq. 3.15), V (Eq. 3.16), M (Eq. 3.17).
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/estimation/odometry_model.hpp"
#include "numeric_jacobian.hpp"

using namespace coopnav;
using namespace coopnav::estimation;
using coopnav::estimation::test::numeric_jacobian;

namespace {

// Unequal radii on purpose: the general-r V of this code, not only the thesis's r_R = r_L.
const DiffDriveGeometry kGeometry{0.0312, 0.0298, 0.262};
const Pose2D kPose{0.7, -1.3, deg_to_rad(37.0)};

WheelIncrement turning_increment() { return {0.9, 0.4}; }                     // Δθ ≈ 0.06 rad: arc model
WheelIncrement straight_increment() { return {0.5, 0.5 * 0.0312 / 0.0298}; }  // equal travel: Δθ = 0

Eigen::Vector3d as_vector(const Pose2D& p) { return {p.x_m, p.y_m, p.yaw_rad}; }

Eigen::Matrix3d numeric_G(const WheelIncrement& u) {
  return numeric_jacobian<3, 3>(
      [&](const Eigen::Vector3d& s) {
        return as_vector(predict_pose({s(0), s(1), s(2)}, kGeometry, u));
      },
      as_vector(kPose));
}

Eigen::Matrix<double, 3, 2> numeric_V(const WheelIncrement& u) {
  return numeric_jacobian<3, 2>(
      [&](const Eigen::Vector2d& e) {
        return as_vector(predict_pose(kPose, kGeometry, {u.right_rad + e(0), u.left_rad + e(1)}));
      },
      Eigen::Vector2d::Zero(), 1e-7);
}

}  // namespace

TEST_GROUP(OdometryModel){};

TEST(OdometryModel, DisplacementFollowsEq39) {
  const RobotDisplacement d = robot_displacement(kGeometry, {1.0, 2.0});
  DOUBLES_EQUAL((1.0 * 0.0312 + 2.0 * 0.0298) / 2.0, d.linear_m, 1e-15);
  DOUBLES_EQUAL((1.0 * 0.0312 - 2.0 * 0.0298) / 0.262, d.angular_rad, 1e-15);
}

TEST(OdometryModel, SwitchesToStraightModelBelowThreshold) {
  CHECK(motion_case(kGeometry, turning_increment()) == MotionCase::kArc);
  CHECK(motion_case(kGeometry, straight_increment()) == MotionCase::kStraight);
  // Just below and above the documented threshold.
  const double travel_rad = 1.0;
  const double below = kStraightThresholdRad * 0.9 * kGeometry.baseline_m / kGeometry.wheel_radius_right_m;
  const double above = kStraightThresholdRad * 1.1 * kGeometry.baseline_m / kGeometry.wheel_radius_right_m;
  const double left = travel_rad * kGeometry.wheel_radius_right_m / kGeometry.wheel_radius_left_m;
  CHECK(motion_case(kGeometry, {travel_rad + below, left}) == MotionCase::kStraight);
  CHECK(motion_case(kGeometry, {travel_rad + above, left}) == MotionCase::kArc);
}

TEST(OdometryModel, ArcAndStraightModelsAgreeAtTheThreshold) {
  const double left = 1.0 * kGeometry.wheel_radius_right_m / kGeometry.wheel_radius_left_m;
  const double delta = kStraightThresholdRad * kGeometry.baseline_m / kGeometry.wheel_radius_right_m;
  const Pose2D below = predict_pose(kPose, kGeometry, {1.0 + 0.999 * delta, left});
  const Pose2D above = predict_pose(kPose, kGeometry, {1.0 + 1.001 * delta, left});
  // The inputs differ by 0.002·Δθ_threshold = 2e-7 rad of heading; the models differ
  // by the truncation error of Eq. 3.10, ΔL·Δθ/2 ≈ 1.6e-6 m here: no jump at the switch.
  DOUBLES_EQUAL(above.x_m, below.x_m, 3e-6);
  DOUBLES_EQUAL(above.y_m, below.y_m, 3e-6);
  DOUBLES_EQUAL(above.yaw_rad, below.yaw_rad, 2.5e-7);
}

TEST(OdometryModel, ArcModelMovesAlongACircle) {
  // Quarter circle of radius 1 m, from the origin facing +x: ends at (1, 1) facing +y.
  const DiffDriveGeometry g{0.05, 0.05, 0.4};
  const double quarter = kPi / 2.0;
  const double right_rad = (1.0 + 0.2) * quarter / 0.05, left_rad = (1.0 - 0.2) * quarter / 0.05;
  const Pose2D p = predict_pose({0.0, 0.0, 0.0}, g, {right_rad, left_rad});
  DOUBLES_EQUAL(1.0, p.x_m, 1e-12);
  DOUBLES_EQUAL(1.0, p.y_m, 1e-12);
  DOUBLES_EQUAL(quarter, p.yaw_rad, 1e-12);
}

TEST(OdometryModel, GArcMatchesNumericalDerivative) {
  CHECK(motion_case(kGeometry, turning_increment()) == MotionCase::kArc);
  CHECK(jacobian_G(kPose, kGeometry, turning_increment()).isApprox(numeric_G(turning_increment()), 1e-7));
}

TEST(OdometryModel, GStraightMatchesNumericalDerivative) {
  CHECK(jacobian_G(kPose, kGeometry, straight_increment()).isApprox(numeric_G(straight_increment()), 1e-7));
}

TEST(OdometryModel, VArcMatchesNumericalDerivative) {
  const Eigen::Matrix<double, 3, 2> analytic = jacobian_V(kPose, kGeometry, turning_increment());
  CHECK((analytic - numeric_V(turning_increment())).cwiseAbs().maxCoeff() < 1e-7);
}

TEST(OdometryModel, VStraightMatchesNumericalDerivative) {
  // The numerical derivative crosses into the arc model (ε moves Δθ off zero): the
  // straight-case V must agree with it, i.e. with the limit of Eq. 3.16.
  const Eigen::Matrix<double, 3, 2> analytic = jacobian_V(kPose, kGeometry, straight_increment());
  CHECK((analytic - numeric_V(straight_increment())).cwiseAbs().maxCoeff() < 1e-6);
}

TEST(OdometryModel, VArcEqualsThesisFormulaForEqualRadii) {
  // Eq. 3.16 as printed (r_R = r_L = r).
  const double r = 0.03, b = 0.25, aR = 1.1, aL = 0.6, th = kPose.yaw_rad;
  const DiffDriveGeometry g{r, r, b};
  const double beta = th + r * (aR - aL) / b;
  const double V1 = r * (aR + aL) / (2.0 * (aR - aL));
  const double V2 = -b * aL / ((aR - aL) * (aR - aL));
  const double V3 = b * aR / ((aR - aL) * (aR - aL));
  const Eigen::Matrix<double, 3, 2> V = jacobian_V(kPose, g, {aR, aL});
  DOUBLES_EQUAL(V1 * std::cos(beta) + V2 * (std::sin(beta) - std::sin(th)), V(0, 0), 1e-12);
  DOUBLES_EQUAL(-V1 * std::cos(beta) + V3 * (std::sin(beta) - std::sin(th)), V(0, 1), 1e-12);
  DOUBLES_EQUAL(V1 * std::sin(beta) - V2 * (std::cos(beta) - std::cos(th)), V(1, 0), 1e-12);
  DOUBLES_EQUAL(-V1 * std::sin(beta) - V3 * (std::cos(beta) - std::cos(th)), V(1, 1), 1e-12);
  DOUBLES_EQUAL(r / b, V(2, 0), 1e-15);
  DOUBLES_EQUAL(-r / b, V(2, 1), 1e-15);
}

TEST(OdometryModel, NoiseMIsProportionalToWheelTravel) {
  const Eigen::Matrix2d M = noise_M({0.05, 0.08}, {-2.0, 0.5});
  DOUBLES_EQUAL(0.05 * 2.0 * 0.05 * 2.0, M(0, 0), 1e-15);
  DOUBLES_EQUAL(0.08 * 0.5 * 0.08 * 0.5, M(1, 1), 1e-15);
  DOUBLES_EQUAL(0.0, M(0, 1), 0.0);
  DOUBLES_EQUAL(0.0, M(1, 0), 0.0);
}

namespace {

Eigen::Matrix3d numeric_geometry_jacobian(const WheelIncrement& u, const Eigen::Vector3d& c0) {
  return numeric_jacobian<3, 3>(
      [&](const Eigen::Vector3d& c) { return as_vector(predict_pose(kPose, corrected_geometry(kGeometry, c), u)); }, c0,
      1e-7);
}

}  // namespace

TEST(OdometryModel, CorrectedGeometryScalesRadiiAndBaseline) {
  const DiffDriveGeometry g = corrected_geometry(kGeometry, {0.01, -0.02, 0.05});
  DOUBLES_EQUAL(kGeometry.wheel_radius_right_m * 1.01, g.wheel_radius_right_m, 1e-15);
  DOUBLES_EQUAL(kGeometry.wheel_radius_left_m * 0.98, g.wheel_radius_left_m, 1e-15);
  DOUBLES_EQUAL(kGeometry.baseline_m * 1.05, g.baseline_m, 1e-15);
}

TEST(OdometryModel, GeometryJacobianMatchesNumericalDerivativeOnArcsTurnsAndStraightLines) {
  const Eigen::Vector3d c(0.004, -0.003, 0.02);
  const WheelIncrement turn_in_place{0.4, -0.4 * kGeometry.wheel_radius_right_m / kGeometry.wheel_radius_left_m};
  for (const WheelIncrement& u : {turning_increment(), straight_increment(), turn_in_place}) {
    const Eigen::Matrix3d analytic = jacobian_geometry(kPose, kGeometry, c, u);
    const Eigen::Matrix3d numeric = numeric_geometry_jacobian(u, c);
    CHECK_TEXT((analytic - numeric).cwiseAbs().maxCoeff() < 1e-6, "dp/dc differs from the numerical derivative");
    CHECK(analytic.cwiseAbs().maxCoeff() > 1e-4);  // not trivially zero
  }
}
