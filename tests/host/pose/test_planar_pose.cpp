// The two-branch planar pose (planar_pose.hpp): both minima found, the right
// one chosen, closeness reported, a previous pose deciding close choices, the
// covariance, and a status (never a NaN) for degenerate input.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "coopnav/pose/planar_pose.hpp"
#include "coopnav/pose/pose_refine.hpp"
#include "p4p_test_views.hpp"

using coopnav::deg_to_rad;
using namespace coopnav::pose;
using namespace coopnav::test;

namespace {

const ModelPoints kModel = rhombus_model(0.20, 0.16);

bool result_is_finite(const PlanarPoseResult& r) {
  return r.T_camera_marker.matrix().allFinite() && r.T_alternative.matrix().allFinite() && r.covariance.allFinite() &&
         std::isfinite(r.rms) && std::isfinite(r.rms_alternative) && std::isfinite(r.delta_chi2);
}

// The other minimum for exact data at T: the alternative of a solve on T's exact image.
Eigen::Isometry3d wrong_branch_minimum(const Eigen::Isometry3d& T) {
  PlanarPoseResult r;
  CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, project_exact(kModel, T), nullptr, PlanarPoseConfig{}, r));
  return r.T_alternative;
}

double normal_angle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return std::acos(std::clamp(a.linear().col(2).dot(b.linear().col(2)), -1.0, 1.0));
}

}  // namespace

TEST_GROUP(PlanarPose){};

TEST(PlanarPose, ExactViewsGiveTheTruePoseAndTheOtherMinimum) {
  std::mt19937 rng(11);
  int two_minima = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Isometry3d T = random_marker_pose(rng);
    if (T.linear().col(2).dot(T.translation()) >= 0.0) continue;  // its back faces the camera
    PlanarPoseResult r;
    CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, project_exact(kModel, T), nullptr, {}, r));
    CHECK(result_is_finite(r));
    CHECK(rotation_error_rad(r.T_camera_marker.linear(), T.linear()) < 1e-6);
    CHECK((r.T_camera_marker.translation() - T.translation()).norm() < 1e-6 * T.translation().norm());
    if (r.decision != BranchDecision::kSingle) {
      ++two_minima;
      CHECK(r.rms_alternative > r.rms);
      CHECK(rotation_error_rad(r.T_alternative.linear(), T.linear()) > 0.01);
    }
  }
  CHECK(two_minima > 150);  // most views have a second minimum
}

TEST(PlanarPose, FlippedPoseMirrorsTheNormalThroughTheLineOfSight) {
  const Eigen::Isometry3d T = marker_pose({0.3, -0.2, 3.0}, deg_to_rad(25.0), deg_to_rad(-10.0), deg_to_rad(15.0));
  const Eigen::Isometry3d F = flipped_planar_pose(kModel, T);
  const Eigen::Vector3d v = T.translation().normalized();
  const Eigen::Vector3d n = T.linear().col(2), m = F.linear().col(2);
  CHECK((m - (2.0 * n.dot(v) * v - n)).norm() < 1e-12);  // rotation by π about v
  DOUBLES_EQUAL(1.0, F.linear().determinant(), 1e-12);
  CHECK((F.translation() - T.translation()).norm() < 1e-12);
  // Same image to first order: far away, the flip moves the vertices by a small fraction of the marker's size.
  const ImagePoints a = project_exact(kModel, T), b = project_exact(kModel, F);
  const double size = (a[0] - a[2]).norm();
  for (std::size_t i = 0; i < 4; ++i) CHECK((a[i] - b[i]).norm() < 0.05 * size);
}

