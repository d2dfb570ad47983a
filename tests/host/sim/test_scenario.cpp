// Scenario files: the SLAM sections' keys (docs/scenarios.md), and errors
// that name the key and its line.
#include <CppUTest/TestHarness.h>

#include <cstdio>

#include <stdexcept>
#include <string>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/floor_camera.hpp"
#include "coopnav/sim/scenario.hpp"

using namespace coopnav;
using namespace coopnav::sim;

namespace {

const std::string kValid = R"(seed: 7
floor:
  lines:
    - {rho_m: 1.0, alpha_deg: 0}
    - {rho_m: 2.0, alpha_deg: 90}
robot:
  start: {x_m: 1.5, y_m: 0.5, yaw_deg: 90}
  path:
    - forward_m: 0.5
    - rotate_deg: -90
    - arc: {radius_m: 0.8, angle_deg: 45}
camera_floor:
  width_px: 160
  height_px: 120
  hfov_deg: 60
  mount: {x_m: 0.1, y_m: 0.0, z_m: 0.3, pitch_deg: 75}
odometry:
  wheel_radius_m: 0.03
  baseline_m: 0.25
  ticks_per_rev: 1024
  wheel_radius_right_error: 0.001
  wheel_radius_left_error: 0.0
  baseline_error: 0.01
  slip_sigma: 0.005
)";

// Replaces the first occurrence of `from` in the valid scenario.
std::string with(const std::string& from, const std::string& to) {
  std::string s = kValid;
  const std::size_t at = s.find(from);
  CHECK_TEXT(at != std::string::npos, from.c_str());
  s.replace(at, from.size(), to);
  return s;
}

// The message of the ScenarioError parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "test.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace

TEST_GROUP(Scenario){};

TEST(Scenario, ParsesEveryKeyOfTheIssue) {
  const Scenario s = parse_scenario(kValid, "test.yaml");
  LONGS_EQUAL(7, s.seed);
  LONGS_EQUAL(2, s.floor.lines.size());
  DOUBLES_EQUAL(2.0, s.floor.lines[1].rho_m, 1e-12);
  DOUBLES_EQUAL(kPi / 2, s.floor.lines[1].alpha_rad, 1e-12);
  DOUBLES_EQUAL(1.5, s.robot.start.x_m, 1e-12);
  DOUBLES_EQUAL(kPi / 2, s.robot.start.yaw_rad, 1e-12);
  LONGS_EQUAL(3, s.robot.path.size());
  CHECK(s.robot.path[0].kind == PathSegment::Kind::kForward);
  DOUBLES_EQUAL(0.5, s.robot.path[0].forward_m, 1e-12);
  CHECK(s.robot.path[1].kind == PathSegment::Kind::kRotate);
  DOUBLES_EQUAL(-kPi / 2, s.robot.path[1].angle_rad, 1e-12);
  CHECK(s.robot.path[2].kind == PathSegment::Kind::kArc);
  DOUBLES_EQUAL(0.8, s.robot.path[2].radius_m, 1e-12);
  DOUBLES_EQUAL(kPi / 4, s.robot.path[2].angle_rad, 1e-12);
  LONGS_EQUAL(160, s.camera_floor.width_px);
  DOUBLES_EQUAL(deg_to_rad(75.0), s.camera_floor.mount.pitch_rad, 1e-12);
  LONGS_EQUAL(1024, s.odometry.ticks_per_rev);
  DOUBLES_EQUAL(0.01, s.odometry.baseline_error, 1e-12);
}

