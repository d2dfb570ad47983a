// coopnav calibrate-floor — the floor camera's homography A (Eq. 3.28, a33 = 1
// of footnote 7) from image <-> floor point pairs or from an image of a
// chessboard lying on the floor at a known pose, written into a robot
// host configuration as camera_floor.homography (its inverse, image px ->
// robot floor m, h33 = 1, the key coopnav run reads). Start-up tool, not
// real-time.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/LU>

#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/common/file_replace.hpp"
#include "coopnav/common/yaml_file.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/vision/floor_calibration.hpp"
#include "coopnav/vision/undistort_map.hpp"

namespace {

using namespace coopnav;
using namespace coopnav::vision;

void print_help() {
  std::printf(
      "usage: coopnav calibrate-floor --config ROBOT.yaml --pairs FILE [--dry-run]\n"
      "       coopnav calibrate-floor --config ROBOT.yaml --image IMAGE --chessboard COLSxROWS:SQUARE_M\n"
      "                               --board-pose X_M,Y_M,YAW_DEG [--reverse-corners] [--dry-run]\n\n"
      "Computes the floor camera's homography A of Eq. 3.28, s [u v 1]' = A [x y 1]' (floor point\n"
      "(x, y) in metres in the ROBOT frame: x forward, y left, origin on the floor between the\n"
      "wheels; pixel (u, v) = (column, row)), by the normalised DLT with a33 = 1,\n"
      "and writes its inverse, image px -> robot floor m scaled to h33 = 1, into ROBOT.yaml as\n"
      "camera_floor.homography: 9 numbers on one line, the key `coopnav run` reads. Only that line\n"
      "changes (it is added after camera_floor.mount when absent); comments and the rest of the\n"
      "file are kept. ROBOT.yaml must be a valid host configuration before and after, or nothing\n"
      "is written. A symlink is followed (its target is updated); the file's mode is kept; the new\n"
      "text is written to a temporary file beside it and renamed over it. A file you cannot write\n"
      "is refused. Prints A, its inverse, the number of pairs and the RMS / max reprojection error.\n"
      "Exit 1 with a message on unreadable input, fewer than 4 pairs, degenerate (collinear)\n"
      "points, or a chessboard that is not found; 2 on bad usage or an invalid configuration.\n\n"
      "  --config ROBOT.yaml     host configuration to update (e.g. config/robot.yaml)\n"
      "  --pairs FILE            point pairs, one per line: u_px v_px x_m y_m (spaces, tabs or\n"
      "                          commas; '#' starts a comment; blank lines ignored); >= 4 pairs,\n"
      "                          no 3 of 4 on one line\n"
      "  --image IMAGE           image from the floor camera of a chessboard lying on the floor\n"
      "  --chessboard C x R:S    the board: C x R INNER corners, squares of S metres (e.g. 7x5:0.04)\n"
      "  --board-pose X,Y,YAW    where the board lies, in the robot frame: its first corner (as\n"
      "                          OpenCV reports it; its pixel is printed, check it) at (X, Y) m,\n"
      "                          its row of COLS corners along YAW degrees CCW from the robot's x\n"
      "                          axis, its ROWS direction 90 degrees CCW from that\n"
      "  --reverse-corners       OpenCV started at the diagonally opposite corner: turn the corner\n"
      "                          order by 180 degrees\n"
      "  --dry-run               compute and print, do not write the file\n"
      "  --help                  this text\n");
}

struct Arguments {
  std::string config_path, pairs_path, image_path;
  ChessboardOnFloor board;
  bool have_board = false, have_pose = false, dry_run = false;
};

double parse_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw app::UsageError(what + ": '" + text + "' is not a number");
  return v;
}

void parse_chessboard(const std::string& spec, ChessboardOnFloor& b) {
  const auto x = spec.find('x'), colon = spec.find(':');
  if (x == std::string::npos || colon == std::string::npos || colon < x) {
    throw app::UsageError("--chessboard: expected COLSxROWS:SQUARE_M (e.g. 7x5:0.04), got '" + spec + "'");
  }
  const double cols = parse_number(spec.substr(0, x), "--chessboard COLS");
  const double rows = parse_number(spec.substr(x + 1, colon - x - 1), "--chessboard ROWS");
  b.square_m = parse_number(spec.substr(colon + 1), "--chessboard SQUARE_M");
  if (cols != std::floor(cols) || rows != std::floor(rows) || cols < 2 || rows < 2 || cols > 100 || rows > 100) {
    throw app::UsageError("--chessboard: COLS and ROWS must be whole numbers from 2 to 100");
  }
  if (!(b.square_m > 0.0)) throw app::UsageError("--chessboard: SQUARE_M must be > 0");
  b.inner_cols = static_cast<int>(cols);
  b.inner_rows = static_cast<int>(rows);
}

