#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/telemetry/mission_report.hpp"
#include "strict_json.hpp"

namespace fs = std::filesystem;
using coopnav::deg_to_rad;
using coopnav::test::JsonValue;
using coopnav::test::parse_json;
using namespace coopnav::telemetry;

namespace {

constexpr int kSamples = 501;       // 50 s at 10 Hz
constexpr int kInvalidFirst = 100;  // humanoid marker lost for samples 100..149
constexpr int kInvalidLast = 149;
constexpr double kOffsetX_m = 20.0;  // far from the origin: the top view must follow the data
constexpr double kOffsetY_m = 10.0;

// A straight 5 m mission along +y, the robot 1 m behind the humanoid, floor lines every metre.
MissionRecord synthetic_record() {
  MissionRecord r;
  for (int i = 0; i < kSamples; ++i) {
    const double t = 0.1 * i, s = 5.0 * i / (kSamples - 1);
    MissionSample m;
    m.t_s = t;
    m.humanoid_true = {kOffsetX_m + 0.05 * std::sin(t), kOffsetY_m + s, deg_to_rad(90.0) + 0.02 * std::sin(t)};
    m.humanoid_estimate = {m.humanoid_true.x_m + 0.01, m.humanoid_true.y_m - 0.01, m.humanoid_true.yaw_rad + 0.01};
    m.humanoid_estimate_valid = i < kInvalidFirst || i > kInvalidLast;
    // Beside the humanoid's line (so neither path hides the other), 1 m behind.
    m.robot_true = {kOffsetX_m + 0.3, kOffsetY_m + s - 1.0, deg_to_rad(90.0) + 2.0 * coopnav::kPi};  // 450° = 90°
    m.robot_estimate = {kOffsetX_m + 0.33, kOffsetY_m + s - 1.04, deg_to_rad(90.5)};
    m.pan_rad = deg_to_rad(10.0);
    m.humanoid_command = i % 3;
    m.follower_mode = 1;
    m.mission_phase = i < kSamples / 2 ? 0 : 1;
    m.landmarks = i / 100;
    r.samples.push_back(m);
  }
  r.ideal_path = {{kOffsetX_m, kOffsetY_m, deg_to_rad(90.0)}, {kOffsetX_m, kOffsetY_m + 5.0, deg_to_rad(90.0)}};
  for (int k = 0; k < 8; ++k) {
    LineComparison l;
    l.true_rho_m = k < 4 ? kOffsetY_m - 1.0 + 2.0 * k : kOffsetX_m - 2.0 + (k - 4);  // y = const, x = const
    l.true_alpha_rad = k < 4 ? deg_to_rad(90.0) : 0.0;
    l.found = k != 7;
    l.estimate_rho_m = l.true_rho_m + 0.01;
    l.estimate_alpha_rad = l.true_alpha_rad + deg_to_rad(0.5);
    r.lines.push_back(l);
  }
  MissionSummary& s = r.summary;
  s.scenario = "straight5m";
  s.seed = 7;
  s.mission_completed = true;
  s.humanoid_max_lateral_deviation_m = 0.0625;
  s.humanoid_final_position_error_m = 0.03125;
  s.humanoid_final_heading_error_deg = 1.5;
  s.humanoid_open_loop_drift_hint_m = 0.5;
  s.marker_lost_max_s = 5.0;
  s.marker_lost_total_s = 5.25;
  s.ir_commands_sent = 1234;
  s.max_rho_error_m = 0.01;
  s.max_alpha_error_deg = 0.5;
  s.landmarks = 7;
  s.duration_s = 50.0;
  s.loop = {20.0, 110.0, 420.5, 800.0, 950.25, 130.0, 35.0, 60.0, 2500, 3, 1};
  s.loop.exec_cpu_p50_us = 90.0;
  s.loop.exec_cpu_p99_us = 300.25;
  s.loop.exec_cpu_max_us = 700.5;
  s.loop.wall_cycles_over_period = 4;
  return r;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = s.find(sep, start);
    if (end == std::string::npos) {
      out.push_back(s.substr(start));
      return out;
    }
    out.push_back(s.substr(start, end - start));
    start = end + sep.size();
  }
}

double number_at(const JsonValue& v, const char* key) {
  const JsonValue& x = v.at(key);
  CHECK_TEXT(x.kind == JsonValue::Kind::kNumber, key);
  return x.number;
}

