// The Levenberg–Marquardt-damped Gauss–Newton refinement after Kamata's P4P.
#include <CppUTest/TestHarness.h>

#include <random>

#include "allocation_counter.hpp"
#include "coopnav/pose/pose_refine.hpp"
#include "p4p_test_views.hpp"

using namespace coopnav::pose;
using namespace coopnav::test;

namespace {
const ModelPoints kRhombus = rhombus_model(0.20, 0.16);
}

TEST_GROUP(PoseRefine){};

TEST(PoseRefine, ExactPoseStaysExact) {
  const Eigen::Isometry3d T_true = marker_pose({0.1, 0.0, 1.5}, 0.4, -0.2, 0.3);
  Eigen::Isometry3d T = T_true;
  DOUBLES_EQUAL(0.0, refine_pose_gauss_newton(kRhombus, project_exact(kRhombus, T_true), T), 1e-12);
  CHECK(T.isApprox(T_true, 1e-10));
}

TEST(PoseRefine, PerturbedPoseConvergesToTheTruthOnExactData) {
  const Eigen::Isometry3d T_true = marker_pose({-0.2, 0.1, 2.0}, -0.5, 0.3, 1.0);
  Eigen::Isometry3d T = T_true;
  T.translation() += Eigen::Vector3d(0.02, -0.01, 0.05);
  T.linear() = T.linear() * Eigen::AngleAxisd(0.05, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  refine_pose_gauss_newton(kRhombus, project_exact(kRhombus, T_true), T);
  CHECK(T.isApprox(T_true, 1e-8));
}

TEST(PoseRefine, NeverRaisesTheReprojectionErrorOfKamatasSolutionOnNoisyViews) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 1.0 / 600.0);  // 1 px at f = 600 px
  int improved = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Isometry3d T_true = random_marker_pose(rng);
    ImagePoints x = project_exact(kRhombus, T_true);
    for (auto& p : x) p += Eigen::Vector2d(noise(rng), noise(rng));
    Eigen::Isometry3d T;
    if (solve_kamata_p4p(kRhombus, x, T) != P4PStatus::kOk) continue;
    const double before = reprojection_rms(kRhombus, x, T);
    const double after = refine_pose_gauss_newton(kRhombus, x, T);
    CHECK(after <= before);
    DOUBLES_EQUAL(after, reprojection_rms(kRhombus, x, T), 1e-15);
    if (after < 0.5 * before) ++improved;
  }
  CHECK(improved > 100);
}

TEST(PoseRefine, RefineDoesNotAllocate) {
  const Eigen::Isometry3d T_true = marker_pose({0.0, 0.0, 1.5}, 0.2, 0.1, 0.0);
  ImagePoints x = project_exact(kRhombus, T_true);
  x[0].x() += 1e-3;
  Eigen::Isometry3d T = T_true;
  CountAllocations allocations;
  refine_pose_gauss_newton(kRhombus, x, T);
  LONGS_EQUAL(0, allocations.stop().allocations);
}
