// trajectory.csv as the runner writes it for `coopnav run` and `coopnav sim`:
// the header, values that read back to the same double, nan for a cycle
// without a marker pose, wrapped degrees, and nothing but whole rows in the
// file at any time (PATH.part while the run goes, renamed at close).
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopnav/common/angles.hpp"
#include "coopnav/runner/trajectory_file.hpp"
#include "temp_files.hpp"

using namespace coopnav;
using coopnav::test::read_text;
using coopnav::test::TempDir;

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (const char c : s) {
    if (c == sep) {
      out.emplace_back();
    } else {
      out.back().push_back(c);
    }
  }
  return out;
}

loop::CycleSnapshot snapshot(std::uint64_t i) {
  loop::CycleSnapshot s;
  s.t_ns = static_cast<std::int64_t>(i) * 20'000'000 + 1;
  s.cycle = i;
  s.robot = {0.1 * static_cast<double>(i) + 1.0 / 3.0, -2.0 / 7.0, deg_to_rad(450.0)};  // 450° -> 90°
  s.humanoid = {1.5, 0.25, deg_to_rad(-30.0)};
  s.humanoid_valid = i % 2 == 0;
  s.humanoid_filtered = {1.25, 0.5, deg_to_rad(-20.0)};
  s.humanoid_filtered_valid = i > 2;
  s.marker_seen_recently = true;
  s.pan_rad = deg_to_rad(10.0);
  s.tilt_rad = deg_to_rad(-20.0);
  s.command = ir::HumanoidCommand::kWalkForward;
  s.follower = navigation::FollowerMode::kFollowing;
  s.phase = navigation::MissionPhase::kStraight;
  s.outcome = i == 9 ? loop::MissionOutcome::kAborted : loop::MissionOutcome::kRunning;
  s.ir_connected = true;
  s.landmarks = 3;
  s.floor_lines = 2;
  s.left_cmd_rad_s = 1.0 / 9.0;
  s.right_cmd_rad_s = -1e-300;
  return s;
}

std::size_t column(std::string_view name, bool with_truth) {
  const std::vector<std::string> h = split(runner::trajectory_header(with_truth), ',');
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h[i] == name) return i;
  FAIL(("no column " + std::string(name)).c_str());
  return 0;
}

}  // namespace

TEST_GROUP(TrajectoryFile){};

TEST(TrajectoryFile, HeaderIsTheDocumentedColumnsAndTheTruthAfterThem) {
  const std::vector<std::string> plain = split(runner::trajectory_header(false), ',');
  const std::vector<std::string> truth = split(runner::trajectory_header(true), ',');
  LONGS_EQUAL(runner::kTrajectoryColumns.size(), plain.size());
  LONGS_EQUAL(runner::kTrajectoryColumns.size() + runner::kTruthColumns.size(), truth.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    STRCMP_EQUAL(std::string(runner::kTrajectoryColumns[i]).c_str(), plain[i].c_str());
    STRCMP_EQUAL(plain[i].c_str(), truth[i].c_str());
  }
  STRCMP_EQUAL("robot_true_x_m", truth[plain.size()].c_str());
}

