// coopnav/sim/pattern_renderer.hpp — calibration patterns on the scene
// renderer (scene_renderer.hpp) and calibration views with known truth.
//
// Patterns (each a bounded ScenePlane whose frame has its origin at the first
// pattern point, x along a row, y down the columns, z = x cross y):
//   - the thesis's line grid (§4.3, Fig. 4.2): `cols` vertical and `rows`
//     horizontal dark lines `spacing_m` apart on a light board; the pattern
//     points are the crossings (c * spacing_m, r * spacing_m);
//   - a chessboard with `inner_cols` x `inner_rows` inner corners (OpenCV's
//     patternSize); the pattern points are the inner corners.
// Views: pattern poses T_camera_pattern spread in tilt direction, tilt and
// roll, with the whole board inside the image; rendering; truth projection.
//
// NOT real-time code: allocates (std::function, std::vector, images). The
// shade functions cost O(1) per call and do not allocate.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/sim/scene_renderer.hpp"

namespace coopnav::sim {

struct LineGridPattern {
  int cols = 9;             // vertical lines
  int rows = 9;             // horizontal lines
  double spacing_m = 0.02;  // §4.3: 2 cm
  double line_width_m = 0.0015;
  double overhang_m = 0.01;  // lines continue this far past the outer crossings
  double margin_m = 0.02;    // plain board around the lines' ends
  cv::Vec3f board_bgr{0.92f, 0.92f, 0.92f};
  cv::Vec3f ink_bgr{0.08f, 0.08f, 0.08f};
};

struct ChessboardPattern {
  int inner_cols = 9;
  int inner_rows = 6;
  double square_m = 0.025;
  double margin_m = 0.025;  // white border around the outer squares
  cv::Vec3f light_bgr{0.92f, 0.92f, 0.92f};
  cv::Vec3f dark_bgr{0.08f, 0.08f, 0.08f};
};

// The pattern as a scene plane placed at T_world_pattern.
ScenePlane make_line_grid_plane(const LineGridPattern& pattern,
                                const Eigen::Isometry3d& T_world_pattern = Eigen::Isometry3d::Identity());
ScenePlane make_chessboard_plane(const ChessboardPattern& pattern,
                                 const Eigen::Isometry3d& T_world_pattern = Eigen::Isometry3d::Identity());

// Pattern points row by row (index r * cols + c at (c * spacing, r * spacing)).
std::vector<Eigen::Vector2d> line_grid_points(const LineGridPattern& pattern);
std::vector<Eigen::Vector2d> chessboard_points(const ChessboardPattern& pattern);

// The board's rectangle (plane coordinates) of a pattern plane.
PlaneBounds board_bounds(const ScenePlane& pattern_plane) noexcept;

struct ViewPoseOptions {
  int count = 6;
  double min_tilt_deg = 15.0;  // angle between the pattern normal and the optical axis
  double max_tilt_deg = 40.0;
  double max_roll_deg = 12.0;        // in-plane rotation (keep well below 45 for a consistent order)
  double fill_fraction = 0.6;        // fronto-parallel board width / image width, before tilt
  double max_offset_fraction = 0.1;  // pattern centre offset from the image centre, of the image size
  double border_px = 6.0;            // the whole board stays this far inside the image
  std::uint32_t seed = 1;            // std::mt19937: same seed, same poses
};

// Poses T_camera_pattern of the pattern plane (board rectangle `board`) for
// views with camera `k`; tilt directions spread evenly around the circle.
// Throws std::invalid_argument when count < 1 or the board cannot be fitted.
std::vector<Eigen::Isometry3d> generate_view_poses(const CameraIntrinsics& k, const PlaneBounds& board,
                                                   const ViewPoseOptions& options);

// Renders the pattern plane seen from T_camera_pattern (the plane's frame is
// the world; background mid-gray) into `out` (see render()).
void render_pattern_view(const CameraIntrinsics& k, const ScenePlane& pattern_plane,
                         const Eigen::Isometry3d& T_camera_pattern, const RenderOptions& options, cv::Mat& out);

// True image positions of plane points (x, y, 0) seen from T_camera_pattern.
// Throws std::invalid_argument if a point is behind the camera.
std::vector<Eigen::Vector2d> project_pattern_points(const CameraIntrinsics& k,
                                                    const Eigen::Isometry3d& T_camera_pattern,
                                                    const std::vector<Eigen::Vector2d>& points_xy_m);

}  // namespace coopnav::sim