void parse_pose(const std::string& spec, ChessboardOnFloor& b) {
  std::vector<std::string> parts(1);
  for (const char ch : spec) {
    if (ch == ',') {
      parts.emplace_back();
    } else {
      parts.back() += ch;
    }
  }
  if (parts.size() != 3) throw app::UsageError("--board-pose: expected X_M,Y_M,YAW_DEG, got '" + spec + "'");
  b.origin_x_m = parse_number(parts[0], "--board-pose X_M");
  b.origin_y_m = parse_number(parts[1], "--board-pose Y_M");
  b.yaw_rad = deg_to_rad(parse_number(parts[2], "--board-pose YAW_DEG"));
}

Arguments parse_arguments(int argc, char** argv) {
  Arguments a;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw app::UsageError(std::string(argv[i]) + " needs a value (see --help)");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--config") {
      a.config_path = value(i);
    } else if (arg == "--pairs") {
      a.pairs_path = value(i);
    } else if (arg == "--image") {
      a.image_path = value(i);
    } else if (arg == "--chessboard") {
      parse_chessboard(value(i), a.board);
      a.have_board = true;
    } else if (arg == "--board-pose") {
      parse_pose(value(i), a.board);
      a.have_pose = true;
    } else if (arg == "--reverse-corners") {
      a.board.reverse_corner_order = true;
    } else if (arg == "--dry-run") {
      a.dry_run = true;
    } else {
      throw app::UsageError("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.config_path.empty()) throw app::UsageError("--config ROBOT.yaml is required (see --help)");
  const bool from_pairs = !a.pairs_path.empty(), from_image = !a.image_path.empty();
  if (from_pairs == from_image) throw app::UsageError("give exactly one of --pairs FILE or --image IMAGE");
  if (from_image && (!a.have_board || !a.have_pose)) {
    throw app::UsageError("--image needs --chessboard COLSxROWS:SQUARE_M and --board-pose X,Y,YAW_DEG");
  }
  if (from_pairs && (a.have_board || a.have_pose || a.board.reverse_corner_order)) {
    throw app::UsageError("--chessboard, --board-pose and --reverse-corners go with --image, not --pairs");
  }
  return a;
}

std::vector<FloorPointPair> read_pairs(const Arguments& a) {
  if (!a.pairs_path.empty()) {
    std::ifstream in(a.pairs_path);
    if (!in) throw app::UsageError("cannot read point-pair file '" + a.pairs_path + "'");
    return parse_point_pairs(in, a.pairs_path);
  }
  const cv::Mat gray = cv::imread(a.image_path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) throw app::UsageError("cannot read image '" + a.image_path + "'");
  std::vector<FloorPointPair> pairs;
  try {
    pairs = chessboard_point_pairs(gray, a.board);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(a.image_path + ": OpenCV cannot search this " + std::to_string(gray.cols) + "x" +
                             std::to_string(gray.rows) + " px image for the chessboard: " + e.err);
  } catch (const std::exception& e) {
    throw std::runtime_error(a.image_path + ": " + e.what());
  }
  std::printf("chessboard: %d x %d corners found in %s; board origin corner at pixel (%.1f, %.1f)\n",
              a.board.inner_cols, a.board.inner_rows, a.image_path.c_str(), pairs.front().image_px.x(),
              pairs.front().image_px.y());
  return pairs;
}

// ---- the configuration file, edited in place ---------------------------------

struct TextLine {
  std::size_t begin = 0, end = 0;  // [begin, end) in the text, without the '\n'
};

std::vector<TextLine> split_lines(const std::string& text) {
  std::vector<TextLine> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t nl = text.find('\n', begin);
    const std::size_t end = nl == std::string::npos ? text.size() : nl;
    lines.push_back({begin, end});
    begin = end + 1;
  }
  return lines;
}

std::size_t indentation(const std::string& line) {
  std::size_t i = 0;
  while (i < line.size() && line[i] == ' ') ++i;
  return i;
}

// Blank or only a comment.
bool is_blank(const std::string& line) {
  const std::size_t i = indentation(line);
  return i == line.size() || line[i] == '#';
}

