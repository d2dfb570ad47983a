// Kamata's P4P (Eq. 2.34–2.74) and the SVD re-orthonormalisation (Eq. 4.1–4.2).
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "coopnav/pose/kamata_p4p.hpp"
#include "p4p_test_views.hpp"

using coopnav::deg_to_rad;
using coopnav::pose::ImagePoints;
using coopnav::pose::ModelPoints;
using coopnav::pose::P4PStatus;
using coopnav::pose::solve_kamata_p4p;
using namespace coopnav::test;

namespace {

const ModelPoints kRhombus = rhombus_model(0.20, 0.16);

Eigen::Isometry3d marker_two_metres_ahead() { return marker_pose({0.1, -0.05, 2.0}, 0.3, -0.2, 0.1); }

P4PStatus solve(const ModelPoints& model, const ImagePoints& image) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  return solve_kamata_p4p(model, image, T);
}

}  // namespace

TEST_GROUP(KamataP4P){};

TEST(KamataP4P, RecoversTenThousandRandomPosesExactlyFromNoiseFreeViews) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> size_m(0.05, 0.4);
  double worst_rotation_rad = 0.0, worst_translation_m = 0.0;
  for (int i = 0; i < 10000; ++i) {
    const ModelPoints model = rhombus_model(size_m(rng), size_m(rng));
    const Eigen::Isometry3d T_true = random_marker_pose(rng);
    Eigen::Isometry3d T;
    const P4PStatus status = solve_kamata_p4p(model, project_exact(model, T_true), T);
    if (status != P4PStatus::kOk) FAIL(coopnav::pose::to_string(status));
    worst_rotation_rad = std::max(worst_rotation_rad, (T.linear() - T_true.linear()).cwiseAbs().maxCoeff());
    worst_translation_m = std::max(worst_translation_m, (T.translation() - T_true.translation()).norm());
  }
  DOUBLES_EQUAL(0.0, worst_rotation_rad, 1e-9);
  DOUBLES_EQUAL(0.0, worst_translation_m, 1e-9);
}

TEST(KamataP4P, AcceptsAGeneralConvexQuadrilateralNotOnlyARhombus) {
  const ModelPoints kite{Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(0.3, 0.05, 0.0),
                         Eigen::Vector3d(0.25, 0.2, 0.0), Eigen::Vector3d(0.02, 0.15, 0.0)};
  const Eigen::Isometry3d T_true = marker_pose({-0.2, 0.1, 1.2}, -0.5, 0.4, 2.0);
  Eigen::Isometry3d T;
  CHECK(P4PStatus::kOk == solve_kamata_p4p(kite, project_exact(kite, T_true), T));
  CHECK(T.isApprox(T_true, 1e-10));
}

TEST(KamataP4P, ModelOffTheMarkerPlaneOriginStillSolves) {
  // A marker plane that is not z = 0 of its frame: ATR (Eq. 2.35–2.51) moves it to standard position.
  Eigen::Isometry3d T_frame_plane = Eigen::Isometry3d::Identity();
  T_frame_plane.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T_frame_plane.translation() = Eigen::Vector3d(0.3, -0.1, 0.2);
  ModelPoints model;
  for (std::size_t i = 0; i < model.size(); ++i) model[i] = T_frame_plane * kRhombus[i];
  const Eigen::Isometry3d T_true = marker_pose({0.0, 0.0, 1.5}, 0.2, 0.1, 0.0) * T_frame_plane.inverse();
  Eigen::Isometry3d T;
  CHECK(P4PStatus::kOk == solve_kamata_p4p(model, project_exact(model, T_true), T));
  CHECK(T.isApprox(T_true, 1e-10));
}

TEST(KamataP4P, ThreeCollinearModelPointsAreRejected) {
  ModelPoints model = kRhombus;
  model[3] = 0.5 * (model[0] + model[2]);  // bottom vertex moved onto the left-right diagonal
  CHECK(P4PStatus::kModelCollinear == solve(model, project_exact(kRhombus, marker_two_metres_ahead())));
}

TEST(KamataP4P, CoincidentModelPointsAreRejected) {
  ModelPoints model = kRhombus;
  model[1] = model[0];
  CHECK(P4PStatus::kModelCollinear == solve(model, project_exact(kRhombus, marker_two_metres_ahead())));
}

TEST(KamataP4P, NonCoplanarModelIsRejected) {
  ModelPoints model = kRhombus;
  model[3].z() = 0.02;
  CHECK(P4PStatus::kModelNotPlanar == solve(model, project_exact(kRhombus, marker_two_metres_ahead())));
}

TEST(KamataP4P, MarkerSeenEdgeOnIsRejected) {
  // The camera lies in the marker's plane: all four images fall on one line.
  Eigen::Isometry3d T_camera_marker = Eigen::Isometry3d::Identity();
  T_camera_marker.linear() << 0, 0, 1, 0, -1, 0, 1, 0, 0;
  T_camera_marker.translation() = Eigen::Vector3d(0.0, 0.0, 2.0);
  CHECK(P4PStatus::kMarkerEdgeOn == solve(kRhombus, project_exact(kRhombus, T_camera_marker)));
}

