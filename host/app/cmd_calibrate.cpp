// coopnav calibrate — intrinsic camera calibration by Zhang's method
// (host/calibration) from images of a planar pattern, written as OpenCV
// FileStorage YAML; or, with --render-views, rendered views of the pattern
// (host/sim) with a known camera to try the command on.
// Start-up tool, not real-time code.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "coopnav/calibration/calibrate.hpp"
#include "coopnav/calibration/camera_file.hpp"
#include "coopnav/calibration/chessboard_detector.hpp"
#include "coopnav/calibration/line_grid_detector.hpp"
#include "coopnav/calibration/pattern_spec.hpp"
#include "coopnav/calibration/reference_camera.hpp"
#include "coopnav/sim/pattern_renderer.hpp"

namespace {

using namespace coopnav;
using namespace coopnav::calibration;

constexpr int kDefaultRenderedViews = 6;
constexpr int kMaxRenderedViews = 50;

void print_help() {
  std::printf(
      "usage: coopnav calibrate --pattern SPEC --out FILE.yml IMAGE...\n"
      "       coopnav calibrate --pattern SPEC --render-views DIR [--views N] [--seed S]\n\n"
      "Intrinsic calibration by Zhang's method: finds the pattern in every image, computes\n"
      "fx, fy, cx, cy and the distortion k1, k2, p1, p2 (OpenCV's model, k3 = 0) and writes\n"
      "them as OpenCV FileStorage YAML (camera_matrix, distortion_coefficients,\n"
      "image_width, image_height, rms). Prints progress and each view's RMS reprojection\n"
      "error. Exit 2 on bad usage, unreadable images or images of different sizes; exit 1\n"
      "when fewer than %d views show the pattern (naming the others; an image OpenCV cannot\n"
      "search, e.g. too small, is one of them) or the views' pattern planes are (nearly)\n"
      "parallel.\n\n"
      "  --pattern SPEC       lines:COLSxROWS:SPACING_M   the thesis's line grid (COLS vertical,\n"
      "                                                   ROWS horizontal lines; e.g. lines:9x9:0.02)\n"
      "                       chessboard:COLSxROWS:SQUARE_M  a chessboard with COLSxROWS INNER\n"
      "                                                   corners (e.g. chessboard:9x6:0.025)\n"
      "  --out FILE.yml       where to write the calibration\n"
      "  --render-views DIR   instead of calibrating: render N views of the pattern seen by a\n"
      "                       known 640x480 camera into DIR (view_00.png ...) and that camera as\n"
      "                       DIR/truth.yml, to try the command on\n"
      "  --views N            number of views to render (default %d, at most %d)\n"
      "  --seed S             pose generator seed for --render-views (default 1)\n"
      "  --help               this text\n",
      kMinCalibrationViews, kDefaultRenderedViews, kMaxRenderedViews);
}

struct Arguments {
  PatternSpec pattern;
  bool have_pattern = false;
  std::string out_path;
  std::string render_dir;
  int views = kDefaultRenderedViews;
  unsigned seed = 1;
  std::vector<std::string> images;
};

int parse_count(const std::string& flag, const char* text, int lo, int hi) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < lo || v > hi) {
    throw app::UsageError(flag + " '" + text + "': expected a whole number in " + std::to_string(lo) + ".." +
                          std::to_string(hi));
  }
  return static_cast<int>(v);
}

Arguments parse_arguments(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) throw app::UsageError(arg + " needs a value (see --help)");
      return argv[++i];
    };
    if (arg == "--pattern") {
      std::string error;
      if (!parse_pattern_spec(value(), a.pattern, error)) throw app::UsageError(error);
      a.have_pattern = true;
    } else if (arg == "--out") {
      a.out_path = value();
    } else if (arg == "--render-views") {
      a.render_dir = value();
    } else if (arg == "--views") {
      a.views = parse_count(arg, value(), 1, kMaxRenderedViews);
    } else if (arg == "--seed") {
      a.seed = static_cast<unsigned>(parse_count(arg, value(), 0, 1 << 30));
    } else if (!arg.empty() && arg[0] == '-') {
      throw app::UsageError("unknown option '" + arg + "' (see --help)");
    } else {
      a.images.push_back(arg);
    }
  }
  if (!a.have_pattern) throw app::UsageError("--pattern is required (see --help)");
  if (a.render_dir.empty()) {
    if (a.out_path.empty()) throw app::UsageError("--out FILE.yml is required (see --help)");
    if (a.images.empty()) throw app::UsageError("no images given (see --help)");
  } else if (!a.images.empty() || !a.out_path.empty()) {
    throw app::UsageError("--render-views takes no images and no --out (see --help)");
  }
  return a;
}