TEST(PlanarPose, TheRightBranchIsChosenWhereKamataPlusGaussNewtonSettlesInTheWrongOne) {
  // 0.5 px noise, markers 1-2 m away turned 20-45°: the wrong minimum is near,
  // but unless the solver reports the choice as close the reprojection error
  // must pick the right branch — also in the views where Kamata's pose refined
  // by Gauss–Newton alone ends more than 10° off.
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.5 / 600.0);
  std::uniform_real_distribution<double> depth(1.0, 2.0), tilt(20.0, 45.0), sign(-1.0, 1.0);
  PlanarPoseConfig c;
  c.vertex_sigma = 0.5 / 600.0;
  int decided = 0, gauss_newton_wrong = 0;
  for (int i = 0; i < 400; ++i) {
    const double yaw = deg_to_rad(tilt(rng)) * (sign(rng) < 0 ? -1.0 : 1.0);
    const Eigen::Isometry3d T = marker_pose({0.1 * sign(rng), 0.1 * sign(rng), depth(rng)}, yaw,
                                            deg_to_rad(10.0) * sign(rng), deg_to_rad(30.0) * sign(rng));
    ImagePoints x = project_exact(kModel, T);
    for (auto& p : x) p += Eigen::Vector2d(noise(rng), noise(rng));
    PlanarPoseResult r;
    CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, x, nullptr, c, r));
    if (r.decision == BranchDecision::kSingle || r.close) continue;
    ++decided;
    CHECK(normal_angle(r.T_camera_marker, T) < normal_angle(r.T_alternative, T));
    CHECK(normal_angle(r.T_camera_marker, T) < deg_to_rad(10.0));
    CHECK(r.delta_chi2 >= c.close_chi2);
    Eigen::Isometry3d K;
    if (solve_kamata_p4p(kModel, x, K) == P4PStatus::kOk) {
      refine_pose_gauss_newton(kModel, x, K);
      if (normal_angle(K, T) > deg_to_rad(10.0)) ++gauss_newton_wrong;
    }
  }
  CHECK(decided > 300);
  CHECK(gauss_newton_wrong > 5);  // the situation the two branches are for does occur in this set
}

TEST(PlanarPose, TheBranchThatReprojectsBetterIsChosenOnEitherSide) {
  // Images interpolated between the true pose's and the other minimum's:
  // nearer the truth the truth must be chosen, nearer the other minimum the
  // other one, whichever of them Kamata's pose lies nearer.
  const Eigen::Isometry3d T = marker_pose({-0.1, 0.1, 2.5}, deg_to_rad(-18.0), deg_to_rad(8.0), deg_to_rad(-5.0));
  const Eigen::Isometry3d W = wrong_branch_minimum(T);
  CHECK(normal_angle(T, W) > deg_to_rad(10.0));
  const ImagePoints xt = project_exact(kModel, T), xw = project_exact(kModel, W);
  int branches_seen[2] = {0, 0};  // without Kamata's seed (then the first candidate is either)
  for (const bool kamata_seed : {true, false}) {
    for (const double f : {0.0, 0.2, 0.35, 0.65, 0.8, 1.0}) {
      ImagePoints x;
      for (std::size_t i = 0; i < 4; ++i) x[i] = xt[i] + f * (xw[i] - xt[i]);
      PlanarPoseConfig c;
      c.vertex_sigma = 1e-6;  // clear choices
      c.kamata_seed = kamata_seed;
      PlanarPoseResult r;
      CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, x, nullptr, c, r));
      CHECK(r.decision == BranchDecision::kReprojection);
      CHECK(r.rms < r.rms_alternative);
      const Eigen::Isometry3d& nearer = f < 0.5 ? T : W;
      const Eigen::Isometry3d& farther = f < 0.5 ? W : T;
      CHECK(normal_angle(r.T_camera_marker, nearer) < normal_angle(r.T_camera_marker, farther));
      CHECK(normal_angle(r.T_alternative, farther) < normal_angle(r.T_alternative, nearer));
      if (!kamata_seed) ++branches_seen[static_cast<int>(r.branch)];
    }
  }
  // Both labels occur: the choice is made by the reprojection error, not by
  // which candidate was refined first.
  CHECK(branches_seen[0] > 0);
  CHECK(branches_seen[1] > 0);
}