// The rest of `line` after "KEY:" at column `indent`, or false.
bool key_value(const std::string& line, std::size_t indent, const std::string& key, std::string& rest) {
  if (indentation(line) != indent || line.compare(indent, key.size() + 1, key + ":") != 0) return false;
  rest = line.substr(indent + key.size() + 1);
  return true;
}

bool only_comment(const std::string& rest) {
  const std::size_t i = rest.find_first_not_of(' ');
  return i == std::string::npos || rest[i] == '#';
}

std::string format_homography_line(std::size_t indent, const Eigen::Matrix3d& H, const FloorCalibration& cal) {
  std::string line(indent, ' ');
  line += "homography: [";
  char number[32];
  for (int i = 0; i < 9; ++i) {
    std::snprintf(number, sizeof number, "%.17g", H(i / 3, i % 3));
    line += (i ? ", " : "") + std::string(number);
  }
  char comment[160];
  std::snprintf(comment, sizeof comment,
                "]  # image px -> robot floor m; coopnav calibrate-floor, %zu pairs, rms %.3f px", cal.pairs,
                cal.rms_px);
  return line + comment;
}

// `text` with camera_floor.homography set to H (one line, in flow style): an
// existing one-line homography is replaced; otherwise the key goes after the
// section's mount. Everything else, comments included, is kept byte for byte.
std::string with_floor_homography(const std::string& text, const std::string& path, const Eigen::Matrix3d& H,
                                  const FloorCalibration& cal) {
  const std::vector<TextLine> lines = split_lines(text);
  auto line_at = [&](std::size_t i) { return text.substr(lines[i].begin, lines[i].end - lines[i].begin); };
  auto where = [&](std::size_t i) { return path + ":" + std::to_string(i + 1) + ": "; };
  std::size_t header = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string rest;
    if (key_value(line_at(i), 0, "camera_floor", rest)) {
      if (!only_comment(rest)) {
        throw ConfigError(where(i) +
                          "camera_floor is written on one line ({...}); write it as a block "
                          "(one key per line) so that its homography can be set");
      }
      header = i;
      break;
    }
  }
  if (header == lines.size()) throw ConfigError(path + ": no camera_floor section at the top level");
  // The section: the lines after the header up to the next top-level key.
  std::size_t last = header, indent = 0;
  for (std::size_t i = header + 1; i < lines.size(); ++i) {
    const std::string l = line_at(i);
    if (is_blank(l)) continue;
    if (indentation(l) == 0) break;
    if (indent == 0) indent = indentation(l);
    last = i;
  }
  if (indent == 0) throw ConfigError(where(header) + "camera_floor has no keys");
  std::size_t replace = lines.size(), insert_after = header;
  for (std::size_t i = header + 1; i <= last; ++i) {
    const std::string l = line_at(i);
    std::string rest;
    if (key_value(l, indent, "homography", rest)) {
      if (only_comment(rest)) {
        throw ConfigError(where(i) +
                          "camera_floor.homography spans several lines: write it on one line "
                          "([h11, ..., h33]) or delete it, then run again");
      }
      replace = i;
    } else if (key_value(l, indent, "mount", rest)) {
      insert_after = i;  // past its block, if it is written as one
      for (std::size_t j = i + 1; j <= last; ++j) {
        const std::string next = line_at(j);
        if (is_blank(next)) continue;
        if (indentation(next) <= indent) break;
        insert_after = j;
      }
    }
  }
  const std::string line = format_homography_line(indent, H, cal);
  if (replace != lines.size()) {
    return text.substr(0, lines[replace].begin) + line + text.substr(lines[replace].end);
  }
  const std::size_t at = lines[insert_after].end;
  return text.substr(0, at) + "\n" + line + text.substr(at);
}

// Writes `text` over `target` safely (common/file_replace.hpp: a temporary
// file beside it with the target's mode, flushed, renamed over it), after
// refusing a read-only target or one this user cannot write.
void replace_file(const std::string& target, const std::string& text) {
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) throw ConfigError(target + ": " + std::strerror(errno));
  if ((st.st_mode & 0222) == 0) {  // read-only for everyone: a protection, also for root
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw ConfigError(target + ": read-only (mode " + mode +
                      "); make it writable (chmod u+w) to update it; "
                      "nothing changed");
  }
  if (::access(target.c_str(), W_OK) != 0) {
    throw ConfigError(target + ": not writable (" + std::strerror(errno) + "); nothing changed");
  }
  replace_file_contents(target, text);
}