// The camera --render-views shows: 640 x 480 with a webcam's barrel distortion.
CameraIntrinsics rendered_camera() { return reference_webcam_640x480(); }

sim::ScenePlane pattern_plane(const PatternSpec& spec) {
  if (spec.kind == PatternKind::kLineGrid) {
    sim::LineGridPattern p;
    p.cols = spec.cols;
    p.rows = spec.rows;
    p.spacing_m = spec.spacing_m;
    p.line_width_m = 0.075 * spec.spacing_m;
    p.overhang_m = 0.5 * spec.spacing_m;
    p.margin_m = spec.spacing_m;
    return sim::make_line_grid_plane(p);
  }
  sim::ChessboardPattern p;
  p.inner_cols = spec.cols;
  p.inner_rows = spec.rows;
  p.square_m = spec.spacing_m;
  p.margin_m = spec.spacing_m;
  return sim::make_chessboard_plane(p);
}

int render_views(const Arguments& a) {
  std::error_code ec;
  std::filesystem::create_directories(a.render_dir, ec);
  if (ec) throw std::runtime_error("cannot create directory '" + a.render_dir + "': " + ec.message());
  const CameraIntrinsics k = rendered_camera();
  const sim::ScenePlane plane = pattern_plane(a.pattern);
  sim::ViewPoseOptions poses_options;
  poses_options.count = a.views;
  poses_options.seed = a.seed;
  const std::vector<Eigen::Isometry3d> poses = sim::generate_view_poses(k, plane.bounds, poses_options);
  sim::RenderOptions render_options;
  render_options.supersample = 3;
  render_options.blur_sigma_px = 0.6;
  render_options.noise_sigma_gray_levels = 2.0;
  render_options.gray_output = true;
  cv::Mat image;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    render_options.noise_seed = a.seed * 1000u + static_cast<unsigned>(i);
    sim::render_pattern_view(k, plane, poses[i], render_options, image);
    char name[32];
    std::snprintf(name, sizeof name, "view_%02zu.png", i);
    const std::string path = (std::filesystem::path(a.render_dir) / name).string();
    if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write '" + path + "'");
    std::printf("wrote %s\n", path.c_str());
  }
  const std::string truth = (std::filesystem::path(a.render_dir) / "truth.yml").string();
  write_camera_file(truth, k, 0.0);
  std::printf("wrote %s (the camera the views were rendered with)\n", truth.c_str());
  std::printf("try: coopnav calibrate --pattern %s --out camera.yml %s/view_*.png\n", to_string(a.pattern).c_str(),
              a.render_dir.c_str());
  return 0;
}

bool detect_pattern(const PatternSpec& spec, const cv::Mat& gray, std::vector<Eigen::Vector2d>& points,
                    std::string& why) {
  if (spec.kind == PatternKind::kChessboard) {
    if (detect_chessboard(gray, spec.cols, spec.rows, points)) return true;
    why = "chessboard corners not found";
    return false;
  }
  const LineGridStatus s = detect_line_grid(gray, spec.cols, spec.rows, LineGridOptions{}, points);
  if (s == LineGridStatus::kFound) return true;
  why = describe(s);
  return false;
}

// detect_pattern, with OpenCV's refusals of an image (too small for its
// filters, ...) reported as a reason for that image, not as an exception.
bool detect(const PatternSpec& spec, const cv::Mat& gray, std::vector<Eigen::Vector2d>& points, std::string& why) {
  try {
    return detect_pattern(spec, gray, points, why);
  } catch (const cv::Exception& e) {
    why = "OpenCV cannot search this " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
          " px image: " + e.err;
    return false;
  }
}

