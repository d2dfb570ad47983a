// The humanoid's floor-pose filter (humanoid_filter.hpp): the IR command as
// the motion model, marker poses fused with their covariance, the Mahalanobis
// gate against wrong-branch poses.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <limits>
#include <random>

#include "allocation_counter.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/humanoid_filter.hpp"

using coopnav::deg_to_rad;
using coopnav::Pose2D;
using coopnav::wrap_angle;
using coopnav::ir::HumanoidCommand;
using namespace coopnav::navigation;
using coopnav::test::CountAllocations;

namespace {

constexpr double kDt = 0.02;              // the loop's period
constexpr int kCyclesPerMeasurement = 5;  // a marker pose every 0.1 s
const double kSigmaXY = 0.02, kSigmaYaw = deg_to_rad(2.0);

Eigen::Matrix3d measurement_covariance() {
  return Eigen::Vector3d(kSigmaXY * kSigmaXY, kSigmaXY * kSigmaXY, kSigmaYaw * kSigmaYaw).asDiagonal();
}

// The true humanoid, walking or turning at slightly different rates than the gait says.
struct Truth {
  Pose2D p{1.0, 0.5, deg_to_rad(30.0)};
  void step(HumanoidCommand c, double dt) {
    if (c == HumanoidCommand::kWalkForward) {
      p.x_m += 0.075 * std::cos(p.yaw_rad) * dt;
      p.y_m += 0.075 * std::sin(p.yaw_rad) * dt;
    } else if (c == HumanoidCommand::kTurnLeft) {
      p.yaw_rad = wrap_angle(p.yaw_rad + 0.33 * dt);
    }
  }
};

Pose2D noisy(const Pose2D& p, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return {p.x_m + kSigmaXY * n(rng), p.y_m + kSigmaXY * n(rng), wrap_angle(p.yaw_rad + kSigmaYaw * n(rng))};
}

// Runs `seconds` of `command`, measuring every kCyclesPerMeasurement cycles.
void run_for(HumanoidPoseFilter& f, Truth& truth, HumanoidCommand command, double seconds, std::mt19937& rng) {
  const int cycles = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < cycles; ++i) {
    truth.step(command, kDt);
    f.predict(command, kDt);
    if (i % kCyclesPerMeasurement == 0) f.update(noisy(truth.p, rng), measurement_covariance());
  }
}

}  // namespace

TEST_GROUP(HumanoidFilter){};

TEST(HumanoidFilter, FirstMeasurementInitialisesAndPredictionWaitsForIt) {
  HumanoidPoseFilter f;
  f.predict(HumanoidCommand::kWalkForward, kDt);
  CHECK(!f.initialised());
  CHECK(FilterUpdate::kInitialised == f.update(Pose2D{1.0, 2.0, 0.5}, measurement_covariance()));
  CHECK(f.initialised());
  DOUBLES_EQUAL(1.0, f.pose().x_m, 0.0);
  DOUBLES_EQUAL(0.0, f.speed_m_s(), 0.0);
  DOUBLES_EQUAL(kSigmaXY * kSigmaXY, f.covariance()(0, 0), 1e-15);
}

TEST(HumanoidFilter, WalkingEstimatesTheSpeedAndSmoothsThePose) {
  std::mt19937 rng(1);
  HumanoidPoseFilter f;
  Truth truth;
  f.update(noisy(truth.p, rng), measurement_covariance());
  run_for(f, truth, HumanoidCommand::kWalkForward, 10.0, rng);  // settle
  double sum_sq = 0.0;
  int n = 0;
  for (int k = 0; k < 200; ++k) {
    run_for(f, truth, HumanoidCommand::kWalkForward, 0.1, rng);
    sum_sq += std::pow(f.pose().x_m - truth.p.x_m, 2) + std::pow(f.pose().y_m - truth.p.y_m, 2);
    ++n;
  }
  const double rms = std::sqrt(sum_sq / n);
  CHECK(rms < 0.6 * kSigmaXY * std::sqrt(2.0));  // better than one measurement
  DOUBLES_EQUAL(0.075, f.speed_m_s(), 0.01);     // the true speed, not the gait's 0.08
  // A consistent filter rejects ~1 % of true measurements at the χ²(3) 99 % gate (300 here).
  CHECK(f.counters().rejected <= 6);
  CHECK(f.counters().accepted >= 294);
}

