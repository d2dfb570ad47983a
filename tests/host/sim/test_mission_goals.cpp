// The mission goals, asserted on the summary figures of full simulated runs.
// The seed range comes from the environment (COOPNAV_SEEDS=FIRST-LAST, see
// mission.cmake) so that CTest runs the ten seeds as two parallel tests.
#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mission_test_support.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {
unsigned g_first_seed = 1, g_last_seed = 10;
}  // namespace

TEST_GROUP(MissionGoals){void setup() override{if (const char* e = std::getenv("COOPNAV_SEEDS")){char* end = nullptr;
g_first_seed = static_cast<unsigned>(std::strtoul(e, &end, 10));
g_last_seed =
    (end != nullptr && *end == '-') ? static_cast<unsigned>(std::strtoul(end + 1, nullptr, 10)) : g_first_seed;
}
CHECK(g_first_seed >= 1 && g_first_seed <= g_last_seed);
}
}
;

// Thesis Figs. 4.15–4.18: ~0.24 m of lateral drift over 5 m. Ours, with a
// humanoid whose open-loop drift is >= 0.5 m over 5 m (test_scenario_mission
// checks that of the bundled file): <= 0.10 m lateral and final, every seed.
TEST(MissionGoals, Straight5mStaysWithinTenCentimetresForEverySeed) {
  const WorldScenario ws = mission_test::bundled("straight5m");
  const loop::HostConfig base = mission_test::sim_config();
  for (unsigned seed = g_first_seed; seed <= g_last_seed; ++seed) {
    MissionRunOptions o;
    o.seed = seed;
    o.scenario_name = "straight5m";
    o.record_every_cycles = 10;
    const telemetry::MissionSummary s = run_mission(ws, base, o).summary;
    std::printf(
        "\nstraight5m seed %u: completed %d, lateral %.3f m, final %.3f m, heading %.2f deg, marker lost max "
        "%.2f s, IR %llu, overruns %llu, exec p99 %.0f us",
        seed, s.mission_completed ? 1 : 0, s.humanoid_max_lateral_deviation_m, s.humanoid_final_position_error_m,
        s.humanoid_final_heading_error_deg, s.marker_lost_max_s, static_cast<unsigned long long>(s.ir_commands_sent),
        static_cast<unsigned long long>(s.loop.overruns), s.loop.exec_p99_us);
    CHECK_TRUE(s.mission_completed);
    CHECK(s.humanoid_max_lateral_deviation_m <= 0.10);
    CHECK(s.humanoid_final_position_error_m <= 0.10);
    LONGS_EQUAL(0, s.loop.overruns);  // lock-step at the default period
    CHECK(s.ir_commands_sent > 2);    // it was steered over IR
    CHECK(s.max_rho_error_m < 0.10);  // the map it navigated on is sound
  }
}

TEST(MissionGoals, Curve90CompletesWithinFiveDegreesAndKeepsTheMarker) {
  const WorldScenario ws = mission_test::bundled("curve90");
  MissionRunOptions o;
  o.seed = 1;
  o.scenario_name = "curve90";
  o.record_every_cycles = 10;
  const telemetry::MissionSummary s = run_mission(ws, mission_test::sim_config(), o).summary;
  std::printf("\ncurve90 seed 1: completed %d, heading %.2f deg, final %.3f m, marker lost max %.2f s total %.2f s\n",
              s.mission_completed ? 1 : 0, s.humanoid_final_heading_error_deg, s.humanoid_final_position_error_m,
              s.marker_lost_max_s, s.marker_lost_total_s);
  CHECK_TRUE(s.mission_completed);
  CHECK(s.humanoid_final_heading_error_deg <= 5.0);
  CHECK(s.marker_lost_max_s <= 2.0);  // outside P_D repositioning
  LONGS_EQUAL(0, s.loop.overruns);
}