TEST(PlanarPose, ACloseChoiceIsReportedAndAPreviousPoseDecidesIt) {
  // An image between the true pose's and the other minimum's, nearer the
  // other one: by reprojection the wrong branch wins, by a small margin.
  const Eigen::Isometry3d T = marker_pose({0.2, 0.1, 3.0}, deg_to_rad(12.0), deg_to_rad(5.0), deg_to_rad(10.0));
  const Eigen::Isometry3d W = wrong_branch_minimum(T);
  CHECK(normal_angle(T, W) > deg_to_rad(10.0));
  const ImagePoints xt = project_exact(kModel, T), xw = project_exact(kModel, W);
  ImagePoints x;
  for (std::size_t i = 0; i < 4; ++i) x[i] = xt[i] + 0.7 * (xw[i] - xt[i]);
  double spread = 0.0;
  for (std::size_t i = 0; i < 4; ++i) spread = std::max(spread, (xw[i] - xt[i]).norm());
  PlanarPoseConfig c;
  c.vertex_sigma = spread;  // the two images differ by about the noise: a close call

  PlanarPoseCounters counters;
  PlanarPoseResult alone;
  CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, x, nullptr, c, alone, &counters));
  CHECK(alone.close);
  CHECK(BranchDecision::kCloseReprojection == alone.decision);
  CHECK(normal_angle(alone.T_camera_marker, W) < normal_angle(alone.T_camera_marker, T));  // the wrong one
  CHECK(alone.delta_chi2 >= 0.0 && alone.delta_chi2 < c.close_chi2);

  PlanarPoseResult with_previous;
  CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, x, &T, c, with_previous, &counters));
  CHECK(with_previous.close);
  CHECK(BranchDecision::kClosePrevious == with_previous.decision);
  CHECK(normal_angle(with_previous.T_camera_marker, T) < normal_angle(with_previous.T_camera_marker, W));
  CHECK(with_previous.delta_chi2 < 0.0);  // it overruled a (slightly) better reprojection
  CHECK(with_previous.branch != alone.branch);
  LONGS_EQUAL(2, counters.close);
  LONGS_EQUAL(1, counters.decided_by_previous);

  // The same previous pose does not overrule a clear choice.
  c.vertex_sigma = spread / 100.0;
  PlanarPoseResult clear;
  CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, x, &T, c, clear));
  CHECK(!clear.close);
  CHECK(BranchDecision::kReprojection == clear.decision);
  CHECK(normal_angle(clear.T_camera_marker, W) < normal_angle(clear.T_camera_marker, T));
}

TEST(PlanarPose, CovarianceMatchesTheSpreadOfNoisySolutions) {
  const Eigen::Isometry3d T = marker_pose({0.1, 0.05, 1.2}, deg_to_rad(35.0), deg_to_rad(-10.0), deg_to_rad(5.0));
  PlanarPoseConfig c;
  c.vertex_sigma = 0.05 / 600.0;
  PlanarPoseResult nominal;
  CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, project_exact(kModel, T), nullptr, c, nominal));
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, c.vertex_sigma);
  constexpr int kSamples = 500;
  Eigen::Matrix<double, 6, 6> scatter = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < kSamples; ++i) {
    ImagePoints x = project_exact(kModel, T);
    for (auto& p : x) p += Eigen::Vector2d(noise(rng), noise(rng));
    PlanarPoseResult r;
    CHECK(PlanarPoseStatus::kOk == solve_planar_pose(kModel, x, nullptr, c, r));
    // xi of the solution relative to the truth: R = exp(ω)·R_true, t = t_true + v.
    const Eigen::AngleAxisd aa(r.T_camera_marker.linear() * T.linear().transpose());
    Eigen::Matrix<double, 6, 1> xi;
    xi << aa.angle() * aa.axis(), r.T_camera_marker.translation() - T.translation();
    scatter += xi * xi.transpose();
  }
  const Eigen::Matrix<double, 6, 6> empirical = scatter / kSamples;
  for (int i = 0; i < 6; ++i) {
    DOUBLES_EQUAL(1.0, std::sqrt(empirical(i, i) / nominal.covariance(i, i)), 0.15);
  }
}

