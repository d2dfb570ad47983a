// The calibration workflow as a lab runs it, on the files each step writes,
// with the built executable:
//   coopnav calibrate --out floor_camera.yml VIEWS...   (Zhang: the intrinsics)
//   camera_floor.calibration: floor_camera.yml          (the configuration points at it)
//   coopnav calibrate-floor --config robot.yaml --pairs  (the floor homography, into the file)
//   coopnav run --config robot.yaml                      (reads it: only the devices are missing here)
// and calibrate-floor's care with the file it edits: comments kept, one line
// changed, a symlink followed, the mode kept, a read-only file refused, an
// invalid configuration refused; images OpenCV cannot search named.
#include <CppUTest/TestHarness.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "coopnav/calibration/camera_file.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/loop/host_config_file.hpp"

#include "temp_files.hpp"

namespace {

using coopnav::test::read_text;
using coopnav::test::TempDir;
using coopnav::test::write_text;

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

struct Run {
  int status = -1;
  std::string out;  // stdout and stderr
};

Run run_coopnav(const TempDir& dir, const std::string& args) {
  const std::string out = dir / "output.txt";
  const std::string cmd = "cd '" + dir.path() + "' && '" + COOPNAV_EXE + "' " + args + " >'" + out + "' 2>&1";
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(out)};
}

std::string replace_once(std::string t, const std::string& from, const std::string& to) {
  const std::size_t pos = t.find(from);
  if (pos == std::string::npos || t.find(from, pos + from.size()) != std::string::npos)
    throw std::logic_error("'" + from + "' not found exactly once");
  return t.replace(pos, from.size(), to);
}

// config/robot.yaml with the IRTrans server on loopback and, in camera_floor,
// the intrinsic keys (width_px ... k3) replaced by `calibration: floor_camera.yml`.
std::string robot_yaml_with_calibration_file() {
  std::string t = read_text(std::string(COOPNAV_CONFIG_DIR) + "/robot.yaml");
  t = replace_once(t, "host: 192.168.1.50", "host: 127.0.0.1");
  std::ostringstream out;
  bool in_floor = false, replaced = false;
  for (const std::string& l : lines_of(t)) {
    if (!l.empty() && l[0] != ' ' && l[0] != '#') in_floor = l.rfind("camera_floor:", 0) == 0;
    bool intrinsic = false;
    for (const char* k : {"width_px:", "height_px:", "fx:", "fy:", "cx:", "cy:", "k1:", "k2:", "p1:", "p2:", "k3:"})
      intrinsic = intrinsic || l.rfind(std::string("  ") + k, 0) == 0;
    if (in_floor && intrinsic) {
      if (!replaced) out << "  calibration: floor_camera.yml   # from coopnav calibrate\n";
      replaced = true;
      continue;
    }
    out << l << "\n";
  }
  if (!replaced) throw std::logic_error("config/robot.yaml: no intrinsic keys in camera_floor");
  return out.str();
}

// Point pairs (u v x y) on a grid of undistorted pixels, mapped to the floor
// by H_floor_image and then moved 0.05 m forward and 0.02 m left: a floor
// calibration that differs from what the mount alone gives. The file holds
// each pixel where the lens `k` shows it (distorted), as a user reads it off a
// raw frame; calibrate-floor undistorts it again.
Eigen::Matrix3d write_pairs(const std::string& path, const Eigen::Matrix3d& H_floor_image,
                            const coopnav::CameraIntrinsics& k) {
  const int width = k.width_px, height = k.height_px;
  coopnav::CameraIntrinsics pinhole = k;
  pinhole.k1 = pinhole.k2 = pinhole.p1 = pinhole.p2 = pinhole.k3 = 0.0;
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = 0.05;
  shift(1, 2) = 0.02;
  const Eigen::Matrix3d truth = shift * H_floor_image;
  std::ofstream out(path);
  out << "# u_px v_px x_m y_m\n";
  out.precision(17);
  for (int i = 1; i <= 4; ++i) {
    for (int j = 1; j <= 3; ++j) {
      const Eigen::Vector2d px(width * i / 5.0, height * (j + 1) / 5.0);
      const Eigen::Vector3d q = truth * Eigen::Vector3d(px.x(), px.y(), 1.0);
      Eigen::Vector2d raw;
      if (!coopnav::project(k, coopnav::unproject(pinhole, px), raw)) throw std::logic_error("pair behind the camera");
      out << raw.x() << " " << raw.y() << " " << q.x() / q.z() << " " << q.y() / q.z() << "\n";
    }
  }
  return truth / truth(2, 2);
}

