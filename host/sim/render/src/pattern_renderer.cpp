#include "coopnav/sim/pattern_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "coopnav/common/angles.hpp"

namespace coopnav::sim {
namespace {

// Distance from x to the nearest of the lines 0, s, ..., (n - 1) s.
double distance_to_lines(double x, double s, int n) {
  const double i = std::clamp(std::round(x / s), 0.0, static_cast<double>(n - 1));
  return std::abs(x - i * s);
}

std::vector<Eigen::Vector2d> grid_points(int cols, int rows, double spacing_m) {
  std::vector<Eigen::Vector2d> p;
  p.reserve(static_cast<std::size_t>(cols * rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) p.emplace_back(c * spacing_m, r * spacing_m);
  }
  return p;
}

bool board_inside_image(const CameraIntrinsics& k, const PlaneBounds& b, const Eigen::Isometry3d& T, double border_px) {
  // The board's outline, sampled densely enough for the distortion's curvature.
  constexpr int kSamplesPerEdge = 16;
  for (int e = 0; e < 4; ++e) {
    for (int i = 0; i <= kSamplesPerEdge; ++i) {
      const double s = static_cast<double>(i) / kSamplesPerEdge;
      Eigen::Vector2d xy;
      switch (e) {
        case 0: xy = {b.x_min_m + s * (b.x_max_m - b.x_min_m), b.y_min_m}; break;
        case 1: xy = {b.x_min_m + s * (b.x_max_m - b.x_min_m), b.y_max_m}; break;
        case 2: xy = {b.x_min_m, b.y_min_m + s * (b.y_max_m - b.y_min_m)}; break;
        default: xy = {b.x_max_m, b.y_min_m + s * (b.y_max_m - b.y_min_m)}; break;
      }
      Eigen::Vector2d uv;
      if (!project(k, T * Eigen::Vector3d(xy.x(), xy.y(), 0.0), uv)) return false;
      if (uv.x() < border_px || uv.y() < border_px || uv.x() > k.width_px - 1 - border_px ||
          uv.y() > k.height_px - 1 - border_px) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

ScenePlane make_line_grid_plane(const LineGridPattern& p, const Eigen::Isometry3d& T_world_pattern) {
  if (p.cols < 2 || p.rows < 2 || !(p.spacing_m > 0.0) || !(p.line_width_m > 0.0) || !(p.overhang_m >= 0.0) ||
      !(p.margin_m >= 0.0)) {
    throw std::invalid_argument(
        "make_line_grid_plane: need >= 2 x 2 lines, positive spacing and width, "
        "non-negative overhang and margin");
  }
  const double x_end = (p.cols - 1) * p.spacing_m, y_end = (p.rows - 1) * p.spacing_m;
  const double ext = p.overhang_m, margin = ext + p.margin_m;
  ScenePlane plane;
  plane.T_world_plane = T_world_pattern;
  plane.bounds = PlaneBounds::rectangle(-margin, x_end + margin, -margin, y_end + margin);
  plane.shade = [p, x_end, y_end, ext](double x_m, double y_m) -> cv::Vec3f {
    const double half_w = 0.5 * p.line_width_m;
    const bool on_vertical = y_m >= -ext && y_m <= y_end + ext && distance_to_lines(x_m, p.spacing_m, p.cols) <= half_w;
    const bool on_horizontal =
        x_m >= -ext && x_m <= x_end + ext && distance_to_lines(y_m, p.spacing_m, p.rows) <= half_w;
    return on_vertical || on_horizontal ? p.ink_bgr : p.board_bgr;
  };
  return plane;
}

ScenePlane make_chessboard_plane(const ChessboardPattern& p, const Eigen::Isometry3d& T_world_pattern) {
  if (p.inner_cols < 2 || p.inner_rows < 2 || !(p.square_m > 0.0) || !(p.margin_m >= 0.0)) {
    throw std::invalid_argument(
        "make_chessboard_plane: need >= 2 x 2 inner corners, a positive square and a "
        "non-negative margin");
  }
  // Squares span [-s, inner_cols * s] x [-s, inner_rows * s]; inner corner (0, 0) at the origin.
  const double s = p.square_m;
  const double x_lo = -s, x_hi = p.inner_cols * s, y_lo = -s, y_hi = p.inner_rows * s;
  ScenePlane plane;
  plane.T_world_plane = T_world_pattern;
  plane.bounds = PlaneBounds::rectangle(x_lo - p.margin_m, x_hi + p.margin_m, y_lo - p.margin_m, y_hi + p.margin_m);
  plane.shade = [p, x_lo, x_hi, y_lo, y_hi](double x_m, double y_m) -> cv::Vec3f {
    if (x_m < x_lo || x_m >= x_hi || y_m < y_lo || y_m >= y_hi) return p.light_bgr;
    const long i = static_cast<long>(std::floor(x_m / p.square_m));
    const long j = static_cast<long>(std::floor(y_m / p.square_m));
    return ((i + j) % 2 == 0) ? p.dark_bgr : p.light_bgr;
  };
  return plane;
}

std::vector<Eigen::Vector2d> line_grid_points(const LineGridPattern& p) {
  return grid_points(p.cols, p.rows, p.spacing_m);
}

std::vector<Eigen::Vector2d> chessboard_points(const ChessboardPattern& p) {
  return grid_points(p.inner_cols, p.inner_rows, p.square_m);
}

PlaneBounds board_bounds(const ScenePlane& pattern_plane) noexcept { return pattern_plane.bounds; }

std::vector<Eigen::Isometry3d> generate_view_poses(const CameraIntrinsics& k, const PlaneBounds& board,
                                                   const ViewPoseOptions& o) {
  if (o.count < 1) throw std::invalid_argument("generate_view_poses: count must be >= 1");
  if (!std::isfinite(board.x_min_m) || !std::isfinite(board.x_max_m) || !std::isfinite(board.y_min_m) ||
      !std::isfinite(board.y_max_m)) {
    throw std::invalid_argument("generate_view_poses: the board must be bounded");
  }
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d centre(0.5 * (board.x_min_m + board.x_max_m), 0.5 * (board.y_min_m + board.y_max_m), 0.0);
  const double board_w = board.x_max_m - board.x_min_m;
  const double base_distance_m = k.fx * board_w / (o.fill_fraction * k.width_px);

  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < o.count; ++i) {
    // Tilt axis in the pattern plane, spread evenly (with jitter) around the circle.
    const double phi = 2.0 * kPi * (i + 0.3 * unit(rng)) / o.count;
    const double tilt = deg_to_rad(o.min_tilt_deg + (o.max_tilt_deg - o.min_tilt_deg) * unit(rng));
    const double roll = deg_to_rad(o.max_roll_deg * (2.0 * unit(rng) - 1.0));
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0)))
                                  .toRotationMatrix();
    const double off_u = o.max_offset_fraction * (2.0 * unit(rng) - 1.0);
    const double off_v = o.max_offset_fraction * (2.0 * unit(rng) - 1.0);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    bool placed = false;
    for (double d = base_distance_m; d < 20.0 * base_distance_m; d *= 1.05) {
      // The board's centre on the ray through the offset image point, at depth d.
      const Eigen::Vector3d c_camera(off_u * k.width_px / k.fx * d, off_v * k.height_px / k.fy * d, d);
      T.translation() = c_camera - R * centre;
      if (board_inside_image(k, board, T, o.border_px)) {
        placed = true;
        break;
      }
    }
    if (!placed) throw std::invalid_argument("generate_view_poses: the board does not fit in the image");
    poses.push_back(T);
  }
  return poses;
}

void render_pattern_view(const CameraIntrinsics& k, const ScenePlane& pattern_plane,
                         const Eigen::Isometry3d& T_camera_pattern, const RenderOptions& options, cv::Mat& out) {
  Scene scene;
  ScenePlane plane = pattern_plane;
  plane.T_world_plane = Eigen::Isometry3d::Identity();  // the pattern's frame is the world
  scene.planes.push_back(std::move(plane));
  scene.background_bgr = cv::Vec3f(0.45f, 0.45f, 0.45f);
  render(k, T_camera_pattern.inverse(), scene, options, out);
}

std::vector<Eigen::Vector2d> project_pattern_points(const CameraIntrinsics& k,
                                                    const Eigen::Isometry3d& T_camera_pattern,
                                                    const std::vector<Eigen::Vector2d>& points_xy_m) {
  std::vector<Eigen::Vector2d> uv(points_xy_m.size());
  for (std::size_t i = 0; i < points_xy_m.size(); ++i) {
    const Eigen::Vector3d p = T_camera_pattern * Eigen::Vector3d(points_xy_m[i].x(), points_xy_m[i].y(), 0.0);
    if (!project(k, p, uv[i])) {
      throw std::invalid_argument("project_pattern_points: a pattern point is behind the camera");
    }
  }
  return uv;
}

}  // namespace coopnav::sim