// The floor camera's intrinsics (lens distortion included) of the host
// configuration at `path`, which must be valid.
CameraIntrinsics floor_camera_lens(const std::string& path) {
  try {
    return loop::load_host_config(path).camera_floor.intrinsics;
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (calibrate-floor updates a valid host configuration; fix it first)");
  }
}

// Sets camera_floor.homography (image px -> robot floor m, h33 = 1) in the host
// configuration at `path` (a symlink is followed: its target is updated). The
// file must be a valid host configuration before and after; nothing is
// written otherwise.
void write_homography(const std::string& path, const Eigen::Matrix3d& H_floor_image, const FloorCalibration& cal) {
  std::error_code ec;
  const std::filesystem::path target = std::filesystem::canonical(path, ec);
  if (ec) throw ConfigError(path + ": cannot read: " + ec.message());
  const std::string text = read_yaml_file(target.string());
  try {
    loop::parse_host_config(text, path);
  } catch (const ConfigError& e) {
    throw ConfigError(std::string(e.what()) + " (calibrate-floor updates a valid host configuration; fix it first)");
  }
  const std::string updated = with_floor_homography(text, path, H_floor_image, cal);
  const loop::HostConfig check = loop::parse_host_config(updated, path);
  const double scale = H_floor_image.cwiseAbs().maxCoeff();
  if (!check.camera_floor.has_homography ||
      (check.camera_floor.H_floor_image - H_floor_image).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw std::runtime_error(path +
                             ": the edited file does not read back as the computed homography; nothing "
                             "changed (please report this with the file)");
  }
  replace_file(target.string(), updated);
}

int calibrate_floor_main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      print_help();
      return 0;
    }
  }
  const Arguments a = parse_arguments(argc, argv);
  // The floor pipeline removes the lens distortion before the homography
  // (loop/floor_observer.hpp): the pairs' raw pixels move to the pinhole frame too.
  const CameraIntrinsics lens = floor_camera_lens(a.config_path);
  std::vector<FloorPointPair> pairs = read_pairs(a);
  if (has_lens_distortion(lens)) {
    undistort_pair_pixels(pairs, lens);
    std::printf(
        "camera_floor lens k1 %.4g k2 %.4g p1 %.4g p2 %.4g k3 %.4g: pixels undistorted (homography in undistorted "
        "pixels)\n",
        lens.k1, lens.k2, lens.p1, lens.p2, lens.k3);
  }
  const FloorCalibration cal = calibrate_floor_homography(pairs);
  const Eigen::Matrix3d& A = cal.H_image_floor;
  std::printf("floor -> image homography A (Eq. 3.28, a33 = 1) from %zu pairs:\n", cal.pairs);
  for (int r = 0; r < 3; ++r) std::printf("  [%.10g, %.10g, %.10g]\n", A(r, 0), A(r, 1), A(r, 2));
  std::printf("reprojection error: rms %.3f px, max %.3f px\n", cal.rms_px, cal.max_px);
  // The configuration holds the inverse map, image -> floor (Eq. 3.28 solved
  // for the floor point), scaled to h33 = 1.
  Eigen::Matrix3d H_floor_image = A.inverse();
  if (!std::isfinite(H_floor_image(2, 2)) || std::abs(H_floor_image(2, 2)) < 1e-12) {
    throw std::runtime_error(
        "the homography maps the image's origin to infinity (h33 = 0): the points do not "
        "fit a floor seen by this camera");
  }
  H_floor_image /= H_floor_image(2, 2);
  std::printf("image -> floor (camera_floor.homography, h33 = 1):\n");
  for (int r = 0; r < 3; ++r)
    std::printf("  [%.10g, %.10g, %.10g]\n", H_floor_image(r, 0), H_floor_image(r, 1), H_floor_image(r, 2));
  if (a.dry_run) {
    std::printf("--dry-run: %s not changed\n", a.config_path.c_str());
    return 0;
  }
  write_homography(a.config_path, H_floor_image, cal);
  std::printf("wrote camera_floor.homography (image px -> robot floor m) to %s\n", a.config_path.c_str());
  return 0;
}

const coopnav::app::CommandRegistration reg{
    {"calibrate-floor", "floor camera homography (Eq. 3.28) from point pairs or a chessboard on the floor",
     &calibrate_floor_main}};

}  // namespace
