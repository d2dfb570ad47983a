// The loop's humanoid pose path (HumanoidTracker: two-branch marker pose →
// floor pose with covariance → gated filter): a marker pose is taken and
// filtered; degenerate vertices (collinear, edge-on, out of order, NaN) give
// no pose, are counted by status, never put a NaN in the pose, and leave the
// filter coasting on the motion model with a growing covariance, until the
// marker counts as lost after the configured time; a wrong-branch pose is
// gated out; no allocation.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <limits>

#include "allocation_counter.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/loop/humanoid_tracker.hpp"
#include "humanoid_test_rig.hpp"

using namespace coopnav;
using namespace coopnav::loop;

namespace {

constexpr std::int64_t kLostAfterNs = 500'000'000;
constexpr std::int64_t kPeriodNs = 20'000'000;
constexpr double kDt = 0.02;
const Pose2D kRobot{0.0, 0.0, 0.0};
const Eigen::Matrix3d kRobotCov = Eigen::Vector3d(1e-6, 1e-6, 1e-6).asDiagonal();

using Vertices = std::array<Eigen::Vector2d, 4>;

Vertices vertices_for(const pose::HumanoidPoseSetup& s, const Pose2D& humanoid) {
  Vertices px;
  CHECK(test::vertices_of(s, test::T_world_camera_of(s, kRobot, 0.0, 0.0), humanoid, px));
  return px;
}

bool finite(const Pose2D& p) { return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.yaw_rad); }

struct Rig {
  pose::HumanoidPoseSetup setup = test::vga_setup();
  HumanoidTracker tracker{setup, navigation::HumanoidFilterConfig{}, kLostAfterNs};
  std::int64_t t_ns = 0;
  // One cycle: predict under `command`, then (optionally) one marker's vertices.
  MarkerObservation cycle(ir::HumanoidCommand command, const Vertices* px) {
    t_ns += kPeriodNs;
    tracker.predict(command, kDt);
    if (px == nullptr) return MarkerObservation::kNoPose;
    return tracker.observe(*px, kRobot, kRobotCov, 0.0, 0.0, t_ns);
  }
  std::uint32_t by_status(pose::PlanarPoseStatus s) const {
    return tracker.marker_pose().by_status[static_cast<std::size_t>(s)];
  }
};

// The degenerate vertex sets, each with the status the solver gives it.
struct Degenerate {
  const char* name;
  Vertices px;
  pose::PlanarPoseStatus status;
};

std::array<Degenerate, 4> degenerate_sets(const Vertices& good) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Vertices collinear = good;  // top vertex on the line left–right
  collinear[1] = 0.5 * (good[0] + good[2]);
  Vertices edge_on = good;  // all four on one line: no area
  for (std::size_t i = 0; i < 4; ++i) edge_on[i] = Eigen::Vector2d(good[0].x() + 10.0 * double(i), good[0].y());
  Vertices out_of_order = {good[0], good[2], good[1], good[3]};  // self-intersecting
  Vertices not_finite = good;
  not_finite[3].x() = nan;
  return {{{"collinear", collinear, pose::PlanarPoseStatus::kVerticesCollinear},
           {"edge-on", edge_on, pose::PlanarPoseStatus::kEdgeOn},
           {"out of order", out_of_order, pose::PlanarPoseStatus::kVerticesOutOfOrder},
           {"non-finite", not_finite, pose::PlanarPoseStatus::kNonFiniteInput}}};
}

}  // namespace

TEST_GROUP(HumanoidTracker){};

TEST(HumanoidTracker, AMarkerPoseIsTakenAndTheHumanoidTracked) {
  Rig r;
  CHECK_FALSE(r.tracker.known());
  const Pose2D truth{1.5, 0.1, deg_to_rad(20.0)};
  const Vertices px = vertices_for(r.setup, truth);
  CHECK(MarkerObservation::kTaken == r.cycle(ir::HumanoidCommand::kStop, &px));
  CHECK(r.tracker.known());
  CHECK(r.tracker.tracking(r.t_ns));
  DOUBLES_EQUAL(truth.x_m, r.tracker.pose().x_m, 1e-6);
  DOUBLES_EQUAL(truth.y_m, r.tracker.pose().y_m, 1e-6);
  DOUBLES_EQUAL(0.0, wrap_angle(truth.yaw_rad - r.tracker.pose().yaw_rad), 1e-6);
  DOUBLES_EQUAL(truth.x_m, r.tracker.raw().x_m, 1e-6);
  LONGS_EQUAL(1, r.tracker.counters().poses);
  LONGS_EQUAL(1, r.by_status(pose::PlanarPoseStatus::kOk));
}