// Pixels within `tolerance` of a colour in every channel (0 = exactly it; thin anti-aliased lines blend).
int count_colour(const cv::Mat& img, const cv::Scalar& bgr, int tolerance = 0) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      bool near = true;
      for (int c = 0; c < 3; ++c) near = near && std::abs(p[c] - static_cast<int>(bgr[c])) <= tolerance;
      n += near ? 1 : 0;
    }
  return n;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("coopnav_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST_GROUP(StrictJson){};

TEST(StrictJson, ReadsValidDocumentsAndRejectsWhatTheRfcRejects) {
  const JsonValue v = parse_json(R"({"a": [1, -2.5e3, true, null], "b": {"c": "x\"y"}})");
  DOUBLES_EQUAL(-2500.0, v.at("a").items[1].number, 0.0);
  STRCMP_EQUAL("x\"y", v.at("b").at("c").text.c_str());
  CHECK_THROWS(std::runtime_error, parse_json("[NaN]"));
  CHECK_THROWS(std::runtime_error, parse_json("[Infinity]"));
  CHECK_THROWS(std::runtime_error, parse_json("[1,]"));
  CHECK_THROWS(std::runtime_error, parse_json("[01]"));
  CHECK_THROWS(std::runtime_error, parse_json("{\"a\":1} x"));
  CHECK_THROWS(std::runtime_error, parse_json("{\"a\" 1}"));
}

TEST_GROUP(MissionReport) {
  fs::path dir;
  void setup() override { dir = fresh_dir("mission_report"); }
  void teardown() override { fs::remove_all(dir); }
};

TEST(MissionReport, WritesEveryNamedFileIntoANewNestedFolder) {
  const fs::path out = dir / "nested" / "run1";
  write_mission_report(synthetic_record(), out.string());
  const std::vector<std::string> expected = {"summary.json",       "trajectory.csv",        "top_view.png",
                                             "robot_xy_theta.png", "humanoid_xy_theta.png", "slam_map.png"};
  const std::vector<std::string> names = mission_report_files();
  LONGS_EQUAL(expected.size(), names.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    STRCMP_EQUAL(expected[i].c_str(), names[i].c_str());
    CHECK_TEXT(fs::is_regular_file(out / names[i]), names[i].c_str());
    CHECK_TEXT(fs::file_size(out / names[i]) > 100, names[i].c_str());
  }
}

TEST(MissionReport, SummaryJsonHasTheIssueKeysWithTheRecordedValues) {
  write_mission_report(synthetic_record(), dir.string());
  const JsonValue s = parse_json(read_file(dir / "summary.json"));
  CHECK(s.at("mission_completed").kind == JsonValue::Kind::kBool);
  CHECK(s.at("mission_completed").boolean);
  STRCMP_EQUAL("straight5m", s.at("scenario").text.c_str());
  STRCMP_EQUAL("", s.at("abort_reason").text.c_str());
  DOUBLES_EQUAL(7.0, number_at(s, "seed"), 0.0);
  DOUBLES_EQUAL(0.0625, number_at(s, "humanoid_max_lateral_deviation_m"), 0.0);
  DOUBLES_EQUAL(0.03125, number_at(s, "humanoid_final_position_error_m"), 0.0);
  DOUBLES_EQUAL(1.5, number_at(s, "humanoid_final_heading_error_deg"), 0.0);
  DOUBLES_EQUAL(0.5, number_at(s, "humanoid_open_loop_drift_hint_m"), 0.0);
  DOUBLES_EQUAL(5.0, number_at(s, "marker_lost_max_s"), 0.0);
  DOUBLES_EQUAL(5.25, number_at(s, "marker_lost_total_s"), 0.0);
  DOUBLES_EQUAL(1234.0, number_at(s, "ir_commands_sent"), 0.0);
  DOUBLES_EQUAL(0.01, number_at(s, "max_rho_error_m"), 0.0);
  DOUBLES_EQUAL(0.5, number_at(s, "max_alpha_error_deg"), 0.0);
  DOUBLES_EQUAL(7.0, number_at(s, "landmarks"), 0.0);
  DOUBLES_EQUAL(50.0, number_at(s, "duration_s"), 0.0);
  DOUBLES_EQUAL(kSamples, number_at(s, "samples"), 0.0);
  const JsonValue& loop = s.at("loop");
  DOUBLES_EQUAL(20.0, number_at(loop, "period_ms"), 0.0);
  DOUBLES_EQUAL(110.0, number_at(loop, "exec_p50_us"), 0.0);
  DOUBLES_EQUAL(420.5, number_at(loop, "exec_p99_us"), 0.0);
  DOUBLES_EQUAL(800.0, number_at(loop, "exec_p999_us"), 0.0);
  DOUBLES_EQUAL(950.25, number_at(loop, "exec_max_us"), 0.0);
  DOUBLES_EQUAL(130.0, number_at(loop, "exec_mean_us"), 0.0);
  DOUBLES_EQUAL(35.0, number_at(loop, "wakeup_p99_us"), 0.0);
  DOUBLES_EQUAL(60.0, number_at(loop, "wakeup_max_us"), 0.0);
  DOUBLES_EQUAL(2500.0, number_at(loop, "cycles"), 0.0);
  DOUBLES_EQUAL(3.0, number_at(loop, "overruns"), 0.0);
  DOUBLES_EQUAL(1.0, number_at(loop, "missed_cycles"), 0.0);
  DOUBLES_EQUAL(4.0, number_at(loop, "wall_cycles_over_period"), 0.0);
  DOUBLES_EQUAL(90.0, number_at(loop, "exec_cpu_p50_us"), 0.0);
  DOUBLES_EQUAL(300.25, number_at(loop, "exec_cpu_p99_us"), 0.0);
  DOUBLES_EQUAL(700.5, number_at(loop, "exec_cpu_max_us"), 0.0);
}

