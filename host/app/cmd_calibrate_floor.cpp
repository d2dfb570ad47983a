// coopnav calibrate-floor — the floor camera's homography A (Eq. 3.28, a33 = 1
// of footnote 7) from image <-> floor point pairs or from an image of a
// chessboard lying on the floor at a known pose, written into a robot
// configuration YAML as floor_camera.homography. Start-up tool, not real-time.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/vision/floor_calibration.hpp"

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
      "wheels; pixel (u, v) = (column, row)), by the normalised DLT with a33 = 1, and writes it\n"
      "into ROBOT.yaml as floor_camera.homography: three rows of three numbers, row-major, floor\n"
      "-> image. All other keys of the file are kept (its comments and formatting are not: the\n"
      "file is re-emitted). Prints A, the number of pairs and the RMS / max reprojection error.\n"
      "Exit 1 with a message on unreadable input, fewer than 4 pairs, degenerate (collinear)\n"
      "points, or a chessboard that is not found.\n\n"
      "  --config ROBOT.yaml     robot configuration to update (must exist; may be empty)\n"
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
  if (used != text.size() || !std::isfinite(v)) throw std::runtime_error(what + ": '" + text + "' is not a number");
  return v;
}

void parse_chessboard(const std::string& spec, ChessboardOnFloor& b) {
  const auto x = spec.find('x'), colon = spec.find(':');
  if (x == std::string::npos || colon == std::string::npos || colon < x) {
    throw std::runtime_error("--chessboard: expected COLSxROWS:SQUARE_M (e.g. 7x5:0.04), got '" + spec + "'");
  }
  const double cols = parse_number(spec.substr(0, x), "--chessboard COLS");
  const double rows = parse_number(spec.substr(x + 1, colon - x - 1), "--chessboard ROWS");
  b.square_m = parse_number(spec.substr(colon + 1), "--chessboard SQUARE_M");
  if (cols != std::floor(cols) || rows != std::floor(rows) || cols < 2 || rows < 2 || cols > 100 || rows > 100) {
    throw std::runtime_error("--chessboard: COLS and ROWS must be whole numbers from 2 to 100");
  }
  if (!(b.square_m > 0.0)) throw std::runtime_error("--chessboard: SQUARE_M must be > 0");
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
  if (parts.size() != 3) throw std::runtime_error("--board-pose: expected X_M,Y_M,YAW_DEG, got '" + spec + "'");
  b.origin_x_m = parse_number(parts[0], "--board-pose X_M");
  b.origin_y_m = parse_number(parts[1], "--board-pose Y_M");
  b.yaw_rad = deg_to_rad(parse_number(parts[2], "--board-pose YAW_DEG"));
}

Arguments parse_arguments(int argc, char** argv) {
  Arguments a;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::runtime_error(std::string(argv[i]) + " needs a value (see --help)");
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
      throw std::runtime_error("unknown argument '" + arg + "' (see --help)");
    }
  }
  if (a.config_path.empty()) throw std::runtime_error("--config ROBOT.yaml is required (see --help)");
  const bool from_pairs = !a.pairs_path.empty(), from_image = !a.image_path.empty();
  if (from_pairs == from_image) throw std::runtime_error("give exactly one of --pairs FILE or --image IMAGE");
  if (from_image && (!a.have_board || !a.have_pose)) {
    throw std::runtime_error("--image needs --chessboard COLSxROWS:SQUARE_M and --board-pose X,Y,YAW_DEG");
  }
  if (from_pairs && (a.have_board || a.have_pose || a.board.reverse_corner_order)) {
    throw std::runtime_error("--chessboard, --board-pose and --reverse-corners go with --image, not --pairs");
  }
  return a;
}

std::vector<FloorPointPair> read_pairs(const Arguments& a) {
  if (!a.pairs_path.empty()) {
    std::ifstream in(a.pairs_path);
    if (!in) throw std::runtime_error("cannot read point-pair file '" + a.pairs_path + "'");
    return parse_point_pairs(in, a.pairs_path);
  }
  const cv::Mat gray = cv::imread(a.image_path, cv::IMREAD_GRAYSCALE);
  if (gray.empty()) throw std::runtime_error("cannot read image '" + a.image_path + "'");
  std::vector<FloorPointPair> pairs = chessboard_point_pairs(gray, a.board);
  std::printf("chessboard: %d x %d corners found in %s; board origin corner at pixel (%.1f, %.1f)\n",
              a.board.inner_cols, a.board.inner_rows, a.image_path.c_str(), pairs.front().image_px.x(),
              pairs.front().image_px.y());
  return pairs;
}

void write_homography(const std::string& path, const Eigen::Matrix3d& A) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("robot configuration '" + path + "' not found or unreadable (create it, even empty)");
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("robot configuration '" + path + "': " + e.what());
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) throw std::runtime_error("robot configuration '" + path + "': top level is not a map");
  YAML::Node camera = root["floor_camera"];
  if (camera.IsDefined() && !camera.IsNull() && !camera.IsMap()) {
    throw std::runtime_error(path + ": line " + std::to_string(camera.Mark().line + 1) +
                             ": key 'floor_camera' is not a map");
  }
  YAML::Node rows(YAML::NodeType::Sequence);
  for (int r = 0; r < 3; ++r) {
    YAML::Node row(YAML::NodeType::Sequence);
    for (int c = 0; c < 3; ++c) row.push_back(A(r, c));
    row.SetStyle(YAML::EmitterStyle::Flow);
    rows.push_back(row);
  }
  root["floor_camera"]["homography"] = rows;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw std::runtime_error("cannot write '" + tmp + "'");
    f << out.c_str() << "\n";
    if (!f) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::filesystem::rename(tmp, path);
}

int calibrate_floor_main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      print_help();
      return 0;
    }
  }
  const Arguments a = parse_arguments(argc, argv);
  if (!std::filesystem::exists(a.config_path)) {
    throw std::runtime_error("robot configuration '" + a.config_path + "' not found (create it, even empty)");
  }
  const FloorCalibration cal = calibrate_floor_homography(read_pairs(a));
  const Eigen::Matrix3d& A = cal.H_image_floor;
  std::printf("floor -> image homography A (Eq. 3.28, a33 = 1) from %zu pairs:\n", cal.pairs);
  for (int r = 0; r < 3; ++r) std::printf("  [%.10g, %.10g, %.10g]\n", A(r, 0), A(r, 1), A(r, 2));
  std::printf("reprojection error: rms %.3f px, max %.3f px\n", cal.rms_px, cal.max_px);
  if (a.dry_run) {
    std::printf("--dry-run: %s not changed\n", a.config_path.c_str());
    return 0;
  }
  write_homography(a.config_path, A);
  std::printf("wrote floor_camera.homography to %s\n", a.config_path.c_str());
  return 0;
}

const coopnav::app::CommandRegistration reg{
    {"calibrate-floor", "floor camera homography (Eq. 3.28) from point pairs or a chessboard on the floor",
     &calibrate_floor_main}};

}  // namespace