int calibrate(const Arguments& a) {
  // Read everything first: a typo in one file name should not cost a detection run.
  std::vector<cv::Mat> images;
  std::string unreadable;
  for (const std::string& path : a.images) {
    cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (gray.empty()) unreadable += (unreadable.empty() ? "" : ", ") + path;
    images.push_back(std::move(gray));
  }
  if (!unreadable.empty()) throw app::UsageError("cannot read image(s): " + unreadable);
  const cv::Size size = images.front().size();
  for (std::size_t i = 1; i < images.size(); ++i) {
    if (images[i].size() != size) {
      throw app::UsageError("image '" + a.images[i] + "' is " + std::to_string(images[i].cols) + "x" +
                            std::to_string(images[i].rows) + " but '" + a.images[0] + "' is " +
                            std::to_string(size.width) + "x" + std::to_string(size.height) +
                            ": all views must come from one camera mode");
    }
  }

  const std::vector<Eigen::Vector2d> object = pattern_points(a.pattern);
  std::vector<PlanarView> views;
  std::vector<std::string> used;
  std::string not_found;
  for (std::size_t i = 0; i < images.size(); ++i) {
    PlanarView v;
    std::string why;
    if (detect(a.pattern, images[i], v.image_px, why)) {
      v.pattern_xy_m = object;
      std::printf("[%zu/%zu] %s: %zu points\n", i + 1, images.size(), a.images[i].c_str(), v.image_px.size());
      views.push_back(std::move(v));
      used.push_back(a.images[i]);
    } else {
      std::printf("[%zu/%zu] %s: pattern not found (%s)\n", i + 1, images.size(), a.images[i].c_str(), why.c_str());
      not_found += (not_found.empty() ? "" : ", ") + a.images[i];
    }
    std::fflush(stdout);
  }
  if (static_cast<int>(views.size()) < kMinCalibrationViews) {
    throw std::runtime_error("only " + std::to_string(views.size()) + " usable view(s), need at least " +
                             std::to_string(kMinCalibrationViews) + "; pattern " + to_string(a.pattern) +
                             " not found in: " + (not_found.empty() ? std::string("(none)") : not_found));
  }

  const CalibrationResult r = calibrate_camera(views, size.width, size.height);
  if (r.status != CalibrationStatus::kOk) {
    std::string msg = std::string("calibration failed: ") + describe(r.status);
    if (r.bad_view >= 0) msg += " (" + used[static_cast<std::size_t>(r.bad_view)] + ")";
    throw std::runtime_error(msg);
  }
  std::printf("closed form (Eq. 2.33): fx %.2f fy %.2f cx %.2f cy %.2f skew %.3f\n", r.closed_form.fx, r.closed_form.fy,
              r.closed_form.cx, r.closed_form.cy, r.closed_form.skew);
  std::printf("refined in %d Levenberg-Marquardt iterations (rms %.4f -> %.4f px)\n", r.refinement.iterations,
              r.refinement.initial_rms_px, r.rms_px);
  for (std::size_t i = 0; i < views.size(); ++i) {
    std::printf("  %s: rms %.4f px\n", used[i].c_str(), r.view_rms_px[i]);
  }
  const CameraIntrinsics& k = r.camera;
  std::printf("fx %.3f fy %.3f cx %.3f cy %.3f  k1 %.5f k2 %.5f p1 %.6f p2 %.6f  rms %.4f px\n", k.fx, k.fy, k.cx, k.cy,
              k.k1, k.k2, k.p1, k.p2, r.rms_px);
  write_camera_file(a.out_path, k, r.rms_px);
  std::printf("wrote %s\n", a.out_path.c_str());
  return 0;
}

int calibrate_main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      print_help();
      return 0;
    }
  }
  const Arguments a = parse_arguments(argc, argv);
  return a.render_dir.empty() ? calibrate(a) : render_views(a);
}

const coopnav::app::CommandRegistration reg{
    {"calibrate", "intrinsic camera calibration (Zhang) from pattern images; --render-views to try it",
     &calibrate_main}};

}  // namespace