int count_homography_lines(const std::string& text) {
  int n = 0;
  for (const std::string& l : lines_of(text)) n += l.rfind("  homography:", 0) == 0 ? 1 : 0;
  return n;
}

// One configured workspace: the camera file of calibrated_once(), robot.yaml
// pointing at it, pairs.txt written. `expected` is the homography the pairs
// come from.
// The views rendered and calibrated once for the whole test program (the
// slow part under the sanitizers): the folder holding views/ and
// floor_camera.yml, as the first two steps of the workflow wrote them.
const TempDir& calibrated_once() {
  static const TempDir dir;
  static const bool done = [] {
    Run r = run_coopnav(dir, "calibrate --pattern chessboard:9x6:0.025 --render-views views --views 6");
    if (r.status != 0) throw std::runtime_error("render-views: " + r.out);
    r = run_coopnav(dir, "calibrate --pattern chessboard:9x6:0.025 --out floor_camera.yml views/view_*.png");
    if (r.status != 0) throw std::runtime_error("calibrate: " + r.out);
    return true;
  }();
  (void)done;
  return dir;
}

struct Workspace {
  TempDir dir;
  Eigen::Matrix3d expected;
  Workspace() {
    fs::copy_file(calibrated_once() / "floor_camera.yml", dir / "floor_camera.yml");
    write_text(dir / "robot.yaml", robot_yaml_with_calibration_file());
    const coopnav::loop::HostConfig before = coopnav::loop::load_host_config(dir / "robot.yaml");
    expected = write_pairs(dir / "pairs.txt", before.camera_floor.H_floor_image, before.camera_floor.intrinsics);
  }
};

}  // namespace

TEST_GROUP(CalibrationWorkflow){};

