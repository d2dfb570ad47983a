// EKF-SLAM behaviour: prediction, association (§3.3.3 + gate), new landmarks,
// capacity, bad input, allocation-free steps and long-run covariance health.
#include <CppUTest/TestHarness.h>

#include <array>
#include <cmath>
#include <memory>
#include <random>

#include <Eigen/Cholesky>

#include "allocation_counter.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/estimation/ekf_slam.hpp"

using namespace coopnav;
using namespace coopnav::estimation;

static_assert(kMaxLandmarks >= 40, "the map must hold at least 40 landmarks (docs/slam.md)");

namespace {

const DiffDriveGeometry kGeometry{0.03, 0.03, 0.25};

EkfSlamConfig make_config() {
  EkfSlamConfig c;
  c.geometry = kGeometry;
  c.odometry_noise = {0.02, 0.02};
  // A start known to 0.1 mm and 0.006°: keeps Σ strictly positive definite from step 0.
  c.initial_pose_covariance = Eigen::Vector3d(1e-8, 1e-8, 1e-8).asDiagonal();
  return c;
}

Eigen::Matrix2d measurement_covariance() {
  return Eigen::Vector2d(0.005 * 0.005, deg_to_rad(0.5) * deg_to_rad(0.5)).asDiagonal();
}

// The measurement a perfect sensor returns for a world line seen from `pose`.
LineMeasurement perfect_measurement(const Pose2D& pose, const Line2D& world_line) {
  return {canonical(expected_measurement(pose, world_line, SensorBranch::kEq325)), measurement_covariance()};
}

WheelIncrement forward(double distance_m) {
  return {distance_m / kGeometry.wheel_radius_right_m, distance_m / kGeometry.wheel_radius_left_m};
}

WheelIncrement turn(double angle_rad) {
  const double arc_m = angle_rad * kGeometry.baseline_m / 2.0;
  return {arc_m / kGeometry.wheel_radius_right_m, -arc_m / kGeometry.wheel_radius_left_m};
}

std::unique_ptr<EkfSlam> make_filter(const EkfSlamConfig& config = make_config()) {
  return std::make_unique<EkfSlam>(config);
}

bool is_symmetric_positive_definite(const EkfSlam& f) {
  const Eigen::MatrixXd P = f.covariance();
  if (!P.isApprox(P.transpose(), 1e-12)) return false;
  Eigen::LLT<Eigen::MatrixXd> llt(P);
  return llt.info() == Eigen::Success;
}

}  // namespace

TEST_GROUP(EkfSlam){};

TEST(EkfSlam, StartsAtTheConfiguredPoseWithNoLandmarks) {
  auto f = make_filter();
  LONGS_EQUAL(0, f->landmark_count());
  LONGS_EQUAL(kFirstLandmarkOffset, f->state_dim());  // pose + odometry calibration
  DOUBLES_EQUAL(0.0, f->pose().x_m, 0.0);
  CHECK(f->pose_covariance().isApprox(make_config().initial_pose_covariance));
}

TEST(EkfSlam, PredictionMovesThePoseAndGrowsItsCovariance) {
  auto f = make_filter();
  CHECK(f->predict(forward(0.1)) == PredictStatus::kOk);
  DOUBLES_EQUAL(0.1, f->pose().x_m, 1e-12);
  CHECK(f->pose_covariance()(0, 0) > 0.0);
  LONGS_EQUAL(1, f->counters().predictions);
}

TEST(EkfSlam, RejectsNanAndInfOdometryAndCountsIt) {
  auto f = make_filter();
  f->predict(forward(0.1));
  const Pose2D before = f->pose();
  const Eigen::Matrix3d cov_before = f->pose_covariance();
  CHECK(f->predict({std::nan(""), 1.0}) == PredictStatus::kRejectedNonFinite);
  CHECK(f->predict({1.0, INFINITY}) == PredictStatus::kRejectedNonFinite);
  CHECK(f->predict({-INFINITY, std::nan("")}) == PredictStatus::kRejectedNonFinite);
  LONGS_EQUAL(3, f->counters().odometry_rejected);
  LONGS_EQUAL(1, f->counters().predictions);
  DOUBLES_EQUAL(before.x_m, f->pose().x_m, 0.0);
  CHECK(cov_before == f->pose_covariance());
  CHECK(f->predict(forward(0.1)) == PredictStatus::kOk);  // keeps running
}

