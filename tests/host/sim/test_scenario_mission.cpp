// Mission scenario files: the `mission` section, its validation
// (each rule rejected with the key and its line), robot.path optional with a
// mission, and the bundled straight5m.yaml and curve90.yaml.
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "coopnav/common/angles.hpp"
#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/sim/humanoid_model.hpp"
#include "coopnav/sim/world_spec.hpp"

using namespace coopnav;
using namespace coopnav::sim;
using Kind = navigation::MissionLeg::Kind;

namespace {

// A mission file: SLAM sections without robot.path, a humanoid, a mission.
const std::string kMission = R"(seed: 3
floor:
  grid: {spacing_x_m: 0.5, spacing_y_m: 0.5, count_x: 9, count_y: 9, origin_x_m: -2.0, origin_y_m: -2.0, rotation_deg: 0}
robot:
  start: {x_m: 0.0, y_m: 0.0, yaw_deg: 0}
camera_floor: {width_px: 64, height_px: 48, hfov_deg: 60, mount: {x_m: 0.1, y_m: 0.0, z_m: 0.3, pitch_deg: 75}}
odometry:
  wheel_radius_m: 0.03
  baseline_m: 0.25
  ticks_per_rev: 2048
  wheel_radius_right_error: 0.0
  wheel_radius_left_error: 0.0
  baseline_error: 0.0
  slip_sigma: 0.0
humanoid:
  start: {x_m: 1.2, y_m: 0.0, yaw_deg: 0}
mission:
  - straight_m: 1.5
  - turn_deg: -45
  - {straight_m: 0.5}
)";

std::string with(const std::string& from, const std::string& to) {
  std::string s = kMission;
  const std::size_t at = s.find(from);
  CHECK_TEXT(at != std::string::npos, from.c_str());
  s.replace(at, from.size(), to);
  return s;
}

// 1-based line of the first occurrence of `needle` in `text`.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  CHECK_TEXT(at != std::string::npos, needle.c_str());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

