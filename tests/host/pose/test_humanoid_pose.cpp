// The humanoid's floor pose through the robot, pan-tilt, camera and marker chain.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <random>

#include "allocation_counter.hpp"
#include "humanoid_test_rig.hpp"

using coopnav::deg_to_rad;
using coopnav::wrap_angle;
using namespace coopnav::pose;
using namespace coopnav::test;

namespace {

const Pose2D kRobot{1.0, -0.5, deg_to_rad(30.0)};
const double kPan = deg_to_rad(-10.0), kTilt = deg_to_rad(4.0);

HumanoidPoseStatus estimate(const HumanoidPoseSetup& s, const std::array<Eigen::Vector2d, 4>& px,
                            HumanoidPoseEstimate& out, const Eigen::Matrix3d& robot_cov = Eigen::Matrix3d::Zero()) {
  return estimate_humanoid_pose(s, px, kRobot, kPan, kTilt, robot_cov, out);
}

}  // namespace

TEST_GROUP(HumanoidPose){};

TEST(HumanoidPose, PanRotatesTheCameraAboutTheRobotsVerticalAxis) {
  const PanTiltMount mount;
  const Eigen::Isometry3d T =
      T_robot_pan_tilt(mount, deg_to_rad(90.0), 0.0) * T_pan_tilt_camera_forward(Eigen::Vector3d::Zero());
  CHECK(T.linear().col(2).isApprox(Eigen::Vector3d::UnitY(), 1e-12));  // optical axis towards robot +y (left)
  CHECK(T.translation().isApprox(mount.pivot_robot_m, 1e-12));
}

TEST(HumanoidPose, PositiveTiltLooksDown) {
  const Eigen::Isometry3d T =
      T_robot_pan_tilt(PanTiltMount{}, 0.0, deg_to_rad(30.0)) * T_pan_tilt_camera_forward(Eigen::Vector3d::Zero());
  const Eigen::Vector3d axis = T.linear().col(2);
  DOUBLES_EQUAL(-std::sin(deg_to_rad(30.0)), axis.z(), 1e-12);
  CHECK(axis.x() > 0.0);
}

TEST(HumanoidPose, FloorPoseRoundTripsThroughTheIsometry) {
  const Pose2D p{0.3, -1.2, deg_to_rad(-135.0)};
  const Pose2D q = floor_pose_of(to_isometry(p));
  DOUBLES_EQUAL(p.x_m, q.x_m, 1e-15);
  DOUBLES_EQUAL(p.y_m, q.y_m, 1e-15);
  DOUBLES_EQUAL(p.yaw_rad, q.yaw_rad, 1e-15);
}

TEST(HumanoidPose, ExactVerticesGiveTheHumanoidsPoseExactly) {
  const HumanoidPoseSetup s = vga_setup();
  const Pose2D truth = humanoid_ahead(kRobot, kPan, 1.5, 0.1, deg_to_rad(25.0));
  std::array<Eigen::Vector2d, 4> px;
  CHECK(vertices_of(s, T_world_camera_of(s, kRobot, kPan, kTilt), truth, px));
  HumanoidPoseEstimate e;
  CHECK(HumanoidPoseStatus::kOk == estimate(s, px, e));
  DOUBLES_EQUAL(truth.x_m, e.world_humanoid.x_m, 1e-9);
  DOUBLES_EQUAL(truth.y_m, e.world_humanoid.y_m, 1e-9);
  DOUBLES_EQUAL(0.0, wrap_angle(truth.yaw_rad - e.world_humanoid.yaw_rad), 1e-9);
}

