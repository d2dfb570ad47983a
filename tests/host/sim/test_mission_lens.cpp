// The bundled missions with webcam lenses (straight5m-lens, curve90-lens:
// k1 = -0.3 on both cameras) and at webcam resolutions: the goals of
// test_mission_goals.cpp, and the map no worse than 1.2x the pinhole map at the
// same resolution. Label goal (release build): full 5 m / 4 m missions. The
// seed range of the many-seed test comes from COOPNAV_SEEDS (mission.cmake).
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>

#include "mission_test_support.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {

// COOPNAV_SEEDS=FIRST-LAST (or one seed); 1-10 when unset.
std::pair<unsigned, unsigned> seed_range() {
  const char* e = std::getenv("COOPNAV_SEEDS");
  if (e == nullptr) return {1, 10};
  char* end = nullptr;
  const auto first = static_cast<unsigned>(std::strtoul(e, &end, 10));
  const auto last = (end != nullptr && *end == '-') ? static_cast<unsigned>(std::strtoul(end + 1, nullptr, 10)) : first;
  return {first, last};
}

telemetry::MissionSummary run_seed(const WorldScenario& ws, const std::string& name, unsigned seed) {
  MissionRunOptions o;
  o.seed = seed;
  o.scenario_name = name;
  o.record_every_cycles = 10;
  const telemetry::MissionSummary s = run_mission(ws, mission_test::sim_config(), o).summary;
  std::printf(
      "\n%s %dx%d seed %u: completed %d, lateral %.3f m, final %.3f m, heading %.2f deg, marker lost max %.2f s, "
      "map rho error max %.4f m, alpha %.3f deg, overruns %llu, exec p99 %.0f us",
      name.c_str(), ws.scenario.camera_floor.width_px, ws.scenario.camera_floor.height_px, seed,
      s.mission_completed ? 1 : 0, s.humanoid_max_lateral_deviation_m, s.humanoid_final_position_error_m,
      s.humanoid_final_heading_error_deg, s.marker_lost_max_s, s.max_rho_error_m, s.max_alpha_error_deg,
      static_cast<unsigned long long>(s.loop.overruns), s.loop.exec_p99_us);
  return s;
}

void check_straight5m_goals(const telemetry::MissionSummary& s) {
  CHECK_TRUE(s.mission_completed);
  CHECK(s.humanoid_max_lateral_deviation_m <= 0.10);
  CHECK(s.humanoid_final_position_error_m <= 0.10);
  LONGS_EQUAL(0, s.loop.overruns);
  CHECK(s.max_rho_error_m < 0.10);
}

void check_curve90_goals(const telemetry::MissionSummary& s) {
  CHECK_TRUE(s.mission_completed);
  CHECK(s.humanoid_final_heading_error_deg <= 5.0);
  CHECK(s.marker_lost_max_s <= 2.0);
  LONGS_EQUAL(0, s.loop.overruns);
}

}  // namespace

TEST_GROUP(MissionLens){};

TEST(MissionLens, Straight5mLensAt640x480MeetsTheGoalsForEverySeed) {
  const WorldScenario ws = mission_test::at_resolution(mission_test::bundled("straight5m-lens"), 640, 480);
  const auto [first, last] = seed_range();
  CHECK(first >= 1 && first <= last);
  for (unsigned seed = first; seed <= last; ++seed) check_straight5m_goals(run_seed(ws, "straight5m-lens", seed));
}

TEST(MissionLens, TheLensVariantsMeetTheGoalsAtEachResolution) {
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{640, 480}, std::pair{1280, 720}}) {
    check_straight5m_goals(
        run_seed(mission_test::at_resolution(mission_test::bundled("straight5m-lens"), w, h), "straight5m-lens", 1));
    check_curve90_goals(
        run_seed(mission_test::at_resolution(mission_test::bundled("curve90-lens"), w, h), "curve90-lens", 1));
  }
}

TEST(MissionLens, TheLensMapIsWithinOnePointTwoOfThePinholeMap) {
  // Same seed, same resolution: the lens variant's largest landmark error
  // against the pinhole scenario's (a floor of 5 mm keeps a near-perfect
  // pinhole map from making the ratio meaningless).
  for (const auto& [w, h] : {std::pair{160, 120}, std::pair{640, 480}}) {
    const telemetry::MissionSummary lens =
        run_seed(mission_test::at_resolution(mission_test::bundled("straight5m-lens"), w, h), "straight5m-lens", 1);
    const telemetry::MissionSummary pinhole =
        run_seed(mission_test::at_resolution(mission_test::bundled("straight5m"), w, h), "straight5m", 1);
    CHECK_TRUE(lens.mission_completed && pinhole.mission_completed);
    CHECK(lens.max_rho_error_m <= 1.2 * std::max(pinhole.max_rho_error_m, 0.005));
  }
}