TEST(HumanoidFilter, TheCommandDrivesThePrediction) {
  HumanoidFilterConfig c;
  HumanoidPoseFilter f(c);
  f.update(Pose2D{0.0, 0.0, 0.0}, measurement_covariance());
  for (int i = 0; i < 100; ++i) f.predict(HumanoidCommand::kTurnLeft, kDt);  // 2 s
  DOUBLES_EQUAL(2.0 * c.gait.turn_rate_rad_s, f.pose().yaw_rad, 1e-9);
  DOUBLES_EQUAL(0.0, f.pose().x_m, 1e-12);
  for (int i = 0; i < 500; ++i) f.predict(HumanoidCommand::kWalkForward, kDt);  // 10 s: speed settles
  DOUBLES_EQUAL(c.gait.walk_speed_m_s, f.speed_m_s(), 1e-6);
  const double heading = f.pose().yaw_rad;
  const double x0 = f.pose().x_m, y0 = f.pose().y_m;
  for (int i = 0; i < 50; ++i) f.predict(HumanoidCommand::kWalkForward, kDt);  // 1 s at the gait's speed
  DOUBLES_EQUAL(c.gait.walk_speed_m_s * std::cos(heading), f.pose().x_m - x0, 1e-6);
  DOUBLES_EQUAL(c.gait.walk_speed_m_s * std::sin(heading), f.pose().y_m - y0, 1e-6);
  for (int i = 0; i < 100; ++i) f.predict(HumanoidCommand::kStop, kDt);
  DOUBLES_EQUAL(0.0, f.speed_m_s(), 1e-4);
  for (int i = 0; i < 500; ++i) f.predict(HumanoidCommand::kWalkBackward, kDt);
  DOUBLES_EQUAL(-c.gait.backward_speed_m_s, f.speed_m_s(), 1e-6);
  // Uncertainty grows without measurements.
  CHECK(f.covariance()(0, 0) > kSigmaXY * kSigmaXY);
}

TEST(HumanoidFilter, TheGateRejectsAWrongBranchPoseAndTakesTheAlternative) {
  std::mt19937 rng(2);
  HumanoidPoseFilter f;
  Truth truth;
  f.update(noisy(truth.p, rng), measurement_covariance());
  run_for(f, truth, HumanoidCommand::kWalkForward, 5.0, rng);
  const HumanoidPoseFilter::State before = f.state();
  // The marker's wrong planar minimum: the heading mirrored about the line of
  // sight (here 35° off), the position a few centimetres away, reported with
  // the same confident covariance.
  const Pose2D wrong{truth.p.x_m + 0.04, truth.p.y_m - 0.03, wrap_angle(truth.p.yaw_rad + deg_to_rad(35.0))};
  double d2 = 0.0;
  CHECK(FilterUpdate::kRejected == f.update(wrong, measurement_covariance(), nullptr, &d2));
  CHECK(d2 > HumanoidFilterConfig{}.gate_chi2);
  CHECK(f.state() == before);
  LONGS_EQUAL(1, f.counters().rejected);
  // With the other branch's pose offered, that one is fused.
  CHECK(FilterUpdate::kAcceptedAlternative == f.update(wrong, measurement_covariance(), &truth.p, &d2));
  CHECK(d2 <= HumanoidFilterConfig{}.gate_chi2);
  LONGS_EQUAL(1, f.counters().accepted_alternative);
}

