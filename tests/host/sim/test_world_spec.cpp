// World simulator scenario sections (humanoid, obstacles, camera_marker) in
// the same file as the SLAM scenario, parsed from one YAML document.
#include <algorithm>
#include <string>

#include <CppUTest/TestHarness.h>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/world_spec.hpp"
#include "world_test_support.hpp"

namespace sim = coopnav::sim;

namespace {

std::string error_of(const std::string& yaml) {
  try {
    sim::parse_world_scenario(yaml, "w.yaml");
  } catch (const sim::ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_GROUP(WorldSpec){};

TEST(WorldSpec, OneFileHoldsTheSlamAndTheWorldSections) {
  const sim::WorldScenario w = sim::test::world_scenario(0.02);
  DOUBLES_EQUAL(0.02, w.scenario.odometry.wheel_radius_right_error, 1e-12);
  LONGS_EQUAL(18, static_cast<long>(w.scenario.floor.lines.size()));
  DOUBLES_EQUAL(1.0, w.world.humanoid.start.x_m, 1e-12);
  DOUBLES_EQUAL(0.1, w.world.humanoid.params.command_latency_s, 1e-12);
  DOUBLES_EQUAL(0.08, w.world.humanoid.params.walk_speed_m_s, 1e-12);  // default kept
  LONGS_EQUAL(1, static_cast<long>(w.world.obstacles.size()));
  DOUBLES_EQUAL(coopnav::deg_to_rad(30.0), w.world.obstacles[0].yaw_rad, 1e-12);
  DOUBLES_EQUAL(0.5, w.world.obstacles[0].gray, 1e-12);
  LONGS_EQUAL(80, w.world.camera_marker.width_px);
  DOUBLES_EQUAL(0.30, w.world.camera_marker.pan_tilt.pivot_robot_m.z(), 1e-12);
  DOUBLES_EQUAL(coopnav::deg_to_rad(60.0), w.world.camera_marker.hfov_rad, 1e-12);
}

TEST(WorldSpec, WithoutWorldSectionsTheDefaultsApply) {
  std::string yaml = sim::test::world_yaml();
  yaml = yaml.substr(0, yaml.find("humanoid:"));
  const sim::WorldScenario w = sim::parse_world_scenario(yaml, "w.yaml");
  CHECK(w.world.obstacles.empty());
  DOUBLES_EQUAL(sim::HumanoidSpec{}.start.x_m, w.world.humanoid.start.x_m, 1e-12);
}

TEST(WorldSpec, ErrorsNameTheKeyAndItsLine) {
  const std::string yaml = sim::test::world_yaml();
  // An unknown key inside a world section.
  std::string bad = yaml;
  bad.replace(bad.find("  command_latency_s"), 2, "  colour: red\n  ");
  const std::string e1 = error_of(bad);
  CHECK_TRUE(e1.find("humanoid.colour") != std::string::npos);
  CHECK_TRUE(e1.find("unknown key") != std::string::npos);
  CHECK_TRUE(e1.find("w.yaml:19:") != std::string::npos);
  // An unknown top-level section.
  const std::string e2 = error_of(yaml + "weather: rain\n");
  CHECK_TRUE(e2.find("key 'weather'") != std::string::npos);
  CHECK_TRUE(e2.find("unknown top-level key") != std::string::npos);
  CHECK_TRUE(e2.find("mission") != std::string::npos);  // the list of allowed sections names every section
  // A SLAM-section error after the world sections is named with its own line.
  std::string late = yaml + "filter: {sigma_rho_m: -1}\n";
  const std::string e3 = error_of(late);
  CHECK_TRUE(e3.find("filter.sigma_rho_m") != std::string::npos);
  const int lines = static_cast<int>(std::count(late.begin(), late.end(), '\n'));
  CHECK_TRUE(e3.find("w.yaml:" + std::to_string(lines) + ":") != std::string::npos);
  // Range checks.
  std::string bad_box = yaml;
  bad_box.replace(bad_box.find("height_m: 0.25"), 14, "height_m: -1");
  CHECK_TRUE(error_of(bad_box).find("obstacles[0].height_m") != std::string::npos);
  std::string no_mount = yaml;
  no_mount.replace(no_mount.find("  mount: {x_m: 0.05"), 2, "  #");
  CHECK_TRUE(error_of(no_mount).find("camera_marker.mount") != std::string::npos);
}

TEST(WorldSpec, AFlowStyleDocumentWithWorldSectionsParses) {
  // One YAML document parsed once: no block-style requirement on the top level.
  const std::string yaml =
      "{seed: 2, floor: {lines: [{rho_m: 1.0, alpha_deg: 0}]}, robot: {start: {x_m: 0, y_m: 0, yaw_deg: 0}, "
      "path: [{forward_m: 0.5}]}, camera_floor: {width_px: 64, height_px: 48, hfov_deg: 60, mount: {x_m: 0.1, "
      "y_m: 0, z_m: 0.3, pitch_deg: 60}}, odometry: {wheel_radius_m: 0.03, baseline_m: 0.25, ticks_per_rev: 2048, "
      "wheel_radius_right_error: 0, wheel_radius_left_error: 0, baseline_error: 0, slip_sigma: 0}, "
      "humanoid: {start: {x_m: 2.0, y_m: 0.5, yaw_deg: 90}}, obstacles: [{x_m: 1, y_m: 1, yaw_deg: 0, "
      "length_m: 0.2, width_m: 0.2, height_m: 0.2}], mission: [{straight_m: 1.0}]}";
  const sim::WorldScenario w = sim::parse_world_scenario(yaml, "flow.yaml");
  LONGS_EQUAL(2, static_cast<long>(w.scenario.seed));
  LONGS_EQUAL(1, static_cast<long>(w.scenario.floor.lines.size()));
  DOUBLES_EQUAL(2.0, w.world.humanoid.start.x_m, 1e-12);
  DOUBLES_EQUAL(coopnav::kPi / 2, w.world.humanoid.start.yaw_rad, 1e-12);
  LONGS_EQUAL(1, static_cast<long>(w.world.obstacles.size()));
  LONGS_EQUAL(1, static_cast<long>(w.world.mission.size()));
  CHECK_TRUE(w.world.has_humanoid);
}

TEST(WorldSpec, TheSlamParserAcceptsTheWorldSectionsOfTheSameFile) {
  // parse_scenario() (the SLAM experiment) knows every section and ignores the world ones.
  const sim::Scenario s = sim::parse_scenario(sim::test::world_yaml(0.01), "w.yaml");
  DOUBLES_EQUAL(0.01, s.odometry.wheel_radius_right_error, 1e-12);
  LONGS_EQUAL(1, static_cast<long>(s.robot.path.size()));
}

TEST(WorldSpec, ATopLevelThatIsNotAMappingIsRejected) {
  const std::string e = error_of("- seed: 1\n");
  CHECK_TRUE(e.find("w.yaml:1:") != std::string::npos);
  CHECK_TRUE(e.find("expected a mapping") != std::string::npos);
}
