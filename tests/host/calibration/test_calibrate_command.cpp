// End to end: `coopnav calibrate` (host/app/cmd_calibrate.cpp, run in-process
// through the command registry) on rendered views written to a temp dir, the
// YAML read back with cv::FileStorage.
#include <CppUTest/TestHarness.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "command.hpp"

namespace fs = std::filesystem;

namespace {

int runCalibrate(std::vector<std::string> args) {
  args.insert(args.begin(), "calibrate");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  const coopnav::app::Command* c = coopnav::app::find_command("calibrate");
  CHECK(c != nullptr);
  return c->main(static_cast<int>(argv.size()), argv.data());
}

std::string runExpectingError(std::vector<std::string> args) {
  try {
    runCalibrate(std::move(args));
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  FAIL("no error");
  return {};
}

// Views are rendered once for all tests (rendering dominates the run time).
const fs::path& viewDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("coopnav_calibrate_" + std::to_string(::getpid()));
    fs::create_directories(d);
    if (runCalibrate({"--pattern", "lines:9x9:0.02", "--render-views", d.string(), "--views", "3"}) != 0) {
      throw std::runtime_error("rendering failed");
    }
    return d;
  }();
  return dir;
}

std::vector<std::string> renderedViews() {
  std::vector<std::string> v;
  for (int i = 0; i < 3; ++i) v.push_back((viewDir() / ("view_0" + std::to_string(i) + ".png")).string());
  return v;
}

}  // namespace

TEST_GROUP(CalibrateCommand){};

TEST(CalibrateCommand, WritesACalibrationThatFileStorageReadsBack) {
  const std::string out = (viewDir() / "camera.yml").string();
  std::vector<std::string> args{"--pattern", "lines:9x9:0.02", "--out", out};
  for (const auto& v : renderedViews()) args.push_back(v);
  LONGS_EQUAL(0, runCalibrate(args));

  cv::FileStorage result(out, cv::FileStorage::READ), truth((viewDir() / "truth.yml").string(), cv::FileStorage::READ);
  CHECK(result.isOpened());
  CHECK(truth.isOpened());
  cv::Mat K, D, K_truth;
  result["camera_matrix"] >> K;
  result["distortion_coefficients"] >> D;
  truth["camera_matrix"] >> K_truth;
  LONGS_EQUAL(640, static_cast<int>(result["image_width"]));
  LONGS_EQUAL(480, static_cast<int>(result["image_height"]));
  LONGS_EQUAL(5, D.total());
  const double rms = static_cast<double>(result["rms"]);
  CHECK(rms > 0.0 && rms < 0.2);
  for (const auto& [r, c] : {std::pair{0, 0}, {1, 1}, {0, 2}, {1, 2}}) {
    DOUBLES_EQUAL(K_truth.at<double>(r, c), K.at<double>(r, c), 0.01 * K_truth.at<double>(r, c));
  }
}

TEST(CalibrateCommand, NamesTheImagesWhereThePatternWasNotFound) {
  const std::string blank = (viewDir() / "blank.png").string();
  cv::imwrite(blank, cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  const auto views = renderedViews();
  const std::string msg = runExpectingError(
      {"--pattern", "lines:9x9:0.02", "--out", (viewDir() / "x.yml").string(), views[0], views[1], blank});
  CHECK_TEXT(msg.find("only 2 usable view") != std::string::npos, msg.c_str());
  CHECK_TEXT(msg.find("blank.png") != std::string::npos, msg.c_str());
}

TEST(CalibrateCommand, RefusesUnreadableFilesByName) {
  const std::string msg =
      runExpectingError({"--pattern", "lines:9x9:0.02", "--out", "x.yml", renderedViews()[0], "/no/such/view.png"});
  CHECK_TEXT(msg.find("/no/such/view.png") != std::string::npos, msg.c_str());
}

TEST(CalibrateCommand, RefusesNearParallelViews) {
  // The same view three times: the pattern planes are parallel.
  const auto v = renderedViews();
  const std::string msg =
      runExpectingError({"--pattern", "lines:9x9:0.02", "--out", (viewDir() / "x.yml").string(), v[0], v[0], v[0]});
  CHECK_TEXT(msg.find("parallel") != std::string::npos, msg.c_str());
}

TEST(CalibrateCommand, RejectsAMalformedPatternSpec) {
  const std::string msg = runExpectingError({"--pattern", "lines:9by9", "--out", "x.yml", "a.png"});
  CHECK_TEXT(msg.find("lines:COLSxROWS:SPACING_M") != std::string::npos, msg.c_str());
}

TEST(CalibrateCommand, HelpExitsCleanly) { LONGS_EQUAL(0, runCalibrate({"--help"})); }