TEST(Scenario, FloorLightingAndTheLocalThresholdAreRead) {
  const Scenario s = parse_scenario(with("floor:\n",
                                         "floor:\n  lighting: {gradient_per_m: 0.2, gradient_deg: 90, min_light: 0.3,\n"
                                         "             shadow: {rho_m: 2.0, alpha_deg: 0, light: 0.5}}\n") +
                                        "",
                                    "test.yaml");
  const FloorLighting& l = s.floor.appearance.lighting;
  CHECK_FALSE(l.even());
  DOUBLES_EQUAL(1.0, l.at(1.0, -1.0), 1e-12);       // behind the gradient's origin: never above 1
  DOUBLES_EQUAL(0.8, l.at(1.0, 1.0), 1e-12);        // 1 - 0.2 * 1 m along +y
  DOUBLES_EQUAL(0.5 * 0.8, l.at(3.0, 1.0), 1e-12);  // in the shadow (x > 2)
  DOUBLES_EQUAL(0.3, l.at(0.0, 10.0), 1e-12);       // floored at min_light
  const Scenario t = parse_scenario(
      with("  mount: {x_m: 0.1", "  local_threshold: {block_px: 21, percent: 70}\n  mount: {x_m: 0.1"), "test.yaml");
  LONGS_EQUAL(21, t.camera_floor.local_threshold.block_px);
  LONGS_EQUAL(70, t.camera_floor.local_threshold.percent);
  CHECK(parse_scenario(kValid, "test.yaml").floor.appearance.lighting.even());
  CHECK(contains(error_of(with("floor:\n", "floor:\n  lighting: {shadow: {rho_m: 1, alpha_deg: 0, light: 0}}\n")),
                 "floor.lighting.shadow"));
  CHECK(contains(error_of(with("  mount: {x_m: 0.1", "  local_threshold: {block_px: 20}\n  mount: {x_m: 0.1")),
                 "must be odd"));
}

TEST(Scenario, GridExpandsIntoLines) {
  const Scenario s =
      parse_scenario(with("  lines:\n    - {rho_m: 1.0, alpha_deg: 0}\n    - {rho_m: 2.0, alpha_deg: 90}\n",
                          "  grid: {spacing_x_m: 1.08, spacing_y_m: 0.98, count_x: 3, count_y: 2, origin_x_m: 1.08,"
                          " origin_y_m: 0.98, rotation_deg: 0}\n"),
                     "grid.yaml");
  LONGS_EQUAL(5, s.floor.lines.size());
  DOUBLES_EQUAL(1.08, s.floor.lines[0].rho_m, 1e-9);
  DOUBLES_EQUAL(3.24, s.floor.lines[2].rho_m, 1e-9);
  DOUBLES_EQUAL(1.96, s.floor.lines[4].rho_m, 1e-9);
}

TEST(Scenario, MissingKeyIsNamedWithItsLine) {
  const std::string e = error_of(with("  start: {x_m: 1.5, y_m: 0.5, yaw_deg: 90}", "  start: {x_m: 1.5, y_m: 0.5}"));
  CHECK_TEXT(contains(e, "robot.start.yaw_deg"), e.c_str());
  CHECK_TEXT(contains(e, "missing"), e.c_str());
  CHECK_TEXT(contains(e, "test.yaml:7:"), e.c_str());
}

TEST(Scenario, MissingSectionIsNamed) {
  std::string text = kValid;
  text.erase(text.find("odometry:"));
  const std::string e = error_of(text);
  CHECK_TEXT(contains(e, "'odometry'"), e.c_str());
  CHECK_TEXT(contains(e, "missing"), e.c_str());
}

TEST(Scenario, MistypedValueIsNamedWithItsLine) {
  const std::string e = error_of(with("width_px: 160", "width_px: wide"));
  CHECK_TEXT(contains(e, "camera_floor.width_px"), e.c_str());
  CHECK_TEXT(contains(e, "wide"), e.c_str());
  CHECK_TEXT(contains(e, "test.yaml:13:"), e.c_str());
}

TEST(Scenario, MisspelledKeyIsRejectedWithItsLine) {
  const std::string e = error_of(with("baseline_m: 0.25", "base_line_m: 0.25"));
  CHECK_TEXT(contains(e, "odometry.base_line_m"), e.c_str());
  CHECK_TEXT(contains(e, "unknown key"), e.c_str());
  CHECK_TEXT(contains(e, "test.yaml:19:"), e.c_str());
}

TEST(Scenario, PathEntryWithTwoMotionsIsRejected) {
  const std::string e = error_of(with("    - forward_m: 0.5", "    - {forward_m: 0.5, rotate_deg: 3}"));
  CHECK_TEXT(contains(e, "robot.path[0]"), e.c_str());
}

TEST(Scenario, OutOfRangeValueIsRejected) {
  const std::string e = error_of(with("radius_m: 0.8", "radius_m: -0.8"));
  CHECK_TEXT(contains(e, "robot.path[2].arc.radius_m"), e.c_str());
  CHECK_TEXT(contains(e, "> 0"), e.c_str());
}