TEST(EkfSlam, RejectsNonFiniteMeasurement) {
  auto f = make_filter();
  f->begin_frame();
  CHECK(f->process_line({{std::nan(""), 0.0}, measurement_covariance()}) == LineOutcome::kRejectedInvalid);
  CHECK(f->process_line({{0.5, 0.0}, Eigen::Matrix2d::Zero()}) == LineOutcome::kRejectedInvalid);
  LONGS_EQUAL(2, f->counters().invalid_measurements);
  LONGS_EQUAL(0, f->landmark_count());
}

TEST(EkfSlam, NewLandmarkGetsTheInverseModelAndItsJacobianCovariance) {
  auto f = make_filter();
  for (int i = 0; i < 5; ++i) f->predict(turn(0.1));
  for (int i = 0; i < 5; ++i) f->predict(forward(0.05));
  const Pose2D pose = f->pose();
  const Eigen::Matrix3d srr = f->pose_covariance();
  const LineMeasurement z{{0.4, deg_to_rad(20.0)}, measurement_covariance()};
  f->begin_frame();
  CHECK(f->process_line(z) == LineOutcome::kNewLandmark);
  LONGS_EQUAL(1, f->landmark_count());
  const Line2D expected = landmark_from_measurement(pose, z.line);
  DOUBLES_EQUAL(expected.rho_m, f->landmark(0).rho_m, 1e-15);
  DOUBLES_EQUAL(expected.alpha_rad, f->landmark(0).alpha_rad, 1e-15);
  const InverseJacobian J = jacobian_inverse(pose, z.line);
  const Eigen::Matrix2d expected_cov =
      J.pose * srr * J.pose.transpose() + J.measurement * z.covariance * J.measurement.transpose();
  CHECK(f->landmark_covariance(0).isApprox(expected_cov, 1e-12));
  const Eigen::Matrix<double, 3, 2> expected_cross = srr * J.pose.transpose();
  const Eigen::Matrix<double, 3, 2> cross = f->covariance().block(0, kFirstLandmarkOffset, 3, 2);
  CHECK(cross.isApprox(expected_cross, 1e-12));
  CHECK(is_symmetric_positive_definite(*f));
}

TEST(EkfSlam, ReobservationUpdatesTheLandmarkAndShrinksItsCovariance) {
  auto f = make_filter();
  const Line2D world{0.6, deg_to_rad(90.0)};
  f->predict(forward(0.05));
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement({0.05, 0.0, 0.0}, world)) == LineOutcome::kNewLandmark);
  const double var_before = f->landmark_covariance(0)(0, 0);
  f->predict(forward(0.05));
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement({0.10, 0.0, 0.0}, world)) == LineOutcome::kUpdated);
  CHECK(f->landmark_covariance(0)(0, 0) < var_before);
  LONGS_EQUAL(1, f->landmark_count());
  LONGS_EQUAL(1, f->counters().updates);
  // The update's NIS is counted (a perfect measurement: small, inside the gate).
  CHECK(f->counters().nis_sum >= 0.0);
  CHECK(f->counters().nis_sum < kChi2Gate2Dof99);
  // A measurement 2 σ off in ρ adds about 4 / (1 + prior share) to the NIS sum.
  const double before = f->counters().nis_sum;
  f->predict(forward(0.0));
  f->begin_frame();
  LineMeasurement z = perfect_measurement({0.10, 0.0, 0.0}, world);
  z.line.rho_m += 2.0 * 0.005;
  CHECK(f->process_line(z) == LineOutcome::kUpdated);
  CHECK(f->counters().nis_sum - before > 1.5);
}

TEST(EkfSlam, AssociationPicksTheMatchingLineOfAGrid) {
  auto f = make_filter();
  const std::array<Line2D, 6> grid{
      {{1.0, 0.0}, {2.0, 0.0}, {3.0, 0.0}, {1.0, kPi / 2}, {2.0, kPi / 2}, {3.0, kPi / 2}}};
  f->begin_frame();
  for (const Line2D& l : grid) CHECK(f->process_line(perfect_measurement({0, 0, 0}, l)) == LineOutcome::kNewLandmark);
  for (int i = 0; i < 6; ++i) {
    const Association a = f->associate(perfect_measurement({0, 0, 0}, grid[static_cast<std::size_t>(i)]));
    LONGS_EQUAL(i, a.landmark);
    CHECK(a.mahalanobis_sq < 1e-9);
  }
}