TEST(MissionReport, NonFiniteSummaryNumbersAreJsonNull) {
  MissionSummary s = synthetic_record().summary;
  s.mission_completed = false;
  s.abort_reason = "wheel board \"L\" silent";
  s.max_rho_error_m = std::numeric_limits<double>::quiet_NaN();
  s.loop.exec_max_us = std::numeric_limits<double>::infinity();
  const JsonValue v = parse_json(mission_summary_json(s, 0));
  CHECK(v.at("max_rho_error_m").kind == JsonValue::Kind::kNull);
  CHECK(v.at("loop").at("exec_max_us").kind == JsonValue::Kind::kNull);
  CHECK_FALSE(v.at("mission_completed").boolean);
  STRCMP_EQUAL("wheel board \"L\" silent", v.at("abort_reason").text.c_str());
}

TEST(MissionReport, TrajectoryCsvHasTheHeaderAndOneParsableRowPerSample) {
  const MissionRecord record = synthetic_record();
  write_mission_report(record, dir.string());
  std::vector<std::string> lines = split(read_file(dir / "trajectory.csv"), "\r\n");
  STRCMP_EQUAL("", lines.back().c_str());  // the file ends with a line break
  lines.pop_back();
  LONGS_EQUAL(kSamples + 1, lines.size());
  const std::vector<std::string> header = split(lines[0], ",");
  LONGS_EQUAL(kTrajectoryColumns.size(), header.size());
  for (std::size_t c = 0; c < header.size(); ++c)
    STRCMP_EQUAL(std::string(kTrajectoryColumns[c]).c_str(), header[c].c_str());
  STRCMP_EQUAL("t_s", header[0].c_str());

  const auto field = [&](int row, int column) {
    return split(lines[static_cast<std::size_t>(row) + 1], ",")[static_cast<std::size_t>(column)];
  };
  const auto value = [&](int row, int column) { return std::strtod(field(row, column).c_str(), nullptr); };
  for (const int i : {0, 37, kInvalidFirst, kSamples - 1}) {
    const MissionSample& m = record.samples[static_cast<std::size_t>(i)];
    LONGS_EQUAL(kTrajectoryColumns.size(), split(lines[static_cast<std::size_t>(i) + 1], ",").size());
    DOUBLES_EQUAL(m.t_s, value(i, 0), 1e-9);
    DOUBLES_EQUAL(m.robot_true.x_m, value(i, 1), 1e-8);
    DOUBLES_EQUAL(m.robot_true.y_m, value(i, 2), 1e-8);
    DOUBLES_EQUAL(90.0, value(i, 3), 1e-7);  // 450° wrapped
    DOUBLES_EQUAL(m.robot_estimate.y_m, value(i, 5), 1e-8);
    DOUBLES_EQUAL(90.5, value(i, 6), 1e-7);
    DOUBLES_EQUAL(m.humanoid_true.x_m, value(i, 7), 1e-8);
    DOUBLES_EQUAL(10.0, value(i, 14), 1e-7);  // pan_deg
    DOUBLES_EQUAL(i % 3, value(i, 15), 0.0);
    DOUBLES_EQUAL(i / 100, value(i, 18), 0.0);
    DOUBLES_EQUAL(0.05, value(i, 19), 1e-9);
  }
  DOUBLES_EQUAL(1.0, value(37, 10), 0.0);
  DOUBLES_EQUAL(record.samples[37].humanoid_estimate.x_m, value(37, 11), 1e-8);
  DOUBLES_EQUAL(0.0, value(kInvalidFirst, 10), 0.0);
  STRCMP_EQUAL("nan", field(kInvalidFirst, 11).c_str());
  STRCMP_EQUAL("nan", field(kInvalidFirst, 13).c_str());
}