TEST(KamataP4P, SameImageForP0AndP1MakesB9ZeroAndIsRejected) {
  ImagePoints image = project_exact(kRhombus, marker_two_metres_ahead());
  image[1] = image[0];
  CHECK(P4PStatus::kDegenerateB9 == solve(kRhombus, image));
}

TEST(KamataP4P, ModelPointBehindTheCameraIsRejected) {
  // A tall, narrow rhombus; the camera just above its face, between the bottom
  // vertex and the centre, looking towards the top vertex: the bottom vertex
  // (P3) is behind it, the other three in front within a narrow cone.
  const ModelPoints tall = rhombus_model(0.04, 0.30);
  Eigen::Isometry3d T_marker_camera = Eigen::Isometry3d::Identity();
  const Eigen::Vector3d z_c = Eigen::Vector3d(0.0, 1.0, -0.1).normalized();
  const Eigen::Vector3d x_c = Eigen::Vector3d::UnitX();
  T_marker_camera.linear().col(0) = x_c;
  T_marker_camera.linear().col(1) = z_c.cross(x_c);
  T_marker_camera.linear().col(2) = z_c;
  T_marker_camera.translation() = Eigen::Vector3d(0.0, -0.10, 0.01);
  const Eigen::Isometry3d T_camera_marker = T_marker_camera.inverse();
  CHECK((T_camera_marker * tall[3]).z() < 0.0);
  for (std::size_t i = 0; i < 3; ++i) CHECK((T_camera_marker * tall[i]).z() > 0.0);
  CHECK(P4PStatus::kPointBehindCamera == solve(tall, project_exact(tall, T_camera_marker)));
}

TEST(KamataP4P, ImageRaysMoreThanNinetyDegreesApartAreRejected) {
  // Left and right vertices 60 degrees either side of the optical axis.
  const ImagePoints image{Eigen::Vector2d(-1.8, 0.0), Eigen::Vector2d(0.0, -0.1), Eigen::Vector2d(1.8, 0.0),
                          Eigen::Vector2d(0.0, 0.1)};
  CHECK(P4PStatus::kFieldOfViewTooWide == solve(kRhombus, image));
}

TEST(KamataP4P, NonFiniteImageCoordinateIsRejected) {
  ImagePoints image = project_exact(kRhombus, marker_two_metres_ahead());
  image[2].x() = std::numeric_limits<double>::quiet_NaN();
  CHECK(P4PStatus::kNonFiniteInput == solve(kRhombus, image));
}

TEST(KamataP4P, FailedSolveLeavesTheOutputPoseUntouched) {
  ImagePoints image = project_exact(kRhombus, marker_two_metres_ahead());
  image[1] = image[0];
  Eigen::Isometry3d T = marker_pose({1.0, 2.0, 3.0}, 0.0, 0.0, 0.0);
  const Eigen::Isometry3d before = T;
  CHECK(P4PStatus::kOk != solve_kamata_p4p(kRhombus, image, T));
  CHECK(T.isApprox(before, 0.0));
}

TEST(KamataP4P, SolveDoesNotAllocate) {
  const ImagePoints image = project_exact(kRhombus, marker_two_metres_ahead());
  Eigen::Isometry3d T;
  CountAllocations allocations;
  const P4PStatus status = solve_kamata_p4p(kRhombus, image, T);
  LONGS_EQUAL(0, allocations.stop().allocations);
  CHECK(P4PStatus::kOk == status);
}

TEST_GROUP(Orthonormalize){};

TEST(Orthonormalize, PerturbedRotationBecomesTheNearestProperRotation) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9, Eigen::Vector3d(1, -1, 2).normalized()).toRotationMatrix();
  Eigen::Matrix3d noisy = R;
  noisy(0, 1) += 1e-3;
  noisy(2, 0) -= 2e-3;
  noisy.col(1) *= 1.01;
  const Eigen::Matrix3d Q = coopnav::pose::orthonormalize_rotation(noisy);
  CHECK((Q.transpose() * Q).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  DOUBLES_EQUAL(1.0, Q.determinant(), 1e-12);
  // Nearest in the Frobenius norm: no nearby rotation is closer.
  const double distance = (Q - noisy).norm();
  for (int axis = 0; axis < 3; ++axis) {
    for (const double step_rad : {-1e-4, 1e-4}) {
      const Eigen::Matrix3d other = Eigen::AngleAxisd(step_rad, Eigen::Vector3d::Unit(axis)).toRotationMatrix() * Q;
      CHECK(distance < (other - noisy).norm());
    }
  }
  DOUBLES_EQUAL(0.0, coopnav::test::rotation_error_rad(Q, R), 5e-3);
}

TEST(Orthonormalize, ExactRotationIsUnchanged) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-2.1, Eigen::Vector3d(0.3, 0.4, -0.5).normalized()).toRotationMatrix();
  CHECK(coopnav::pose::orthonormalize_rotation(R).isApprox(R, 1e-14));
}

TEST(Orthonormalize, ReflectionIsTurnedIntoAProperRotation) {
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(2, 2) = -1.0;
  DOUBLES_EQUAL(1.0, coopnav::pose::orthonormalize_rotation(reflection).determinant(), 1e-12);
}
