// Line sensor model of thesis §3.3.2: Eq. 3.25/3.26, closest-α choice, H (Eq. 3.27), inverse model.
#include <CppUTest/TestHarness.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/estimation/line_model.hpp"
#include "numeric_jacobian.hpp"

using namespace coopnav;
using namespace coopnav::estimation;
using coopnav::estimation::test::numeric_jacobian;

namespace {

const Pose2D kPose{1.4, 0.6, deg_to_rad(-110.0)};
const Line2D kLandmark{2.16, deg_to_rad(0.0)};

Eigen::Vector2d as_vector(const Line2D& l) { return {l.rho_m, l.alpha_rad}; }

// A line given by a point and a direction, measured in the robot frame by geometry alone.
Line2D line_in_robot_frame(const Pose2D& pose, const Line2D& world_line) {
  // Closest point of the world line to the world origin, and the line direction.
  const Eigen::Vector2d n(std::cos(world_line.alpha_rad), std::sin(world_line.alpha_rad));
  const Eigen::Vector2d p = world_line.rho_m * n;
  const Eigen::Vector2d d(-n.y(), n.x());
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const Eigen::Matrix2d R_robot_world = (Eigen::Matrix2d() << c, s, -s, c).finished();
  const Eigen::Vector2d p_r = R_robot_world * (p - Eigen::Vector2d(pose.x_m, pose.y_m));
  const Eigen::Vector2d d_r = R_robot_world * d;
  const Eigen::Vector2d n_r(d_r.y(), -d_r.x());
  return canonical({p_r.dot(n_r), std::atan2(n_r.y(), n_r.x())});
}

}  // namespace

TEST_GROUP(LineModel){};

TEST(LineModel, BothBranchesDescribeTheSameLine) {
  const Line2D a = expected_measurement(kPose, kLandmark, SensorBranch::kEq325);
  const Line2D b = expected_measurement(kPose, kLandmark, SensorBranch::kEq326);
  DOUBLES_EQUAL(a.rho_m, -b.rho_m, 1e-12);
  DOUBLES_EQUAL(kPi, std::abs(wrap_angle(b.alpha_rad - a.alpha_rad)), 1e-12);
}

TEST(LineModel, ExpectedMeasurementMatchesGeometry) {
  const Line2D geometric = line_in_robot_frame(kPose, kLandmark);
  const SensorBranch branch = closest_branch(kPose, kLandmark, geometric);
  const Line2D h = expected_measurement(kPose, kLandmark, branch);
  DOUBLES_EQUAL(geometric.rho_m, h.rho_m, 1e-12);
  DOUBLES_EQUAL(0.0, wrap_angle(geometric.alpha_rad - h.alpha_rad), 1e-12);
}

TEST(LineModel, ClosestAlphaChoosesTheBranchNearTheMeasurement) {
  const Line2D a = expected_measurement(kPose, kLandmark, SensorBranch::kEq325);
  const Line2D b = expected_measurement(kPose, kLandmark, SensorBranch::kEq326);
  CHECK(closest_branch(kPose, kLandmark, {a.rho_m, a.alpha_rad + 0.1}) == SensorBranch::kEq325);
  CHECK(closest_branch(kPose, kLandmark, {b.rho_m, b.alpha_rad - 0.1}) == SensorBranch::kEq326);
}

TEST(LineModel, InnovationWrapsTheAngle) {
  const Eigen::Vector2d nu = innovation({0.5, deg_to_rad(179.0)}, {0.4, deg_to_rad(-179.0)});
  DOUBLES_EQUAL(0.1, nu(0), 1e-12);
  DOUBLES_EQUAL(deg_to_rad(-2.0), nu(1), 1e-12);
}

TEST(LineModel, HMatchesNumericalDerivativeForEq325) {
  const SensorJacobian H = jacobian_H(kPose, kLandmark, SensorBranch::kEq325);
  const auto f_pose = [&](const Eigen::Vector3d& s) {
    return as_vector(expected_measurement({s(0), s(1), s(2)}, kLandmark, SensorBranch::kEq325));
  };
  const auto f_lm = [&](const Eigen::Vector2d& l) {
    return as_vector(expected_measurement(kPose, {l(0), l(1)}, SensorBranch::kEq325));
  };
  CHECK(H.robot.isApprox(numeric_jacobian<2, 3>(f_pose, Eigen::Vector3d(kPose.x_m, kPose.y_m, kPose.yaw_rad)), 1e-7));
  CHECK(H.landmark.isApprox(numeric_jacobian<2, 2>(f_lm, as_vector(kLandmark)), 1e-7));
}

TEST(LineModel, HMatchesNumericalDerivativeForEq326) {
  const Line2D lm{0.98, deg_to_rad(90.0)};
  const SensorJacobian H = jacobian_H(kPose, lm, SensorBranch::kEq326);
  const auto f_pose = [&](const Eigen::Vector3d& s) {
    return as_vector(expected_measurement({s(0), s(1), s(2)}, lm, SensorBranch::kEq326));
  };
  const auto f_lm = [&](const Eigen::Vector2d& l) {
    return as_vector(expected_measurement(kPose, {l(0), l(1)}, SensorBranch::kEq326));
  };
  CHECK(H.robot.isApprox(numeric_jacobian<2, 3>(f_pose, Eigen::Vector3d(kPose.x_m, kPose.y_m, kPose.yaw_rad)), 1e-7));
  CHECK(H.landmark.isApprox(numeric_jacobian<2, 2>(f_lm, as_vector(lm)), 1e-7));
}

TEST(LineModel, InverseModelRoundTripsTheMeasurement) {
  const Line2D z = line_in_robot_frame(kPose, kLandmark);
  const Line2D lm = landmark_from_measurement(kPose, z);
  DOUBLES_EQUAL(kLandmark.rho_m, lm.rho_m, 1e-12);
  DOUBLES_EQUAL(0.0, wrap_angle(kLandmark.alpha_rad - lm.alpha_rad), 1e-12);
}

static void check_inverse_jacobian(const Pose2D& pose, const Line2D& z) {
  const InverseJacobian J = jacobian_inverse(pose, z);
  const auto f_pose = [&](const Eigen::Vector3d& s) {
    return as_vector(landmark_from_measurement({s(0), s(1), s(2)}, z));
  };
  const auto f_z = [&](const Eigen::Vector2d& m) { return as_vector(landmark_from_measurement(pose, {m(0), m(1)})); };
  CHECK(J.pose.isApprox(numeric_jacobian<2, 3>(f_pose, Eigen::Vector3d(pose.x_m, pose.y_m, pose.yaw_rad)), 1e-7));
  CHECK(J.measurement.isApprox(numeric_jacobian<2, 2>(f_z, as_vector(z)), 1e-7));
}

TEST(LineModel, InitialisationJacobianMatchesNumericalDerivative) {
  check_inverse_jacobian(kPose, {0.3, deg_to_rad(25.0)});
}

TEST(LineModel, InitialisationJacobianMatchesNumericalDerivativeWhenRhoFlips) {
  // ρM + x cos αF + y sin αF < 0: canonical() negates ρ; the Jacobian must follow.
  const Pose2D pose{-1.0, -0.5, deg_to_rad(10.0)};
  const Line2D z{0.2, deg_to_rad(-10.0)};
  CHECK(0.2 + pose.x_m * std::cos(0.0) + pose.y_m * std::sin(0.0) < 0.0);
  check_inverse_jacobian(pose, z);
}