TEST(Scenario, LinesAndGridTogetherAreRejected) {
  const std::string e = error_of(with("floor:\n",
                                      "floor:\n  grid: {spacing_x_m: 1, spacing_y_m: 1, count_x: 1, count_y: 1,"
                                      " origin_x_m: 0, origin_y_m: 0, rotation_deg: 0}\n"));
  CHECK_TEXT(contains(e, "exactly one"), e.c_str());
}

TEST(Scenario, InvalidYamlReportsTheLine) {
  const std::string e = error_of("seed: 1\nfloor: [unclosed\n");
  CHECK_TEXT(contains(e, "not valid YAML"), e.c_str());
}

// One rule for every YAML file the project reads (coopnav/common/yaml_file.hpp):
// a key given twice anywhere, or a second document, is an error with its line.
TEST(Scenario, AKeyGivenTwiceIsRejectedWithBothLines) {
  const std::string top = error_of(with("seed: 7\n", "seed: 7\nseed: 2\n"));
  CHECK_TEXT(contains(top, "test.yaml:2: key 'seed': given twice (first on line 1)"), top.c_str());
  const std::string nested = error_of(with("floor:\n", "floor:\n  appearance: {}\n  appearance: {}\n"));
  CHECK_TEXT(contains(nested, "test.yaml:4: key 'floor.appearance': given twice (first on line 3)"), nested.c_str());
}

// Found by tests/fuzz (fuzz_host_config ran out of memory): the duplicate-key
// check walked every path through aliases, 2^n of them for n lines of aliases
// of aliases. Each collection is checked once now; a key given twice inside an
// aliased mapping is still named.
TEST(Scenario, AliasesOfAliasesAreCheckedOnceNotOncePerPath) {
  std::string aliases = "x0: &a0 {k: 1, j: 2}\n";
  for (int i = 1; i <= 40; ++i) {
    char line[96];  // (snprintf: GCC 12's -Wrestrict misfires on chains of std::string +)
    std::snprintf(line, sizeof line, "x%d: &a%d {p: *a%d, q: *a%d}\n", i, i, i - 1, i - 1);
    aliases += line;
  }
  const std::string e = error_of(aliases);  // 2^40 paths: returns only if each node is visited once
  CHECK_TEXT(contains(e, "unknown key") || contains(e, "key 'x0'"), e.c_str());
  const std::string twice = error_of("x0: &a {k: 1, k: 2}\nx1: *a\n");
  // Named by the path it was first reached on (the anchor's or the alias's), at its line.
  CHECK_TEXT((contains(twice, "test.yaml:1: key 'x0.k': given twice (first on line 1)") ||
              contains(twice, "test.yaml:1: key 'x1.k': given twice (first on line 1)")),
             twice.c_str());
}

// Found by tests/fuzz (fuzz_scenario hung): Debian's yaml-cpp 0.7 never
// returns from a ',' where a block node is expected; refused at its line.
TEST(Scenario, AStrayCommaIsRefusedInsteadOfHangingTheParser) {
  for (const char* text : {",", "seed: 1\n---\n,", "- 1\n,", "{seed: 1}\n,", "# comment\n,"}) {
    const std::string e = error_of(text);
    CHECK_TEXT(contains(e, "test.yaml:") && contains(e, "not valid YAML"), e.c_str());
  }
}

TEST(Scenario, ASecondDocumentIsRejected) {
  const std::string e = error_of(kValid + "---\nseed: 5\n");
  CHECK_TEXT(contains(e, "a second YAML document"), e.c_str());
  // An empty second document is one too, named at its marker.
  const std::string empty = error_of("seed: 1\n---\n");
  CHECK_TEXT(contains(empty, "test.yaml:2: a second YAML document"), empty.c_str());
}

TEST(Scenario, AnOversizedOrEndlessFileIsRefusedBeforeParsing) {
  try {
    load_scenario("/dev/zero");  // never ends: read up to the cap, then refused
    FAIL("no exception for /dev/zero");
  } catch (const ScenarioError& e) {
    CHECK_TEXT(contains(e.what(), "/dev/zero: cannot read: larger than 1024 KiB"), e.what());
  }
  const std::string huge = kValid + "# " + std::string(1 << 20, 'x') + "\n";
  CHECK_TEXT(contains(error_of(huge), "larger than 1024 KiB"), error_of(huge).c_str());
}

TEST(Scenario, UnreadableFileIsNamed) {
  try {
    load_scenario("/nonexistent/scenario.yaml");
    FAIL("no exception");
  } catch (const ScenarioError& e) {
    CHECK(contains(e.what(), "/nonexistent/scenario.yaml"));
  }
}