TEST(CalibrationWorkflow, CalibrateThenCalibrateFloorThenRunReadsBoth) {
  Workspace w;
  const coopnav::loop::HostConfig before = coopnav::loop::load_host_config(w.dir / "robot.yaml");
  CHECK_FALSE(before.camera_floor.has_homography);
  // The configuration's intrinsics are the camera file's.
  const coopnav::CameraIntrinsics k = coopnav::calibration::read_camera_file(w.dir / "floor_camera.yml");
  DOUBLES_EQUAL(k.fx, before.camera_floor.intrinsics.fx, 0.0);
  DOUBLES_EQUAL(k.k1, before.camera_floor.intrinsics.k1, 0.0);
  LONGS_EQUAL(640, before.camera_floor.intrinsics.width_px);

  const std::string original = read_text(w.dir / "robot.yaml");
  const Run r = run_coopnav(w.dir, "calibrate-floor --config robot.yaml --pairs pairs.txt");
  LONGS_EQUAL_TEXT(0, r.status, r.out.c_str());
  CHECK(k.k1 != 0.0);  // the calibrated lens is distorted: the raw pixels were undistorted
  STRCMP_CONTAINS("pixels undistorted (homography in undistorted pixels)", r.out.c_str());
  STRCMP_CONTAINS("wrote camera_floor.homography (image px -> robot floor m) to robot.yaml", r.out.c_str());

  // One line added, every other line (comments too) as it was.
  const std::string updated = read_text(w.dir / "robot.yaml");
  const std::vector<std::string> a = lines_of(original), b = lines_of(updated);
  LONGS_EQUAL(a.size() + 1, b.size());
  std::size_t extra = 0;
  for (std::size_t i = 0, j = 0; j < b.size(); ++j) {
    if (i < a.size() && a[i] == b[j]) {
      ++i;
    } else {
      ++extra;
      CHECK_TEXT(b[j].rfind("  homography: [", 0) == 0, b[j].c_str());
    }
  }
  LONGS_EQUAL(1, extra);

  // What `coopnav run` reads: the pairs' homography, image -> floor, h33 = 1.
  const coopnav::loop::HostConfig after = coopnav::loop::load_host_config(w.dir / "robot.yaml");
  CHECK_TRUE(after.camera_floor.has_homography);
  // (to the undistortion's fixed 20 iterations: ~1e-7 px at these pixels)
  const double err = (after.camera_floor.H_floor_image - w.expected).cwiseAbs().maxCoeff();
  CHECK_TEXT(err < 1e-6 * w.expected.cwiseAbs().maxCoeff(), ("homography off by " + std::to_string(err)).c_str());

  // coopnav run gets past the file: what fails here is the hardware only.
  const Run run = run_coopnav(w.dir, "run --config robot.yaml --quiet");
  LONGS_EQUAL_TEXT(2, run.status, run.out.c_str());
  STRCMP_CONTAINS("camera_floor.device '/dev/video0'", run.out.c_str());
  CHECK_TEXT(run.out.find("robot.yaml:") == std::string::npos, run.out.c_str());

  // Again: the line is replaced, not added twice.
  LONGS_EQUAL(0, run_coopnav(w.dir, "calibrate-floor --config robot.yaml --pairs pairs.txt").status);
  LONGS_EQUAL(1, count_homography_lines(read_text(w.dir / "robot.yaml")));
  LONGS_EQUAL(b.size(), lines_of(read_text(w.dir / "robot.yaml")).size());
}

TEST(CalibrationWorkflow, ASymlinkIsFollowedAndTheModeKept) {
  Workspace w;
  fs::permissions(w.dir / "robot.yaml", fs::perms::owner_read | fs::perms::owner_write);
  fs::create_symlink("robot.yaml", w.dir / "link.yaml");
  const Run r = run_coopnav(w.dir, "calibrate-floor --config link.yaml --pairs pairs.txt");
  LONGS_EQUAL_TEXT(0, r.status, r.out.c_str());
  CHECK_TRUE(fs::is_symlink(w.dir / "link.yaml"));
  LONGS_EQUAL(1, count_homography_lines(read_text(w.dir / "robot.yaml")));
  struct stat st {};
  LONGS_EQUAL(0, ::stat((w.dir / "robot.yaml").c_str(), &st));
  LONGS_EQUAL(0600, st.st_mode & 07777);
  // No temporary file left beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(w.dir.path()))
    files += e.path().filename().string().rfind("robot.yaml", 0) == 0;
  LONGS_EQUAL(1, files);
}