TEST(EkfSlam, AssociationHandlesTheSignEquivalenceOfLinesThroughTheOrigin) {
  // A line 2 cm from the filter origin: (ρ, α) and (−ρ, α + π) are the same line.
  auto f = make_filter();
  const Line2D world{0.02, deg_to_rad(10.0)};
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement({0, 0, 0}, world)) == LineOutcome::kNewLandmark);
  // 10 cm forward the robot is on the other side: the canonical measurement has
  // its normal flipped (α + π) and the filter must still find the landmark.
  f->predict(forward(0.1));
  const LineMeasurement z = perfect_measurement({0.1, 0.0, 0.0}, world);
  DOUBLES_EQUAL(deg_to_rad(-170.0), z.line.alpha_rad, 1e-9);
  const Association a = f->associate(z);
  LONGS_EQUAL(0, a.landmark);
  CHECK(a.mahalanobis_sq < 1e-6);
}

TEST(EkfSlam, LineNearALandmarkButOutsideTheGateIsRejectedNotAdded) {
  auto f = make_filter();
  f->begin_frame();
  f->process_line(perfect_measurement({0, 0, 0}, {1.0, 0.0}));
  // 10 cm off in ρ: inside the §3.3.3 window (25 cm) but ~20 σ away.
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement({0, 0, 0}, {1.1, 0.0})) == LineOutcome::kRejectedAmbiguous);
  LONGS_EQUAL(1, f->landmark_count());
  LONGS_EQUAL(1, f->counters().ambiguous_rejected);
}

TEST(EkfSlam, SecondLineOfAFrameOnTheSameLandmarkIsRejected) {
  auto f = make_filter();
  const Line2D world{1.0, 0.0};
  f->begin_frame();
  f->process_line(perfect_measurement({0, 0, 0}, world));
  f->predict(forward(0.01));
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement(f->pose(), world)) == LineOutcome::kUpdated);
  CHECK(f->process_line(perfect_measurement(f->pose(), world)) == LineOutcome::kRejectedDuplicate);
  LONGS_EQUAL(1, f->counters().duplicates_rejected);
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement(f->pose(), world)) == LineOutcome::kUpdated);
}

TEST(EkfSlam, FullStateRejectsNewLinesCountsThemAndKeepsRunning) {
  auto f = make_filter();
  f->begin_frame();
  // kMaxLandmarks distinct lines: two families, 0.5 m apart (outside the 0.25 m window).
  for (int i = 0; i < kMaxLandmarks; ++i) {
    const Line2D l{0.5 * (i / 2 + 1), (i % 2) * kPi / 2};
    CHECK(f->process_line(perfect_measurement({0, 0, 0}, l)) == LineOutcome::kNewLandmark);
  }
  LONGS_EQUAL(kMaxLandmarks, f->landmark_count());
  LONGS_EQUAL(kMaxStateDim, f->state_dim());
  CHECK(f->process_line(perfect_measurement({0, 0, 0}, {0.7, kPi / 4})) == LineOutcome::kRejectedStateFull);
  CHECK(f->process_line(perfect_measurement({0, 0, 0}, {0.9, -kPi / 4})) == LineOutcome::kRejectedStateFull);
  LONGS_EQUAL(2, f->counters().landmarks_rejected);
  LONGS_EQUAL(kMaxLandmarks, f->landmark_count());
  // Still predicting and updating existing landmarks.
  CHECK(f->predict(forward(0.02)) == PredictStatus::kOk);
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement(f->pose(), {0.5, 0.0})) == LineOutcome::kUpdated);
  CHECK(is_symmetric_positive_definite(*f));
}

