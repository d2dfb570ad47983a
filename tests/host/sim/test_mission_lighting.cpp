// straight5m under uneven light (straight5m-gradient: the light falling by
// 12 % per metre along the path; straight5m-shadow: 45 % beyond x = 2.5 m),
// the floor camera on the local threshold (camera_floor.local_threshold):
// the mission's goals, and the whole floor mapped, as many landmarks as on
// the evenly lit straight5m; the same floors on straight5m's global
// threshold map fewer (the dim tiles pass for joints). Label goal (release
// build), seed 1.
#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <string>

#include "mission_test_support.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {

telemetry::MissionSummary run(const WorldScenario& ws, const std::string& name) {
  MissionRunOptions o;
  o.seed = 1;
  o.scenario_name = name;
  o.record_every_cycles = 10;
  const telemetry::MissionSummary s = run_mission(ws, mission_test::sim_config(), o).summary;
  std::printf("\n%s (%s threshold): completed %d, lateral %.3f m, final %.3f m, landmarks %d, map rho error max %.4f m",
              name.c_str(), ws.scenario.camera_floor.local_threshold.enabled() ? "local" : "global",
              s.mission_completed ? 1 : 0, s.humanoid_max_lateral_deviation_m, s.humanoid_final_position_error_m,
              s.landmarks, s.max_rho_error_m);
  return s;
}

void check_under_uneven_light(const std::string& name) {
  const telemetry::MissionSummary even = run(mission_test::bundled("straight5m"), "straight5m");
  const WorldScenario lit = mission_test::bundled(name);
  CHECK_TRUE(lit.scenario.camera_floor.local_threshold.enabled());
  CHECK_FALSE(lit.scenario.floor.appearance.lighting.even());
  const telemetry::MissionSummary local = run(lit, name);
  CHECK_TRUE(local.mission_completed);
  CHECK(local.humanoid_max_lateral_deviation_m <= 0.10);
  CHECK(local.humanoid_final_position_error_m <= 0.10);
  CHECK(local.max_rho_error_m < 0.10);
  LONGS_EQUAL(0, local.loop.overruns);
  CHECK(local.landmarks >= even.landmarks);

  WorldScenario global = lit;
  global.scenario.camera_floor.local_threshold = {};
  const telemetry::MissionSummary by_global = run(global, name);
  CHECK(by_global.landmarks < local.landmarks);
}

}  // namespace

TEST_GROUP(MissionLighting){};

TEST(MissionLighting, Straight5mUnderALightGradientMeetsTheGoalsAndMapsTheWholeFloor) {
  check_under_uneven_light("straight5m-gradient");
}

TEST(MissionLighting, Straight5mWithADimmerHalfMeetsTheGoalsAndMapsTheWholeFloor) {
  check_under_uneven_light("straight5m-shadow");
}