TEST(HumanoidPose, CovarianceMatchesTheSpreadOfNoisySolutions) {
  // Small noise, where the first-order propagation holds (at 0.5 px the yaw
  // error of a 0.2 m marker at 1.5 m is not Gaussian: see docs/pose.md).
  HumanoidPoseSetup s = vga_setup();
  s.vertex_sigma_px = 0.05;
  const Pose2D truth = humanoid_ahead(kRobot, kPan, 1.5, 0.0, deg_to_rad(20.0));
  std::array<Eigen::Vector2d, 4> px;
  CHECK(vertices_of(s, T_world_camera_of(s, kRobot, kPan, kTilt), truth, px));
  HumanoidPoseEstimate nominal;
  CHECK(HumanoidPoseStatus::kOk == estimate(s, px, nominal));

  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, s.vertex_sigma_px);
  constexpr int kSamples = 400;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (int i = 0; i < kSamples; ++i) {
    std::array<Eigen::Vector2d, 4> noisy = px;
    for (auto& p : noisy) p += Eigen::Vector2d(noise(rng), noise(rng));
    HumanoidPoseEstimate e;
    CHECK(HumanoidPoseStatus::kOk == solve_humanoid_pose(s, noisy, kRobot, kPan, kTilt, e));
    const Eigen::Vector3d d(e.world_humanoid.x_m - truth.x_m, e.world_humanoid.y_m - truth.y_m,
                            wrap_angle(e.world_humanoid.yaw_rad - truth.yaw_rad));
    scatter += d * d.transpose();
  }
  const Eigen::Matrix3d empirical = scatter / kSamples;
  for (int i = 0; i < 3; ++i) {
    const double predicted_sigma = std::sqrt(nominal.covariance(i, i));
    const double empirical_sigma = std::sqrt(empirical(i, i));
    DOUBLES_EQUAL(1.0, empirical_sigma / predicted_sigma, 0.2);  // 400 samples: sigma known to ~4 %
  }
}

TEST(HumanoidPose, RobotPoseCovarianceIsPropagatedThroughTheLeverArm) {
  HumanoidPoseSetup s = vga_setup();
  s.vertex_sigma_px = 0.0;
  const Pose2D truth = humanoid_ahead(kRobot, kPan, 1.5, 0.0, 0.0);
  std::array<Eigen::Vector2d, 4> px;
  CHECK(vertices_of(s, T_world_camera_of(s, kRobot, kPan, kTilt), truth, px));
  Eigen::Matrix3d robot_cov = Eigen::Matrix3d::Zero();
  robot_cov(2, 2) = 0.01;  // heading only: 0.1 rad
  HumanoidPoseEstimate e;
  CHECK(HumanoidPoseStatus::kOk == estimate(s, px, e, robot_cov));
  // A heading error moves the humanoid perpendicular to the lever arm robot -> humanoid.
  const Eigen::Vector2d arm(truth.x_m - kRobot.x_m, truth.y_m - kRobot.y_m);
  DOUBLES_EQUAL(0.01 * arm.y() * arm.y(), e.covariance(0, 0), 1e-9);
  DOUBLES_EQUAL(0.01 * arm.x() * arm.x(), e.covariance(1, 1), 1e-9);
  DOUBLES_EQUAL(0.01, e.covariance(2, 2), 1e-12);
}

TEST(HumanoidPose, DegenerateVerticesGiveAnErrorAndLeaveTheOutputUntouched) {
  const HumanoidPoseSetup s = vga_setup();
  const std::array<Eigen::Vector2d, 4> on_a_line{Eigen::Vector2d(300, 240), Eigen::Vector2d(310, 240),
                                                 Eigen::Vector2d(320, 240), Eigen::Vector2d(330, 240)};
  HumanoidPoseEstimate e;
  e.world_humanoid = Pose2D{9.0, 9.0, 0.5};
  PlanarPoseStatus planar = PlanarPoseStatus::kOk;
  PlanarPoseCounters counters;
  HumanoidPoseOptions o;
  o.planar_status = &planar;
  o.counters = &counters;
  CHECK(HumanoidPoseStatus::kMarkerPoseFailed ==
        estimate_humanoid_pose(s, on_a_line, kRobot, kPan, kTilt, Eigen::Matrix3d::Zero(), o, e));
  CHECK(PlanarPoseStatus::kEdgeOn == planar);
  LONGS_EQUAL(1, counters.by_status[static_cast<std::size_t>(PlanarPoseStatus::kEdgeOn)]);
  DOUBLES_EQUAL(9.0, e.world_humanoid.x_m, 0.0);

  // The earlier path reports Kamata's own status.
  HumanoidPoseSetup kamata = s;
  kamata.solver = MarkerSolver::kKamataRefined;
  P4PStatus why = P4PStatus::kOk;
  CHECK(HumanoidPoseStatus::kP4PFailed ==
        estimate_humanoid_pose(kamata, on_a_line, kRobot, kPan, kTilt, Eigen::Matrix3d::Zero(), e, &why));
  CHECK(P4PStatus::kMarkerEdgeOn == why);
  DOUBLES_EQUAL(9.0, e.world_humanoid.x_m, 0.0);
}