TEST(MissionReport, TopViewFollowsTheDataAndShowsBothTruePaths) {
  write_mission_report(synthetic_record(), dir.string());
  const cv::Mat img = cv::imread((dir / "top_view.png").string());
  CHECK(!img.empty());
  // 5 m tall, ~0.1 m wide data: the height bound (760 px + margins) sets the scale.
  CHECK(img.rows >= 700 && img.rows <= 900);
  CHECK(img.cols >= 500 && img.cols <= 1300);
  // Each true path is ~5 m at ≥ 100 px/m, drawn 3 px wide: well over 1000 pixels of its exact colour.
  CHECK(count_colour(img, mission_colours::kRobotTrue) > 1000);
  CHECK(count_colour(img, mission_colours::kHumanoidTrue) > 1000);
  CHECK(count_colour(img, mission_colours::kFloorLine, 40) > 200);
}

TEST(MissionReport, TimePlotsStackThreePanelsWithTrueAndEstimatedSeries) {
  write_mission_report(synthetic_record(), dir.string());
  for (const char* name : {"robot_xy_theta.png", "humanoid_xy_theta.png"}) {
    const cv::Mat img = cv::imread((dir / name).string());
    LONGS_EQUAL_TEXT(1000, img.cols, name);
    LONGS_EQUAL_TEXT(750, img.rows, name);
    const bool robot = std::string(name) == "robot_xy_theta.png";
    for (int panel = 0; panel < 3; ++panel) {
      const cv::Mat third = img(cv::Rect(0, 250 * panel, img.cols, 250));
      CHECK_TEXT(count_colour(third, robot ? mission_colours::kRobotTrue : mission_colours::kHumanoidTrue) > 300, name);
      CHECK_TEXT(
          count_colour(third, robot ? mission_colours::kRobotEstimate : mission_colours::kHumanoidEstimate, 40) > 100,
          name);
    }
  }
}

TEST(MissionReport, SlamMapShowsTheTrueLinesAndTheLandmarks) {
  write_mission_report(synthetic_record(), dir.string());
  const cv::Mat img = cv::imread((dir / "slam_map.png").string());
  CHECK(!img.empty());
  CHECK(count_colour(img, mission_colours::kTrueLine) > 500);
  CHECK(count_colour(img, mission_colours::kLandmark, 40) > 200);
}

TEST(MissionReport, ADivergedEstimateDoesNotTakeOverTheTopView) {
  write_mission_report(synthetic_record(), (dir / "normal").string());
  MissionRecord wild = synthetic_record();
  wild.samples[200].robot_estimate = {1.0e9, -1.0e9, 0.0};
  wild.samples[201].robot_estimate.x_m = std::numeric_limits<double>::quiet_NaN();
  wild.samples[300].humanoid_estimate.y_m = std::numeric_limits<double>::infinity();
  wild.lines[0].estimate_rho_m = std::numeric_limits<double>::quiet_NaN();
  write_mission_report(wild, (dir / "wild").string());
  const cv::Mat normal = cv::imread((dir / "normal" / "top_view.png").string());
  const cv::Mat img = cv::imread((dir / "wild" / "top_view.png").string());
  // The view grows by at most 5 m beyond the ground truth (plus margin), so the true paths stay long lines.
  CHECK(img.cols <= 1300 && img.rows <= 900);
  CHECK(count_colour(img, mission_colours::kHumanoidTrue) > count_colour(normal, mission_colours::kHumanoidTrue) / 4);
  CHECK(count_colour(img, mission_colours::kRobotTrue) > 300);
  CHECK(!cv::imread((dir / "wild" / "robot_xy_theta.png").string()).empty());
  CHECK(!cv::imread((dir / "wild" / "slam_map.png").string()).empty());
}

TEST(MissionReport, AnEmptyRecordStillGivesValidFiles) {
  MissionRecord empty;
  write_mission_report(empty, dir.string());
  const JsonValue s = parse_json(read_file(dir / "summary.json"));
  DOUBLES_EQUAL(0.0, number_at(s, "samples"), 0.0);
  const std::vector<std::string> lines = split(read_file(dir / "trajectory.csv"), "\r\n");
  LONGS_EQUAL(2, lines.size());  // header and the empty text after its line break
  for (const char* name : {"top_view.png", "robot_xy_theta.png", "humanoid_xy_theta.png", "slam_map.png"})
    CHECK_TEXT(!cv::imread((dir / name).string()).empty(), name);
}

TEST(MissionReport, AFolderThatCannotBeCreatedIsNamedInTheError) {
  fs::create_directories(dir);
  std::ofstream(dir / "a_file") << "x";
  const std::string bad = (dir / "a_file" / "out").string();
  try {
    write_mission_report(synthetic_record(), bad);
    FAIL("no exception for an output folder below a regular file");
  } catch (const std::runtime_error& e) {
    CHECK_TEXT(std::string(e.what()).find(bad) != std::string::npos, e.what());
  }
  const std::string file_as_dir = (dir / "a_file").string();
  CHECK_THROWS(std::runtime_error, write_mission_report(synthetic_record(), file_as_dir));
}