TEST(Scenario, BundledThesisScenarioHasTheThesisGeometry) {
  const Scenario s = load_scenario(std::string(COOPNAV_SCENARIO_DIR) + "/thesis-3.5.yaml");
  LONGS_EQUAL(6, s.floor.lines.size());
  DOUBLES_EQUAL(3.3, s.robot.start.x_m, 1e-12);
  DOUBLES_EQUAL(3.1, s.robot.start.y_m, 1e-12);
  DOUBLES_EQUAL(deg_to_rad(-110.0), s.robot.start.yaw_rad, 1e-12);
  LONGS_EQUAL(160, s.camera_floor.width_px);
  LONGS_EQUAL(120, s.camera_floor.height_px);
}

// Physical bounds: every length within +-1000 m (1e308 "finite and > 0" made
// the plots' grid loop spin forever), at most 500 floor lines and 1000 path
// entries, and an echoed value cut to 40 characters.
TEST(Scenario, LengthsListsAndEchoedValuesAreBounded) {
  const std::string huge = error_of(with("forward_m: 0.5", "forward_m: 1e308"));
  CHECK_TEXT(contains(huge, "test.yaml:9: key 'robot.path[0].forward_m': a length beyond +-1000 m, got 1e308"),
             huge.c_str());
  const std::string far = error_of(with("{x_m: 1.5,", "{x_m: -1000.5,"));
  CHECK_TEXT(contains(far, "key 'robot.start.x_m': a length beyond +-1000 m"), far.c_str());
  const std::string edge = error_of(with("{x_m: 1.5,", "{x_m: -1000,"));
  CHECK_TEXT(!contains(edge, "a length beyond"), edge.c_str());  // exactly 1000 m is allowed

  std::string many = "floor:\n  lines:\n";
  for (int i = 0; i < 501; ++i) many += "    - {rho_m: " + std::to_string(0.1 * i) + ", alpha_deg: 0}\n";
  const std::string lines = error_of(with("floor:\n  lines:\n    - {rho_m: 1.0, alpha_deg: 0}\n", many));
  CHECK_TEXT(contains(lines, "key 'floor.lines': at most 500 lines (a floor has tens), got 502"), lines.c_str());

  std::string path = "  path:\n";
  for (int i = 0; i < 1001; ++i) path += "    - forward_m: 0.1\n";
  const std::string segs = error_of(with("  path:\n", path));
  CHECK_TEXT(contains(segs, "key 'robot.path': at most 1000 entries"), segs.c_str());

  const std::string seed = error_of(with("seed: 7", "seed: " + std::string(100000, '9')));
  CHECK_TEXT(contains(seed, "got '9999999999999999999999999999999999999999... (100000 characters)'"), seed.c_str());
  CHECK_TEXT(seed.size() < 300, seed.c_str());
}

TEST(Scenario, TheFloorCameraLensIsReadAndTheTextureModeRefusesIt) {
  const Scenario pinhole = parse_scenario(kValid, "test.yaml");
  DOUBLES_EQUAL(0.0, floor_camera_intrinsics(pinhole.camera_floor).k1, 0.0);
  const Scenario s = parse_scenario(with("  hfov_deg: 60\n",
                                         "  hfov_deg: 60\n  k1: -0.3\n  k2: 0.09\n  p1: 0.001\n"
                                         "  p2: -0.002\n  k3: 0.01\n"),
                                    "test.yaml");
  const CameraIntrinsics k = floor_camera_intrinsics(s.camera_floor);
  DOUBLES_EQUAL(-0.3, k.k1, 0.0);
  DOUBLES_EQUAL(0.09, k.k2, 0.0);
  DOUBLES_EQUAL(0.001, k.p1, 0.0);
  DOUBLES_EQUAL(-0.002, k.p2, 0.0);
  DOUBLES_EQUAL(0.01, k.k3, 0.0);
  CHECK_THROWS(std::invalid_argument, FloorCamera(s, FloorImageMode::kFloorTexture, {-1, 1, -1, 1}, 0.01));
  const std::string e = error_of(with("  hfov_deg: 60\n", "  hfov_deg: 60\n  k1: soft\n"));
  CHECK_TEXT(contains(e, "camera_floor.k1"), e.c_str());
}
