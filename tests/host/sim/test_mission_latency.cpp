// Frames that reach the host 60 ms after their exposure (a webcam's latency,
// MissionRunOptions::frame_age_ns): curve90 still meets its goals, and
// straight5m's map stays within 1.2x of the zero-latency run's, because the
// floor update is applied from the exposure's pose (loop/odometry_history.hpp).
// curve90's map with 60 ms frames is NOT within 1.2x yet (README: 0.179 m
// against 0.052 m); the test prints it. Label goal (release build).
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

#include "mission_test_support.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {

telemetry::MissionSummary run_aged(const char* name, std::int64_t frame_age_ns) {
  MissionRunOptions o;
  o.seed = 1;
  o.scenario_name = name;
  o.record_every_cycles = 10;
  o.frame_age_ns = frame_age_ns;
  const telemetry::MissionSummary s = run_mission(mission_test::bundled(name), mission_test::sim_config(), o).summary;
  std::printf(
      "\n%s frame age %.0f ms: completed %d, heading %.2f deg, final %.3f m, marker lost max %.2f s, map "
      "rho error max %.4f m, alpha %.3f deg, overruns %llu",
      name, static_cast<double>(frame_age_ns) * 1e-6, s.mission_completed ? 1 : 0, s.humanoid_final_heading_error_deg,
      s.humanoid_final_position_error_m, s.marker_lost_max_s, s.max_rho_error_m, s.max_alpha_error_deg,
      static_cast<unsigned long long>(s.loop.overruns));
  return s;
}

}  // namespace

TEST_GROUP(MissionLatency){};

TEST(MissionLatency, Curve90WithSixtyMillisecondOldFramesMeetsItsGoals) {
  const telemetry::MissionSummary old = run_aged("curve90", 60'000'000);
  CHECK_TRUE(old.mission_completed);
  CHECK(old.humanoid_final_heading_error_deg <= 5.0);
  CHECK(old.marker_lost_max_s <= 2.0);
  LONGS_EQUAL(0, old.loop.overruns);
}

TEST(MissionLatency, Straight5mMapWithSixtyMillisecondOldFramesIsWithinOnePointTwoOfFreshFrames) {
  const telemetry::MissionSummary fresh = run_aged("straight5m", 0);
  const telemetry::MissionSummary old = run_aged("straight5m", 60'000'000);
  CHECK_TRUE(fresh.mission_completed && old.mission_completed);
  CHECK(old.humanoid_max_lateral_deviation_m <= 0.10);
  CHECK(old.max_rho_error_m <= 1.2 * std::max(fresh.max_rho_error_m, 0.005));
}

TEST(MissionLatency, AFrameAgeBeyondTheFramePeriodIsRefused) {
  MissionRunOptions o;
  o.frame_age_ns = 500'000'000;  // longer than the 100 ms floor period
  CHECK_THROWS(std::invalid_argument, run_mission(mission_test::short_straight(0.2), mission_test::sim_config(), o));
}