TEST(HumanoidPose, BothSolversAgreeOnExactVerticesAndOnTheCovariance) {
  HumanoidPoseSetup two = vga_setup();
  HumanoidPoseSetup kamata = two;
  kamata.solver = MarkerSolver::kKamataRefined;
  const Pose2D truth = humanoid_ahead(kRobot, kPan, 1.8, -0.1, deg_to_rad(-30.0));
  std::array<Eigen::Vector2d, 4> px;
  CHECK(vertices_of(two, T_world_camera_of(two, kRobot, kPan, kTilt), truth, px));
  HumanoidPoseEstimate a, b;
  CHECK(HumanoidPoseStatus::kOk == estimate(two, px, a));
  CHECK(HumanoidPoseStatus::kOk == estimate(kamata, px, b));
  DOUBLES_EQUAL(b.world_humanoid.x_m, a.world_humanoid.x_m, 1e-9);
  DOUBLES_EQUAL(b.world_humanoid.y_m, a.world_humanoid.y_m, 1e-9);
  // σ²(JᵀJ)⁻¹ through the analytic chain Jacobian = σ²·J·Jᵀ by finite differences (no distortion here).
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double scale = std::sqrt(b.covariance(i, i) * b.covariance(j, j));
      DOUBLES_EQUAL(b.covariance(i, j) / scale, a.covariance(i, j) / scale, 1e-3);
    }
  }
}

TEST(HumanoidPose, APreviousPoseDecidesACloseBranchChoice) {
  // Far away and seen square-on, the flipped branch explains the image almost
  // as well; a previous pose on the true side must win.
  HumanoidPoseSetup s = vga_setup();
  s.vertex_sigma_px = 2.0;
  const Pose2D truth = humanoid_ahead(kRobot, kPan, 3.5, 0.0, deg_to_rad(6.0));
  std::array<Eigen::Vector2d, 4> px;
  CHECK(vertices_of(s, T_world_camera_of(s, kRobot, kPan, kTilt), truth, px));
  HumanoidPoseEstimate e;
  HumanoidPoseOptions o;
  o.previous_world_humanoid = &truth;
  CHECK(HumanoidPoseStatus::kOk == solve_humanoid_pose(s, px, kRobot, kPan, kTilt, o, e));
  CHECK(e.marker.close);
  CHECK(BranchDecision::kClosePrevious == e.marker.decision);
  DOUBLES_EQUAL(0.0, wrap_angle(truth.yaw_rad - e.world_humanoid.yaw_rad), 1e-6);
}

TEST(HumanoidPose, EstimateDoesNotAllocate) {
  const HumanoidPoseSetup s = vga_setup();
  std::array<Eigen::Vector2d, 4> px;
  CHECK(vertices_of(s, T_world_camera_of(s, kRobot, kPan, kTilt), humanoid_ahead(kRobot, kPan, 1.5, 0.0, 0.3), px));
  HumanoidPoseEstimate e;
  CountAllocations allocations;
  const HumanoidPoseStatus st = estimate(s, px, e);
  LONGS_EQUAL(0, allocations.stop().allocations);
  CHECK(HumanoidPoseStatus::kOk == st);
}