TEST(HumanoidFilter, ConsecutiveRejectionsRestartTheFilter) {
  HumanoidFilterConfig c;
  c.reinit_after_rejections = 3;
  HumanoidPoseFilter f(c);
  f.update(Pose2D{0.0, 0.0, 0.0}, measurement_covariance());
  const Pose2D elsewhere{2.0, 1.0, 1.0};  // the humanoid was carried away while unseen
  for (int i = 0; i < 3; ++i) CHECK(FilterUpdate::kRejected == f.update(elsewhere, measurement_covariance()));
  CHECK(FilterUpdate::kInitialised == f.update(elsewhere, measurement_covariance()));
  DOUBLES_EQUAL(2.0, f.pose().x_m, 0.0);
  LONGS_EQUAL(2, f.counters().initialisations);
  CHECK(FilterUpdate::kAccepted == f.update(elsewhere, measurement_covariance()));
}

TEST(HumanoidFilter, BadMeasurementsAreIgnoredAndNeverPoisonTheState) {
  HumanoidPoseFilter f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(FilterUpdate::kBadMeasurement == f.update(Pose2D{nan, 0.0, 0.0}, measurement_covariance()));
  CHECK(!f.initialised());
  f.update(Pose2D{0.0, 0.0, 0.0}, measurement_covariance());
  Eigen::Matrix3d not_pd = measurement_covariance();
  not_pd(0, 1) = not_pd(1, 0) = 1.0;  // |correlation| > 1
  CHECK(FilterUpdate::kBadMeasurement == f.update(Pose2D{0.0, 0.0, 0.0}, not_pd));
  Eigen::Matrix3d with_nan = measurement_covariance();
  with_nan(2, 2) = nan;
  CHECK(FilterUpdate::kBadMeasurement == f.update(Pose2D{0.0, 0.0, 0.0}, with_nan));
  f.predict(HumanoidCommand::kWalkForward, nan);
  f.predict(HumanoidCommand::kWalkForward, -1.0);
  CHECK(f.state().allFinite());
  CHECK(f.covariance().allFinite());
  LONGS_EQUAL(3, f.counters().bad);
  // A zero covariance is floored, not a division by zero.
  CHECK(FilterUpdate::kAccepted == f.update(Pose2D{0.001, 0.0, 0.0}, Eigen::Matrix3d::Zero()));
  CHECK(f.state().allFinite());
}

TEST(HumanoidFilter, PredictAndUpdateDoNotAllocate) {
  HumanoidPoseFilter f;
  f.update(Pose2D{0.0, 0.0, 0.0}, measurement_covariance());
  const Pose2D alt{0.0, 0.0, 0.1};
  CountAllocations allocations;
  for (int i = 0; i < 100; ++i) {
    f.predict(HumanoidCommand::kWalkForward, kDt);
    f.update(Pose2D{0.001 * i, 0.0, 0.0}, measurement_covariance(), &alt);
  }
  LONGS_EQUAL(0, allocations.stop().allocations);
}

// gait.command_latency_s: a command acts that long after predict() first sees
// it (the step is split where it takes effect); a stop likewise.
TEST(HumanoidFilter, ACommandTakesEffectAfterTheLatency) {
  HumanoidFilterConfig c;
  c.gait.turn_rate_rad_s = 0.35;
  c.gait.command_latency_s = 0.15;
  HumanoidPoseFilter f(c);
  const Pose2D start{0.0, 0.0, 0.0};
  f.update(start, measurement_covariance());
  for (int i = 0; i < 7; ++i) f.predict(HumanoidCommand::kTurnLeft, kDt);  // 0.14 s: not yet
  DOUBLES_EQUAL(0.0, f.pose().yaw_rad, 1e-12);
  f.predict(HumanoidCommand::kTurnLeft, kDt);  // 0.16 s: turning for the last 0.01 s
  DOUBLES_EQUAL(0.35 * 0.01, f.pose().yaw_rad, 1e-9);
  for (int i = 0; i < 42; ++i) f.predict(HumanoidCommand::kTurnLeft, kDt);  // to 1.0 s
  DOUBLES_EQUAL(0.35 * (1.0 - 0.15), f.pose().yaw_rad, 1e-9);
  for (int i = 0; i < 10; ++i) f.predict(HumanoidCommand::kStop, kDt);  // the stop acts 0.15 s later
  DOUBLES_EQUAL(0.35 * (1.0 - 0.15 + 0.15), f.pose().yaw_rad, 1e-9);
}