TEST(PlanarPose, DegenerateInputGivesAStatusACountAndNoNaN) {
  const Eigen::Isometry3d T = marker_pose({0.0, 0.0, 2.0}, deg_to_rad(20.0), 0.0, 0.0);
  const ImagePoints good = project_exact(kModel, T);
  PlanarPoseCounters counters;
  auto expect = [&](PlanarPoseStatus want, const ModelPoints& m, const ImagePoints& x) {
    PlanarPoseResult r;
    r.rms = 7.0;
    CHECK(want == solve_planar_pose(m, x, nullptr, PlanarPoseConfig{}, r, &counters));
    CHECK(want == r.status);
    CHECK(result_is_finite(r));
    CHECK(r.T_camera_marker.isApprox(Eigen::Isometry3d::Identity()));
    CHECK(r.covariance.isZero());
  };
  ImagePoints x = good;
  x[1].x() = std::numeric_limits<double>::quiet_NaN();
  expect(PlanarPoseStatus::kNonFiniteInput, kModel, x);
  // All four on one line: edge-on.
  const ImagePoints line{Eigen::Vector2d(-0.1, 0.0), Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.1, 0.0),
                         Eigen::Vector2d(0.0, 0.0)};
  expect(PlanarPoseStatus::kEdgeOn, kModel, line);
  // Three consecutive vertices collinear (top pushed onto the left-right line).
  x = good;
  x[1] = 0.5 * (x[0] + x[2]);
  expect(PlanarPoseStatus::kVerticesCollinear, kModel, x);
  // Two vertices swapped: a self-intersecting quadrilateral.
  x = good;
  std::swap(x[1], x[2]);
  expect(PlanarPoseStatus::kVerticesOutOfOrder, kModel, x);
  // Reversed order: the marker's back.
  const ImagePoints reversed{good[0], good[3], good[2], good[1]};
  expect(PlanarPoseStatus::kVerticesOutOfOrder, kModel, reversed);
  // A model off the z = 0 plane, and a collinear model.
  ModelPoints m = kModel;
  m[1].z() = 0.05;
  expect(PlanarPoseStatus::kModelDegenerate, m, good);
  m = kModel;
  m[1] = Eigen::Vector3d(0.0, 0.0, 0.0);
  expect(PlanarPoseStatus::kModelDegenerate, m, good);
  // (A marker behind the camera images like its point reflection in front of
  // it, face towards the camera: that is a valid view, not a status.)
  LONGS_EQUAL(1, counters.by_status[static_cast<std::size_t>(PlanarPoseStatus::kNonFiniteInput)]);
  LONGS_EQUAL(1, counters.by_status[static_cast<std::size_t>(PlanarPoseStatus::kEdgeOn)]);
  LONGS_EQUAL(1, counters.by_status[static_cast<std::size_t>(PlanarPoseStatus::kVerticesCollinear)]);
  LONGS_EQUAL(2, counters.by_status[static_cast<std::size_t>(PlanarPoseStatus::kVerticesOutOfOrder)]);
  LONGS_EQUAL(2, counters.by_status[static_cast<std::size_t>(PlanarPoseStatus::kModelDegenerate)]);
  LONGS_EQUAL(0, counters.by_status[static_cast<std::size_t>(PlanarPoseStatus::kOk)]);
}

TEST(PlanarPose, RandomGarbageNeverGivesANaN) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  PlanarPoseCounters counters;
  for (int i = 0; i < 2000; ++i) {
    ImagePoints x;
    for (auto& p : x) p = Eigen::Vector2d(u(rng), u(rng)) * (i % 2 == 0 ? 1.0 : 1e-4);
    PlanarPoseResult r;
    const PlanarPoseStatus st = solve_planar_pose(kModel, x, nullptr, PlanarPoseConfig{}, r, &counters);
    CHECK(st == r.status);
    CHECK(result_is_finite(r));
  }
  std::uint32_t total = 0;
  for (const std::uint32_t n : counters.by_status) total += n;
  LONGS_EQUAL(2000, total);
}

TEST(PlanarPose, SolveDoesNotAllocate) {
  const Eigen::Isometry3d T = marker_pose({0.1, 0.0, 2.0}, deg_to_rad(30.0), deg_to_rad(5.0), 0.0);
  const ImagePoints x = project_exact(kModel, T);
  PlanarPoseResult r;
  PlanarPoseCounters counters;
  CountAllocations allocations;
  const PlanarPoseStatus st = solve_planar_pose(kModel, x, &T, PlanarPoseConfig{}, r, &counters);
  LONGS_EQUAL(0, allocations.stop().allocations);
  CHECK(PlanarPoseStatus::kOk == st);
}
