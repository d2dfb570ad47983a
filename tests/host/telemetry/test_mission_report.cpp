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
  s.loop.exec_cpu_p50_us = 90.0;
  s.loop.exec_cpu_p99_us = 300.25;
  s.loop.exec_cpu_max_us = 700.5;
  s.loop.wall_cycles_over_period = 4;
  return r;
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
  write_mission_plots(synthetic_record(), out.string());
  const std::vector<std::string> expected = {"top_view.png", "robot_xy_theta.png", "humanoid_xy_theta.png",
                                             "slam_map.png"};
  const std::vector<std::string> names = mission_plot_files();
  LONGS_EQUAL(expected.size(), names.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    STRCMP_EQUAL(expected[i].c_str(), names[i].c_str());
    CHECK_TEXT(fs::is_regular_file(out / names[i]), names[i].c_str());
    CHECK_TEXT(fs::file_size(out / names[i]) > 100, names[i].c_str());
  }
}

TEST(MissionReport, TopViewFollowsTheDataAndShowsBothTruePaths) {
  write_mission_plots(synthetic_record(), dir.string());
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

TEST(MissionReport, TimePlotsStackFourPanelsWithTrueAndEstimatedSeries) {
  write_mission_plots(synthetic_record(), dir.string());
  for (const char* name : {"robot_xy_theta.png", "humanoid_xy_theta.png"}) {
    const cv::Mat img = cv::imread((dir / name).string());
    LONGS_EQUAL_TEXT(1000, img.cols, name);
    LONGS_EQUAL_TEXT(1000, img.rows, name);  // x, y, θ unwrapped, θ wrapped to (−180°, 180°]
    const bool robot = std::string(name) == "robot_xy_theta.png";
    for (int panel = 0; panel < 4; ++panel) {
      const cv::Mat third = img(cv::Rect(0, 250 * panel, img.cols, 250));
      CHECK_TEXT(count_colour(third, robot ? mission_colours::kRobotTrue : mission_colours::kHumanoidTrue) > 300, name);
      CHECK_TEXT(
          count_colour(third, robot ? mission_colours::kRobotEstimate : mission_colours::kHumanoidEstimate, 40) > 100,
          name);
    }
  }
}

TEST(MissionReport, SlamMapShowsTheTrueLinesAndTheLandmarks) {
  write_mission_plots(synthetic_record(), dir.string());
  const cv::Mat img = cv::imread((dir / "slam_map.png").string());
  CHECK(!img.empty());
  CHECK(count_colour(img, mission_colours::kTrueLine) > 500);
  CHECK(count_colour(img, mission_colours::kLandmark, 40) > 200);
}

TEST(MissionReport, ADivergedEstimateDoesNotTakeOverTheTopView) {
  write_mission_plots(synthetic_record(), (dir / "normal").string());
  MissionRecord wild = synthetic_record();
  wild.samples[200].robot_estimate = {1.0e9, -1.0e9, 0.0};
  wild.samples[201].robot_estimate.x_m = std::numeric_limits<double>::quiet_NaN();
  wild.samples[300].humanoid_estimate.y_m = std::numeric_limits<double>::infinity();
  wild.lines[0].estimate_rho_m = std::numeric_limits<double>::quiet_NaN();
  write_mission_plots(wild, (dir / "wild").string());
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
  write_mission_plots(empty, dir.string());
  for (const char* name : {"top_view.png", "robot_xy_theta.png", "humanoid_xy_theta.png", "slam_map.png"})
    CHECK_TEXT(!cv::imread((dir / name).string()).empty(), name);
}

TEST(MissionReport, AFolderThatCannotBeCreatedIsNamedInTheError) {
  fs::create_directories(dir);
  std::ofstream(dir / "a_file") << "x";
  const std::string bad = (dir / "a_file" / "out").string();
  try {
    write_mission_plots(synthetic_record(), bad);
    FAIL("no exception for an output folder below a regular file");
  } catch (const std::runtime_error& e) {
    CHECK_TEXT(std::string(e.what()).find(bad) != std::string::npos, e.what());
  }
  const std::string file_as_dir = (dir / "a_file").string();
  CHECK_THROWS(std::runtime_error, write_mission_plots(synthetic_record(), file_as_dir));
}