TEST(TrajectoryFile, ValuesReadBackExactlyAndAnglesAreWrappedDegrees) {
  std::string row;
  const loop::CycleSnapshot s = snapshot(4);
  const runner::CycleTruth truth{{1.0, 2.0, deg_to_rad(-190.0)}, {3.0, 4.0, 0.5}};
  runner::append_trajectory_row(row, s, &truth);
  const std::vector<std::string> f = split(row, ',');
  LONGS_EQUAL(runner::kTrajectoryColumns.size() + runner::kTruthColumns.size(), f.size());
  auto value = [&](std::string_view name) { return std::strtod(f[column(name, true)].c_str(), nullptr); };
  // Exactly the double that was written (shortest round-trip form).
  CHECK(value("robot_est_x_m") == s.robot.x_m);
  CHECK(value("robot_est_y_m") == s.robot.y_m);
  CHECK(value("left_cmd_rad_s") == s.left_cmd_rad_s);
  CHECK(value("right_cmd_rad_s") == s.right_cmd_rad_s);
  CHECK(value("t_s") == static_cast<double>(s.t_ns) * 1e-9);
  CHECK(value("robot_est_yaw_deg") == rad_to_deg(wrap_angle(s.robot.yaw_rad)));
  DOUBLES_EQUAL(90.0, value("robot_est_yaw_deg"), 1e-9);
  DOUBLES_EQUAL(170.0, value("robot_true_yaw_deg"), 1e-9);
  DOUBLES_EQUAL(10.0, value("pan_deg"), 1e-12);
  DOUBLES_EQUAL(-20.0, value("tilt_deg"), 1e-12);
  DOUBLES_EQUAL(4.0, value("cycle"), 0.0);
  DOUBLES_EQUAL(1.0, value("humanoid_est_valid"), 0.0);
  DOUBLES_EQUAL(1.5, value("humanoid_est_x_m"), 0.0);
  DOUBLES_EQUAL(1.25, value("humanoid_filt_x_m"), 0.0);
  DOUBLES_EQUAL(0.5, value("humanoid_filt_y_m"), 0.0);
  DOUBLES_EQUAL(-20.0, value("humanoid_filt_yaw_deg"), 1e-12);
  DOUBLES_EQUAL(static_cast<double>(ir::HumanoidCommand::kWalkForward), value("humanoid_command"), 0.0);
  DOUBLES_EQUAL(std::hypot(s.robot.x_m - 1.0, s.robot.y_m - 2.0), value("robot_est_error_m"), 1e-15);

  // A cycle without a marker pose: the estimate columns are nan, the flag 0.
  row.clear();
  runner::append_trajectory_row(row, snapshot(5), nullptr);
  const std::vector<std::string> g = split(row, ',');
  LONGS_EQUAL(runner::kTrajectoryColumns.size(), g.size());
  STRCMP_EQUAL("0", g[column("humanoid_est_valid", false)].c_str());
  STRCMP_EQUAL("nan", g[column("humanoid_est_x_m", false)].c_str());
  STRCMP_EQUAL("nan", g[column("humanoid_est_yaw_deg", false)].c_str());
  // Before the filter's first pose its columns are nan.
  row.clear();
  runner::append_trajectory_row(row, snapshot(1), nullptr);
  const std::vector<std::string> h = split(row, ',');
  STRCMP_EQUAL("nan", h[column("humanoid_filt_x_m", false)].c_str());
  STRCMP_EQUAL("nan", h[column("humanoid_filt_yaw_deg", false)].c_str());
}

TEST(TrajectoryFile, RowsLiveInThePartFileUntilCloseRenamesIt) {
  const TempDir dir;
  const std::string path = dir / "trajectory.csv";
  runner::TrajectoryFile f(path, false);
  CHECK_TRUE(std::filesystem::exists(path + ".part"));
  CHECK_FALSE(std::filesystem::exists(path));
  for (std::uint64_t i = 0; i < 10; ++i) f.add(snapshot(i));
  LONGS_EQUAL(10, f.rows());
  f.close();
  CHECK_FALSE(std::filesystem::exists(path + ".part"));
  const std::vector<std::string> lines = split(read_text(path), '\n');
  LONGS_EQUAL(12, lines.size());  // header, 10 rows, the empty text after the last line break
  STRCMP_EQUAL(runner::trajectory_header(false).c_str(), lines[0].c_str());
  STRCMP_EQUAL("", lines.back().c_str());
  STRCMP_EQUAL("2", split(lines[10], ',')[column("outcome", false)].c_str());  // the aborted cycle 9
}

TEST(TrajectoryFile, RowsReachTheDiskOnceASecondInWholeRows) {
  const TempDir dir;
  const std::string part = dir / "t.csv.part";
  {
    runner::TrajectoryFile f(dir / "t.csv", false);
    const std::string header = read_text(part);
    STRCMP_EQUAL((runner::trajectory_header(false) + "\n").c_str(), header.c_str());
    f.flush_due(0);
    f.add(snapshot(0));
    f.add(snapshot(1));
    f.flush_due(999'999'999);  // under a second: still buffered
    STRCMP_EQUAL(header.c_str(), read_text(part).c_str());
    f.flush_due(1'000'000'000);
    const std::string after = read_text(part);
    LONGS_EQUAL(3, split(after, '\n').size() - 1);
    CHECK(after.back() == '\n');
    f.add(snapshot(2));
    // Gone without close() (as after a crash of the writer): the part file
    // holds whole rows only, and the rows written so far.
  }
  const std::vector<std::string> lines = split(read_text(part), '\n');
  STRCMP_EQUAL("", lines.back().c_str());
  for (std::size_t i = 1; i + 1 < lines.size(); ++i)
    LONGS_EQUAL(runner::kTrajectoryColumns.size(), split(lines[i], ',').size());
  CHECK_FALSE(std::filesystem::exists(dir / "t.csv"));
}

TEST(TrajectoryFile, AFileThatCannotBeWrittenIsNamedAndTruthMustMatchTheHeader) {
  const TempDir dir;
  const std::string bad = dir / "no_such_folder/trajectory.csv";
  try {
    runner::TrajectoryFile f(bad, false);
    FAIL("no exception for a folder that does not exist");
  } catch (const std::runtime_error& e) {
    STRCMP_CONTAINS("no_such_folder/trajectory.csv.part", e.what());
  }
  runner::TrajectoryFile f(dir / "t.csv", true);
  CHECK_THROWS(std::logic_error, f.add(snapshot(0)));
}
