#include <CppUTest/TestHarness.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>

#include <unistd.h>
#include <opencv2/core.hpp>

#include "calibration_fixtures.hpp"
#include "coopnav/calibration/camera_file.hpp"

using namespace coopnav::calibration;

namespace {
std::string tempPath(const char* name) {
  return std::string("/tmp/coopnav_calib_") + std::to_string(::getpid()) + "_" + name;
}

// The reason read_camera_file gives for `text` (checked to name the file),
// or "" when it reads it.
std::string refusal(const char* name, const std::string& text) {
  const std::string path = tempPath(name);
  {
    std::ofstream f(path, std::ios::binary);
    f << text;
  }
  std::string why;
  try {
    read_camera_file(path);
  } catch (const std::runtime_error& e) {
    why = e.what();
    CHECK(why.find(path) != std::string::npos);
  }
  std::remove(path.c_str());
  return why;
}
}  // namespace

TEST_GROUP(CameraFile){};

TEST(CameraFile, WritesKeysThatOpenCvFileStorageReads) {
  const std::string path = tempPath("camera.yml");
  const auto k = calib_test::truthCamera();
  write_camera_file(path, k, 0.123);
  cv::FileStorage fs(path, cv::FileStorage::READ);
  CHECK(fs.isOpened());
  cv::Mat K, D;
  fs["camera_matrix"] >> K;
  fs["distortion_coefficients"] >> D;
  DOUBLES_EQUAL(k.fx, K.at<double>(0, 0), 0.0);
  DOUBLES_EQUAL(k.fy, K.at<double>(1, 1), 0.0);
  DOUBLES_EQUAL(k.cx, K.at<double>(0, 2), 0.0);
  DOUBLES_EQUAL(k.cy, K.at<double>(1, 2), 0.0);
  LONGS_EQUAL(5, D.total());
  DOUBLES_EQUAL(k.k1, D.at<double>(0), 0.0);
  DOUBLES_EQUAL(k.p2, D.at<double>(3), 0.0);
  LONGS_EQUAL(640, static_cast<int>(fs["image_width"]));
  LONGS_EQUAL(480, static_cast<int>(fs["image_height"]));
  DOUBLES_EQUAL(0.123, static_cast<double>(fs["rms"]), 0.0);
  std::remove(path.c_str());
}

TEST(CameraFile, ReadsBackWhatItWrote) {
  const std::string path = tempPath("roundtrip.yml");
  const auto k = calib_test::truthCamera();
  write_camera_file(path, k, 0.5);
  double rms = 0.0;
  const auto back = read_camera_file(path, &rms);
  DOUBLES_EQUAL(k.fx, back.fx, 0.0);
  DOUBLES_EQUAL(k.k2, back.k2, 0.0);
  LONGS_EQUAL(k.width_px, back.width_px);
  DOUBLES_EQUAL(0.5, rms, 0.0);
  std::remove(path.c_str());
}

TEST(CameraFile, NamesTheMissingKey) {
  const std::string why = refusal("partial.yml", "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n");
  CHECK_TEXT(why.find("camera_matrix") != std::string::npos, why.c_str());
}

// Found by tests/fuzz fuzz_camera_file (inputs in tests/fuzz/corpus/camera_file/regress-*).
TEST(CameraFile, AKeyThatIsNotAMatrixIsRefusedWithTheFileNotAnOpenCvException) {
  const std::string why =
      refusal("not_a_matrix.yml",
              "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
              "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1., 0., "
              "0., 0., 1., 0., 0., 0., 1. ]\n"
              "distortion_coefficients: !!opencv-matrix\n   ro: 1\n");
  CHECK_TEXT(why.find("distortion_coefficients") != std::string::npos, why.c_str());
}

TEST(CameraFile, RowsThatAreNotASmallIntegerAreRefusedBeforeOpenCvAllocates) {
  for (const char* rows : {"turn_done_deg4", "1000000", "-1", "2.5"}) {
    const std::string why =
        refusal("huge_rows.yml", std::string("%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n"
                                             "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   "
                                             "data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]\n"
                                             "distortion_coefficients: !!opencv-matrix\n   rows: ") +
                                     rows + "\n   cols: 1\n   dt: d\n   data: [ 0.1, -0.05, 0., 0. ]\n");
    CHECK_TEXT(why.find("distortion_coefficients is not a matrix") != std::string::npos, why.c_str());
  }
}

// OpenCV's parser throws std::length_error on this text (found by
// fuzz_camera_file); its unclosed '[' is now refused before OpenCV reads it.
TEST(CameraFile, AFileOpenCvsParserThrowsLengthErrorOnIsRefusedWithItsPath) {
  const std::string why = refusal("length_error.yml",
                                  "%YAML:1.0\n---\nimage_width: 160\nk: !!opencv-matrix\n   rows: 3\n   : adat[ "
                                  "1.3%YAML:1.0\n---\nimage_width: 160\n");
  CHECK(!why.empty());
}

TEST(CameraFile, AFileWhoseTopLevelIsNotAMappingIsRefusedWithItsPath) {
  const std::string why = refusal("sequence.yml", "%YAML:1.0\n---\n- 1\n- 2\n");
  CHECK_TEXT(why.find("not a mapping") != std::string::npos, why.c_str());
}

// OpenCV 4.6's parser never returns on this text (found by fuzz_camera_file):
// the reader refuses it before OpenCV sees it, naming the line.
TEST(CameraFile, AFlowCollectionNotClosedIsRefusedBeforeOpenCvsParserSeesIt) {
  const std::string why = refusal("unclosed.yml", "%YAML:1.3\n YM:1\n.[\n-[");
  CHECK_TEXT(why.find(":4: a flow collection") != std::string::npos, why.c_str());
}

TEST(CameraFile, FlowCollectionsNestedDeepOrUnmatchedAreRefusedWithTheirLine) {
  std::string why = refusal("deep.yml", "%YAML:1.0\n---\na: [[[1]]]\n");
  CHECK_TEXT(why.find(":3: flow collections nested deeper than 2") != std::string::npos, why.c_str());
  why = refusal("unmatched.yml", "%YAML:1.0\n---\na: [1}\n");
  CHECK_TEXT(why.find(":3: an unmatched '}'") != std::string::npos, why.c_str());
}

TEST(CameraFile, AFileOver64KiBIsRefusedUnread) {
  const std::string why = refusal("big.yml", "%YAML:1.0\n---\n" + std::string(70000, '#') + "\n");
  CHECK_TEXT(why.find("larger than 65536 bytes") != std::string::npos, why.c_str());
}

// Brackets and quotes in comments and in plain scalars are not flow
// collections: a written file with such a comment still reads.
TEST(CameraFile, BracketsInCommentsAndQuotesDoNotCount) {
  const std::string path = tempPath("comment.yml");
  write_camera_file(path, calib_test::truthCamera(), 0.25);
  {
    std::ofstream f(path, std::ios::app);
    f << "# lab's note: [unclosed {\nnote: \"a [ b\"\n";
  }
  double rms = 0.0;
  const auto back = read_camera_file(path, &rms);
  DOUBLES_EQUAL(calib_test::truthCamera().fx, back.fx, 1e-9);
  DOUBLES_EQUAL(0.25, rms, 1e-12);
  std::remove(path.c_str());
}

TEST(CameraFile, NamesAnUnwritablePath) {
  try {
    write_camera_file("/nonexistent-dir/camera.yml", calib_test::truthCamera(), 0.0);
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("/nonexistent-dir/camera.yml") != std::string::npos);
  }
}