// Every heap call of the thread is counted (the counting hook works in every
// build); where the build has Eigen's runtime check, any Eigen allocation also
// aborts the test at the line that made it.
TEST(EkfSlam, PredictAndLineUpdatesDoNotAllocateWith40Landmarks) {
  CHECK_TRUE(coopnav::test::allocation_counting_available());
  auto f = make_filter();
  f->begin_frame();
  for (int i = 0; i < 40; ++i) f->process_line(perfect_measurement({0, 0, 0}, {0.5 * (i / 2 + 1), (i % 2) * kPi / 2}));
  LONGS_EQUAL(40, f->landmark_count());
  const LineMeasurement seen = perfect_measurement({0.02, 0, 0}, {1.0, 0.0});
  const LineMeasurement fresh = perfect_measurement({0.02, 0, 0}, {0.8, kPi / 4});
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(false);
#endif
  coopnav::test::start_counting_allocations();
  const PredictStatus p = f->predict(forward(0.02));
  f->begin_frame();
  const LineOutcome u = f->process_line(seen);
  const LineOutcome n = f->process_line(fresh);
  const coopnav::test::AllocationCounts c = coopnav::test::stop_counting_allocations();
#ifdef EIGEN_RUNTIME_NO_MALLOC
  Eigen::internal::set_is_malloc_allowed(true);
#endif
  CHECK(p == PredictStatus::kOk);
  CHECK(u == LineOutcome::kUpdated);
  CHECK(n == LineOutcome::kNewLandmark);
  LONGS_EQUAL(0, c.allocations);
  LONGS_EQUAL(0, c.frees);
}

TEST(EkfSlam, CovarianceStaysSymmetricPositiveDefiniteOver100000Steps) {
  // A robot drives the 2 m square (0, 0)-(2, 2) over a grid of lines x, y = 0, 1, 2 for
  // 100,000 odometry steps with noisy wheels; every 5th step is a camera frame
  // (odometry runs faster than the camera) observing lines within 0.3 m.
  auto f = make_filter();
  std::mt19937 rng(7);
  std::normal_distribution<double> wheel_noise(0.0, 1.0);
  std::normal_distribution<double> rho_noise(0.0, 0.005), alpha_noise(0.0, deg_to_rad(0.5));
  const std::array<Line2D, 6> grid{
      {{0.0, 0.0}, {1.0, 0.0}, {2.0, 0.0}, {0.0, kPi / 2}, {1.0, kPi / 2}, {2.0, kPi / 2}}};
  Pose2D truth{0.0, 0.0, 0.0};
  int checks_failed = 0, checks = 0;
  constexpr int kSteps = 100000;
  constexpr int kStepsPerSide = 100;  // 2 cm per step, then a 90° turn in 15 steps
  for (int step = 0; step < kSteps; ++step) {
    const int phase = step % (kStepsPerSide + 15);
    const WheelIncrement commanded = phase < kStepsPerSide ? forward(0.02) : turn(kPi / 2 / 15);
    const WheelIncrement actual{commanded.right_rad * (1.0 + 0.01 * wheel_noise(rng)),
                                commanded.left_rad * (1.0 + 0.01 * wheel_noise(rng))};
    truth = predict_pose(truth, kGeometry, actual);
    f->predict(commanded);
    if (step % 5 != 0) continue;
    f->begin_frame();
    for (const Line2D& l : grid) {
      const LineMeasurement exact = perfect_measurement(truth, l);
      if (std::abs(exact.line.rho_m) > 0.3) continue;
      f->process_line({{exact.line.rho_m + rho_noise(rng), exact.line.alpha_rad + alpha_noise(rng)}, exact.covariance});
    }
    if (step % 50 == 0) {
      ++checks;
      if (!is_symmetric_positive_definite(*f)) ++checks_failed;
    }
  }
  LONGS_EQUAL(0, checks_failed);
  CHECK(checks >= 2000);
  LONGS_EQUAL(6, f->landmark_count());
  CHECK(f->counters().updates > 5000);
  // And it still tracks the truth (the loop closes on the same six lines).
  DOUBLES_EQUAL(truth.x_m, f->pose().x_m, 0.05);
  DOUBLES_EQUAL(truth.y_m, f->pose().y_m, 0.05);
  DOUBLES_EQUAL(0.0, wrap_angle(truth.yaw_rad - f->pose().yaw_rad), deg_to_rad(2.0));
}