TEST(CalibrationWorkflow, AReadOnlyFileIsRefusedAndLeftAlone) {
  Workspace w;
  fs::rename(w.dir / "robot.yaml", w.dir / "readonly.yaml");
  fs::permissions(w.dir / "readonly.yaml", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const std::string before = read_text(w.dir / "readonly.yaml");
  const Run r = run_coopnav(w.dir, "calibrate-floor --config readonly.yaml --pairs pairs.txt");
  LONGS_EQUAL_TEXT(2, r.status, r.out.c_str());
  STRCMP_CONTAINS("readonly.yaml: read-only (mode 0444)", r.out.c_str());
  STRCMP_EQUAL(before.c_str(), read_text(w.dir / "readonly.yaml").c_str());
}

TEST(CalibrationWorkflow, AnInvalidConfigurationIsRefusedAndLeftAlone) {
  Workspace w;
  write_text(w.dir / "bad.yaml", "camera_floor:\n  fx: 1\n");
  const Run r = run_coopnav(w.dir, "calibrate-floor --config bad.yaml --pairs pairs.txt");
  LONGS_EQUAL_TEXT(2, r.status, r.out.c_str());
  STRCMP_CONTAINS("bad.yaml:", r.out.c_str());
  STRCMP_CONTAINS("calibrate-floor updates a valid host configuration", r.out.c_str());
  STRCMP_EQUAL("camera_floor:\n  fx: 1\n", read_text(w.dir / "bad.yaml").c_str());
  // A homography written over several lines cannot be replaced safely: refused.
  std::string multi = read_text(w.dir / "robot.yaml");
  multi = replace_once(multi, "  mount:", "  homography:\n    [1, 0, 0, 0, 1, 0, 0, 0, 1]\n  mount:");
  write_text(w.dir / "robot.yaml", multi);
  const Run m = run_coopnav(w.dir, "calibrate-floor --config robot.yaml --pairs pairs.txt");
  LONGS_EQUAL_TEXT(2, m.status, m.out.c_str());
  STRCMP_CONTAINS("camera_floor.homography spans several lines", m.out.c_str());
  STRCMP_EQUAL(multi.c_str(), read_text(w.dir / "robot.yaml").c_str());
}

// The intrinsics come from the file or from the keys, not both.
TEST(CalibrationWorkflow, ACameraFileAndIntrinsicKeysTogetherAreRefused) {
  Workspace w;
  std::string t = read_text(w.dir / "robot.yaml");
  t = replace_once(t, "  calibration: floor_camera.yml", "  calibration: floor_camera.yml\n  fx: 500");
  try {
    coopnav::loop::parse_host_config(t, w.dir / "robot.yaml");
    FAIL("no error for calibration with fx");
  } catch (const coopnav::ConfigError& e) {
    STRCMP_CONTAINS("key 'camera_floor.fx': given with camera_floor.calibration", e.what());
  }
  t = replace_once(read_text(w.dir / "robot.yaml"), "calibration: floor_camera.yml", "calibration: missing.yml");
  try {
    coopnav::loop::parse_host_config(t, w.dir / "robot.yaml");
    FAIL("no error for a missing camera file");
  } catch (const coopnav::ConfigError& e) {
    STRCMP_CONTAINS("key 'camera_floor.calibration'", e.what());
    STRCMP_CONTAINS("missing.yml", e.what());
  }
}

// An image OpenCV refuses to search (1x1 px) is named with the reason, not
// OpenCV's assertion banner.
TEST(CalibrationWorkflow, ImagesOpenCvCannotSearchAreNamed) {
  Workspace w;
  CHECK_TRUE(cv::imwrite(w.dir / "tiny.png", cv::Mat(1, 1, CV_8UC1, cv::Scalar(0))));
  const Run f = run_coopnav(w.dir,
                            "calibrate-floor --config robot.yaml --image tiny.png --chessboard 7x5:0.04 "
                            "--board-pose 0.4,0,0");
  LONGS_EQUAL_TEXT(1, f.status, f.out.c_str());
  STRCMP_CONTAINS("tiny.png", f.out.c_str());
  CHECK_TEXT(f.out.find("OpenCV(") == std::string::npos, f.out.c_str());
  for (int i = 0; i < 3; ++i) {
    CHECK_TRUE(cv::imwrite(w.dir / ("tiny" + std::to_string(i) + ".png"), cv::Mat(1, 1, CV_8UC1, cv::Scalar(0))));
  }
  const Run c =
      run_coopnav(w.dir, "calibrate --pattern chessboard:9x6:0.025 --out x.yml tiny0.png tiny1.png tiny2.png");
  LONGS_EQUAL_TEXT(1, c.status, c.out.c_str());
  STRCMP_CONTAINS("tiny0.png: pattern not found (OpenCV cannot search this 1x1 px image", c.out.c_str());
  CHECK_TEXT(c.out.find("OpenCV(") == std::string::npos, c.out.c_str());
  // Bad usage is exit 2.
  LONGS_EQUAL(2, run_coopnav(w.dir, "calibrate-floor --config robot.yaml").status);
  LONGS_EQUAL(2, run_coopnav(w.dir, "calibrate --pattern chessboard:9x6:0.025").status);
}