TEST(HumanoidTracker, DegenerateVerticesGiveNoPoseAreCountedAndTheFilterCoastsUntilLost) {
  Rig r;
  const Pose2D truth{1.5, 0.0, deg_to_rad(25.0)};
  const Vertices good = vertices_for(r.setup, truth);
  CHECK(MarkerObservation::kTaken == r.cycle(ir::HumanoidCommand::kWalkForward, &good));
  const std::int64_t seen = r.tracker.seen_ns();
  const std::array<Degenerate, 4> sets = degenerate_sets(good);
  double trace = r.tracker.filter().covariance().topLeftCorner<3, 3>().trace();
  Pose2D previous = r.tracker.pose();
  int cycles = 0;
  // Walking, degenerate vertices every cycle: no pose, the pose moves with the
  // gait (walk_speed along its heading), the pose covariance grows.
  while (r.tracker.tracking(r.t_ns + kPeriodNs)) {
    const Degenerate& d = sets[static_cast<std::size_t>(cycles) % sets.size()];
    CHECK_TEXT(MarkerObservation::kNoPose == r.cycle(ir::HumanoidCommand::kWalkForward, &d.px), d.name);
    ++cycles;
    const Pose2D p = r.tracker.pose();
    CHECK_TEXT(finite(p) && finite(r.tracker.raw()), d.name);
    CHECK(r.tracker.filter().covariance().allFinite());
    const double advance =
        (p.x_m - previous.x_m) * std::cos(previous.yaw_rad) + (p.y_m - previous.y_m) * std::sin(previous.yaw_rad);
    if (cycles > 1) CHECK_TEXT(advance > 0.0, d.name);  // walking on the motion model (from rest: v lags)
    const double tr = r.tracker.filter().covariance().topLeftCorner<3, 3>().trace();
    CHECK_TEXT(tr > trace, d.name);
    trace = tr;
    previous = p;
  }
  for (const Degenerate& d : sets) {
    CHECK_TEXT(r.by_status(d.status) > 0, d.name);
  }
  LONGS_EQUAL(cycles, r.tracker.counters().pose_failures);
  LONGS_EQUAL(1, r.tracker.counters().poses);
  // Lost after the configured time (ir.tracking_lost_stop), counted from the last pose.
  CHECK(r.tracker.known());
  CHECK_FALSE(r.tracker.tracking(r.t_ns + kPeriodNs));
  CHECK(r.t_ns + kPeriodNs - seen > kLostAfterNs);
  CHECK(r.t_ns - seen <= kLostAfterNs);
  // The humanoid walked about speed × time in the model.
  const double walked = std::hypot(r.tracker.pose().x_m - truth.x_m, r.tracker.pose().y_m - truth.y_m);
  CHECK(walked > 0.5 * 0.08 * cycles * kDt);
  CHECK(walked < 1.5 * 0.08 * cycles * kDt);
}

TEST(HumanoidTracker, AWrongBranchPoseIsGatedAndTheOtherMinimumTaken) {
  Rig r;
  const Pose2D truth{1.5, 0.0, deg_to_rad(30.0)};
  const Vertices px = vertices_for(r.setup, truth);
  for (int i = 0; i < 20; ++i) CHECK(MarkerObservation::kTaken == r.cycle(ir::HumanoidCommand::kStop, &px));
  // The same view with the humanoid turned the other way (−30°, the mirrored
  // branch's heading) is a different image; what the gate sees is a pose far
  // from the filter's: a humanoid 0.6 m away is rejected.
  const Vertices far = vertices_for(r.setup, Pose2D{2.1, 0.3, deg_to_rad(-30.0)});
  CHECK(MarkerObservation::kRejected == r.cycle(ir::HumanoidCommand::kStop, &far));
  LONGS_EQUAL(1, r.tracker.counters().pose_rejected);
  DOUBLES_EQUAL(truth.x_m, r.tracker.pose().x_m, 1e-3);
  DOUBLES_EQUAL(2.1, r.tracker.raw().x_m, 1e-3);  // the raw pose is the marker's, for telemetry
}

TEST(HumanoidTracker, NeitherPathAllocates) {
  Rig r;
  const Vertices good = vertices_for(r.setup, Pose2D{1.5, 0.0, deg_to_rad(10.0)});
  const std::array<Degenerate, 4> sets = degenerate_sets(good);
  r.cycle(ir::HumanoidCommand::kStop, &good);  // warm-up
  test::CountAllocations count;
  for (int i = 0; i < 50; ++i) {
    r.cycle(ir::HumanoidCommand::kTurnLeft, &good);
    r.cycle(ir::HumanoidCommand::kWalkForward, &sets[static_cast<std::size_t>(i) % sets.size()].px);
  }
  LONGS_EQUAL(0, count.stop().total());
}