TEST(EkfSlam, AnUnconstrainedNewLineIsRejectedAndCountedUntilAPreciseViewArrives) {
  EkfSlamConfig c = make_config();
  c.init_max_sigma_rho_m = 0.01;
  c.init_max_sigma_alpha_rad = deg_to_rad(1.0);
  auto f = make_filter(c);
  const Line2D world{0.6, deg_to_rad(90.0)};
  LineMeasurement weak = perfect_measurement({0.0, 0.0, 0.0}, world);
  weak.covariance = Eigen::Vector2d(0.02 * 0.02, deg_to_rad(3.0) * deg_to_rad(3.0)).asDiagonal();
  f->begin_frame();
  CHECK(f->process_line(weak) == LineOutcome::kRejectedUnconstrained);
  LONGS_EQUAL(0, f->landmark_count());
  LONGS_EQUAL(1, f->counters().unconstrained_rejected);
  f->begin_frame();
  CHECK(f->process_line(perfect_measurement({0.0, 0.0, 0.0}, world)) == LineOutcome::kNewLandmark);
  LONGS_EQUAL(1, f->landmark_count());
}

TEST(EkfSlam, TurnNoiseGrowsTheHeadingVarianceOnTurnsOnly) {
  EkfSlamConfig c = make_config();
  auto plain = make_filter(c);
  c.rotation_noise_fraction = 0.02;
  auto noisy = make_filter(c);
  plain->predict(forward(0.1));
  noisy->predict(forward(0.1));
  DOUBLES_EQUAL(plain->pose_covariance()(2, 2), noisy->pose_covariance()(2, 2), 1e-18);
  plain->predict(turn(deg_to_rad(30.0)));
  noisy->predict(turn(deg_to_rad(30.0)));
  const double extra = noisy->pose_covariance()(2, 2) - plain->pose_covariance()(2, 2);
  DOUBLES_EQUAL(std::pow(0.02 * deg_to_rad(30.0), 2), extra, 1e-9);
}

TEST(EkfSlam, ALineWithOneLandmarkInItsWindowIsFusedWithinTheLooserGateOnly) {
  EkfSlamConfig c = make_config();
  CHECK(c.unique_candidate_gate > c.mahalanobis_gate);
  const auto z_off = [](double sigmas) {
    LineMeasurement z = perfect_measurement({0, 0, 0}, {1.0, 0.0});
    z.line.rho_m += sigmas * 0.005;
    return z;
  };
  {
    auto f = make_filter(c);
    f->begin_frame();
    f->process_line(perfect_measurement({0, 0, 0}, {1.0, 0.0}));
    // ~3.5 σ of S (σ² = Q + the landmark's ≈ 2 Q): d² ≈ 12, outside 9.21, inside 30.
    f->begin_frame();
    CHECK(f->process_line(z_off(3.5 * std::sqrt(2.0))) == LineOutcome::kUpdated);
    LONGS_EQUAL(1, f->counters().unique_updates);
    LONGS_EQUAL(0, f->counters().ambiguous_rejected);
  }
  {
    c.unique_candidate_gate = c.mahalanobis_gate;  // off: the same line is rejected
    auto f = make_filter(c);
    f->begin_frame();
    f->process_line(perfect_measurement({0, 0, 0}, {1.0, 0.0}));
    f->begin_frame();
    CHECK(f->process_line(z_off(3.5 * std::sqrt(2.0))) == LineOutcome::kRejectedAmbiguous);
  }
  {
    // Two landmarks 0.3 m apart, a coarse line half-way (σρ 4 cm: d² ≈ 14 to
    // each, inside 30): both are in its window, an ambiguity of identity, rejected.
    auto f = make_filter(make_config());
    f->begin_frame();
    f->process_line(perfect_measurement({0, 0, 0}, {1.0, 0.0}));
    f->process_line(perfect_measurement({0, 0, 0}, {1.3, 0.0}));
    LONGS_EQUAL(2, f->landmark_count());
    f->begin_frame();
    LineMeasurement z = perfect_measurement({0, 0, 0}, {1.15, 0.0});
    z.covariance(0, 0) = 0.04 * 0.04;
    CHECK(f->process_line(z) == LineOutcome::kRejectedAmbiguous);
    LONGS_EQUAL(0, f->counters().unique_updates);
  }
}