std::string error_of(const std::string& text) {
  try {
    parse_world_scenario(text, "m.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

// The error of `text` names `key`, says `what` and points at the line holding `at`.
void check_rejected(const std::string& text, const std::string& key, const std::string& what, const std::string& at) {
  const std::string e = error_of(text);
  CHECK_TEXT(contains(e, "key '" + key + "'"), e.c_str());
  CHECK_TEXT(contains(e, what), e.c_str());
  const std::string where = "m.yaml:" + std::to_string(line_of(text, at)) + ":";
  CHECK_TEXT(contains(e, where), (e + " (expected " + where + ")").c_str());
}

WorldScenario bundled(const char* name) {
  return load_world_scenario(std::string(COOPNAV_SCENARIO_DIR) + "/" + name + ".yaml");
}

navigation::MissionPath ideal_path(const WorldScenario& w) {
  navigation::MissionPath path;
  CHECK(path.build(w.world.humanoid.start, w.world.mission.data(), w.world.mission.size()));
  return path;
}

// The robot starts 1.2 m behind the humanoid, with the same heading, looking at it.
void check_robot_behind_humanoid(const WorldScenario& w) {
  const coopnav::Pose2D& robot = w.scenario.robot.start;
  const coopnav::Pose2D& humanoid = w.world.humanoid.start;
  DOUBLES_EQUAL(1.2, std::hypot(humanoid.x_m - robot.x_m, humanoid.y_m - robot.y_m), 1e-9);
  DOUBLES_EQUAL(0.0, wrap_angle(humanoid.yaw_rad - robot.yaw_rad), 1e-12);
  const double bearing = std::atan2(humanoid.y_m - robot.y_m, humanoid.x_m - robot.x_m);
  DOUBLES_EQUAL(0.0, wrap_angle(bearing - robot.yaw_rad), 1e-12);
}

// Grid lines on both sides of the ideal path and the robot's start, at least
// `margin_m` beyond them in x and in y, no more than `spacing_m` apart.
void check_floor_covers(const WorldScenario& w, double margin_m, double spacing_m) {
  const navigation::MissionPath path = ideal_path(w);
  double lo_x = w.scenario.robot.start.x_m, hi_x = lo_x, lo_y = w.scenario.robot.start.y_m, hi_y = lo_y;
  for (std::size_t i = 0; i <= path.leg_count(); ++i) {
    const coopnav::Pose2D& p = path.pose_at_leg_start(i);
    lo_x = std::min(lo_x, p.x_m), hi_x = std::max(hi_x, p.x_m);
    lo_y = std::min(lo_y, p.y_m), hi_y = std::max(hi_y, p.y_m);
  }
  std::vector<double> xs, ys;  // x = const and y = const lines
  for (const FloorLine& l : w.scenario.floor.lines) {
    if (std::abs(std::sin(l.alpha_rad)) < 1e-9)
      xs.push_back(l.rho_m * std::cos(l.alpha_rad));
    else if (std::abs(std::cos(l.alpha_rad)) < 1e-9)
      ys.push_back(l.rho_m * std::sin(l.alpha_rad));
    else
      FAIL("the bundled floors are axis-aligned grids");
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  CHECK(xs.size() >= 2 && ys.size() >= 2);
  CHECK_TEXT(xs.front() <= lo_x - margin_m + 1e-9, "x margin behind");
  CHECK_TEXT(xs.back() >= hi_x + margin_m - 1e-9, "x margin ahead");
  CHECK_TEXT(ys.front() <= lo_y - margin_m + 1e-9, "y margin right");
  CHECK_TEXT(ys.back() >= hi_y + margin_m - 1e-9, "y margin left");
  for (std::size_t i = 1; i < xs.size(); ++i) CHECK(xs[i] - xs[i - 1] <= spacing_m + 1e-9);
  for (std::size_t i = 1; i < ys.size(); ++i) CHECK(ys[i] - ys[i - 1] <= spacing_m + 1e-9);
}

// Open loop, the file's humanoid ends at least `min_drift_m` off its straight
// line after walking 5 m, for every seed (the reason the robot is needed).
void check_open_loop_drift(const WorldScenario& w, double min_drift_m) {
  const coopnav::Pose2D& s = w.world.humanoid.start;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    HumanoidModel h(w.world.humanoid.params, s, seed);
    h.command(ir::HumanoidCommand::kWalkForward, 0.0);
    double t = 0.0;
    while (h.walked_m() < 5.0 && t < 600.0) {
      h.step(t, 0.02);
      t += 0.02;
    }
    const double lateral_m =
        -(h.pose().x_m - s.x_m) * std::sin(s.yaw_rad) + (h.pose().y_m - s.y_m) * std::cos(s.yaw_rad);
    CHECK_TEXT(std::abs(lateral_m) >= min_drift_m, ("seed " + std::to_string(seed)).c_str());
  }
}

void check_cameras_and_odometry(const WorldScenario& w) {
  LONGS_EQUAL(160, w.scenario.camera_floor.width_px);
  LONGS_EQUAL(120, w.scenario.camera_floor.height_px);
  LONGS_EQUAL(320, w.world.camera_marker.width_px);
  LONGS_EQUAL(240, w.world.camera_marker.height_px);
  DOUBLES_EQUAL(deg_to_rad(60.0), w.world.camera_marker.hfov_rad, 1e-12);
  // Realistic, non-zero odometry errors: radii ~0.5 %, baseline ~1 %, slip as thesis-3.5.
  const OdometrySpec& o = w.scenario.odometry;
  CHECK(std::abs(o.wheel_radius_right_error) >= 0.002 && std::abs(o.wheel_radius_right_error) <= 0.01);
  CHECK(std::abs(o.wheel_radius_left_error) >= 0.002 && std::abs(o.wheel_radius_left_error) <= 0.01);
  CHECK(std::abs(o.baseline_error) >= 0.005 && std::abs(o.baseline_error) <= 0.02);
  DOUBLES_EQUAL(0.005, o.slip_sigma, 1e-12);
}

}  // namespace

TEST_GROUP(MissionScenario){};

TEST(MissionScenario, ParsesTheLegsInMetresAndRadians) {
  const WorldScenario w = parse_world_scenario(kMission, "m.yaml");
  LONGS_EQUAL(3, w.world.mission.size());
  CHECK(w.world.mission[0].kind == Kind::kStraight);
  DOUBLES_EQUAL(1.5, w.world.mission[0].value, 1e-12);
  CHECK(w.world.mission[1].kind == Kind::kTurn);
  DOUBLES_EQUAL(-kPi / 4, w.world.mission[1].value, 1e-12);  // negative: clockwise
  CHECK(w.world.mission[2].kind == Kind::kStraight);
  DOUBLES_EQUAL(0.5, w.world.mission[2].value, 1e-12);
  CHECK(w.world.has_humanoid);
  DOUBLES_EQUAL(1.2, w.world.humanoid.start.x_m, 1e-12);
  CHECK(w.scenario.robot.path.empty());  // optional with a mission
  CHECK(w.scenario.source == "m.yaml");
}

TEST(MissionScenario, AFileWithoutMissionHasNone) {
  std::string text = with("  start: {x_m: 0.0", "  path: [{forward_m: 1.0}]\n  start: {x_m: 0.0");
  text.erase(text.find("mission:"));
  const WorldScenario w = parse_world_scenario(text, "m.yaml");
  CHECK(w.world.mission.empty());
  CHECK(w.world.has_humanoid);
  LONGS_EQUAL(1, w.scenario.robot.path.size());
}

TEST(MissionScenario, RobotPathIsAcceptedWithAMission) {
  const WorldScenario w =
      parse_world_scenario(with("  start: {x_m: 0.0", "  path: [{forward_m: 1.0}]\n  start: {x_m: 0.0"), "m.yaml");
  LONGS_EQUAL(1, w.scenario.robot.path.size());
  LONGS_EQUAL(3, w.world.mission.size());
}

TEST(MissionScenario, RobotPathIsRequiredWithoutAMission) {
  std::string text = kMission;
  text.erase(text.find("mission:"));
  check_rejected(text, "robot.path", "missing", "  start: {x_m: 0.0");  // the robot mapping starts there
}

TEST(MissionScenario, TheSlamExperimentStillRequiresRobotPath) {
  try {
    parse_scenario(kMission, "m.yaml");
    FAIL("no exception");
  } catch (const ScenarioError& e) {
    CHECK_TEXT(contains(e.what(), "key 'robot.path'"), e.what());
    CHECK_TEXT(contains(e.what(), "m.yaml:" + std::to_string(line_of(kMission, "  start: {x_m: 0.0")) + ":"), e.what());
  }
}

TEST(MissionScenario, StraightMustBePositive) {
  check_rejected(with("straight_m: 1.5", "straight_m: 0"), "mission[0].straight_m", "> 0", "straight_m: 0");
  check_rejected(with("straight_m: 1.5", "straight_m: -2"), "mission[0].straight_m", "> 0", "straight_m: -2");
}

TEST(MissionScenario, StraightMustBeFinite) {
  check_rejected(with("straight_m: 1.5", "straight_m: .inf"), "mission[0].straight_m", "finite", ".inf");
  check_rejected(with("straight_m: 1.5", "straight_m: .nan"), "mission[0].straight_m", "finite", ".nan");
  check_rejected(with("straight_m: 1.5", "straight_m: five"), "mission[0].straight_m", "expected a number", "five");
}

TEST(MissionScenario, TurnMustBeNonZero) {
  check_rejected(with("turn_deg: -45", "turn_deg: 0"), "mission[1].turn_deg", "non-zero", "turn_deg: 0");
}

TEST(MissionScenario, TurnMustBeAtMostHalfARevolution) {
  check_rejected(with("turn_deg: -45", "turn_deg: 180.5"), "mission[1].turn_deg", "[-180, 180]", "turn_deg: 180.5");
  check_rejected(with("turn_deg: -45", "turn_deg: -270"), "mission[1].turn_deg", "[-180, 180]", "turn_deg: -270");
  // The bounds themselves are turns.
  DOUBLES_EQUAL(kPi, parse_world_scenario(with("turn_deg: -45", "turn_deg: 180"), "m.yaml").world.mission[1].value,
                1e-12);
  DOUBLES_EQUAL(-kPi, parse_world_scenario(with("turn_deg: -45", "turn_deg: -180"), "m.yaml").world.mission[1].value,
                1e-12);
}

TEST(MissionScenario, AtMostMaxLegs) {
  const auto legs = [](std::size_t n) {
    std::string list = "mission: [";
    for (std::size_t i = 0; i < n; ++i)
      list += (i ? ", " : "") + std::string(i % 2 ? "{turn_deg: 10}" : "{straight_m: 0.1}");
    return with("mission:\n  - straight_m: 1.5\n  - turn_deg: -45\n  - {straight_m: 0.5}\n", list + "]\n");
  };
  LONGS_EQUAL(navigation::kMaxLegs, parse_world_scenario(legs(navigation::kMaxLegs), "m.yaml").world.mission.size());
  check_rejected(legs(navigation::kMaxLegs + 1), "mission", "at most " + std::to_string(navigation::kMaxLegs) + " legs",
                 "mission: [");
}

TEST(MissionScenario, EachLegHasExactlyOneKey) {
  check_rejected(with("  - turn_deg: -45", "  - {turn_deg: -45, straight_m: 1}"), "mission[1]", "exactly one",
                 "{turn_deg: -45, straight_m: 1}");
  check_rejected(with("  - turn_deg: -45", "  - {}"), "mission[1]", "exactly one", "  - {}");
  check_rejected(with("  - turn_deg: -45", "  - forward_m: 1"), "mission[1].forward_m", "unknown key", "forward_m: 1");
  check_rejected(with("  - turn_deg: -45", "  - 45"), "mission[1]", "expected a mapping", "  - 45");
}

TEST(MissionScenario, MissionIsANonEmptyList) {
  const std::string legs = "mission:\n  - straight_m: 1.5\n  - turn_deg: -45\n  - {straight_m: 0.5}\n";
  check_rejected(with(legs, "mission: []\n"), "mission", "non-empty list", "mission:");
  check_rejected(with(legs, "mission: {straight_m: 5}\n"), "mission", "non-empty list", "mission:");
}

TEST(MissionScenario, AMissionNeedsHumanoidStart) {
  // No humanoid section: named at the mission (its first leg's line).
  check_rejected(with("humanoid:\n  start: {x_m: 1.2, y_m: 0.0, yaw_deg: 0}\n", ""), "humanoid.start", "missing",
                 "  - straight_m: 1.5");
  // A humanoid section without start: named at the section.
  check_rejected(with("  start: {x_m: 1.2, y_m: 0.0, yaw_deg: 0}", "  walk_speed_m_s: 0.1"), "humanoid.start",
                 "missing", "walk_speed_m_s: 0.1");
}

TEST(MissionScenario, BundledStraight5m) {
  const WorldScenario w = bundled("straight5m");
  LONGS_EQUAL(1, w.world.mission.size());
  CHECK(w.world.mission[0].kind == Kind::kStraight);
  DOUBLES_EQUAL(5.0, w.world.mission[0].value, 1e-12);
  DOUBLES_EQUAL(1.2, w.world.humanoid.start.x_m, 1e-12);
  DOUBLES_EQUAL(0.0, w.world.humanoid.start.y_m, 1e-12);
  DOUBLES_EQUAL(0.0, w.world.humanoid.start.yaw_rad, 1e-12);
  CHECK(w.scenario.robot.path.empty());
  const navigation::MissionPath path = ideal_path(w);
  DOUBLES_EQUAL(6.2, path.end_pose().x_m, 1e-12);
  DOUBLES_EQUAL(0.0, path.end_pose().y_m, 1e-12);
  check_robot_behind_humanoid(w);
  check_floor_covers(w, 1.5, 0.5);
  check_open_loop_drift(w, 0.5);
  check_cameras_and_odometry(w);
}

TEST(MissionScenario, BundledCurve90TurnsCounterClockwise) {
  const WorldScenario w = bundled("curve90");
  LONGS_EQUAL(3, w.world.mission.size());
  CHECK(w.world.mission[0].kind == Kind::kStraight);
  DOUBLES_EQUAL(2.0, w.world.mission[0].value, 1e-12);
  CHECK(w.world.mission[1].kind == Kind::kTurn);
  DOUBLES_EQUAL(kPi / 2, w.world.mission[1].value, 1e-12);
  CHECK(w.world.mission[2].kind == Kind::kStraight);
  DOUBLES_EQUAL(2.0, w.world.mission[2].value, 1e-12);
  // Positive = counter-clockwise: the second leg goes to +y.
  const navigation::MissionPath path = ideal_path(w);
  DOUBLES_EQUAL(3.2, path.end_pose().x_m, 1e-12);
  DOUBLES_EQUAL(2.0, path.end_pose().y_m, 1e-12);
  DOUBLES_EQUAL(kPi / 2, path.end_pose().yaw_rad, 1e-12);
  DOUBLES_EQUAL(4.0, path.length_m(), 1e-12);
  check_robot_behind_humanoid(w);
  check_floor_covers(w, 1.5, 0.5);
  check_open_loop_drift(w, 0.5);
  check_cameras_and_odometry(w);
}
