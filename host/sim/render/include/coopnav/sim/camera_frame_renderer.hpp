// coopnav/sim/camera_frame_renderer.hpp — fast frames of one simulated camera
// over a scene made of the tiled floor (floor_renderer.hpp: z = 0 of the
// world, joint lines) and bounded flat patches (flat_patch.hpp: box faces,
// the humanoid's back, the marker card). The world simulator's cameras
// (world.hpp) render ~3,000 frames per run with it.
//
// It draws what sim::render (the reference, scene_renderer.hpp) draws for the
// same scene (make_floor_plane + to_scene_plane of each patch, in that order):
// the same sub-sample rays (camera_ray_cache.hpp, built once), the nearest hit
// with the same tie rule, the same colour functions, the N x N average, the
// same BGR -> gray weights. The work is split by what it costs:
//  - the floor, over all samples, with OpenCV's vectorised array operations:
//    the floor point of ray r = (x/z, y/z, 1) is the homography
//    (X, Y, W) = H r, H from the camera pose; sample r is on the floor when
//    t = |camera z| / W > 0, and on a joint when the line's signed distance
//    (Eq. 2.9, x cos(alpha) + y sin(alpha) - rho = (l^T H r) / W) is within
//    half the joint width: one affine transform, one range test and one OR
//    per line, on float (32-bit) rays. A joint's samples lie in a band
//    between two lines of the (x/z, y/z) plane; the band is clipped to the
//    view and only its box of samples (and only rows that see floor) is
//    tested; a joint out of view costs nothing;
//  - each patch only over the samples its image can cover: the patch is
//    clipped to the half-space in front of the camera, its corners' (x/z, y/z)
//    bound it, and CameraRayCache::sample_box() turns that into a rectangle of
//    samples, exact for any lens distortion. There the ray's hit is again a
//    homography of r (t = n.p / n.r, plane coordinates (A r) / (n.r)), so the
//    same kind of array operations find the samples in the patch's bounds,
//    in front of the camera and nearer than the depth buffer (which starts
//    with the floor's t, so patches hide the floor and each other exactly as
//    in the reference, patches in the given order, ties to the earlier),
//    then set the colour (the rhombus test of patch_colour() for a card);
//  - the N x N average by cv::resize(INTER_AREA), pixel noise by cv::RNG::fill
//    (normal, seeded per frame: same seed, same bytes; a different random
//    stream from sim::render's std::mt19937, same distribution), 8-bit
//    rounding and saturation by convertTo.
// Differences from the reference, noise-free: float rounding (the reference
// works in doubles) can move a sub-sample within ~1e-6 m of a joint edge or a
// patch edge to the other side (a pixel then changes by 1/N^2 of the contrast);
// the 8-bit rounding can differ by one level. Tests bound both
// (test_camera_frame_renderer, test_world_render).
//
// Not supported (the world's cameras do not use them): the lighting gradient
// and the blur of RenderOptions, arbitrary shade callbacks.
//
// Cost: O(samples x visible floor lines + samples covered by patches) per
// frame; the measured times (both builds, against the reference sim::render)
// are bench_sim_render's, in the README's benchmark table.
//
// Memory: the ray cache (24 bytes per sample) plus 44 bytes per sample of
// work buffers (36 for gray), allocated at construction: ~5 MiB for a BGR
// 160x120 camera at N = 2.
// NOT real-time code: render() may throw std::invalid_argument (a patch with
// infinite bounds or an empty rhombus) and OpenCV may allocate small
// temporaries; it makes no allocation of its own and is O(samples * visible
// lines + sum over patches of their sample rectangles).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/common/camera_model.hpp"
#include "coopnav/sim/camera_ray_cache.hpp"
#include "coopnav/sim/flat_patch.hpp"
#include "coopnav/sim/floor_renderer.hpp"

namespace coopnav::sim {

struct CameraFrameOptions {
  int supersample = 2;                         // N: N x N sub-samples per pixel
  bool gray_output = false;                    // CV_8UC1 (OpenCV's BGR->gray weights) instead of CV_8UC3
  cv::Vec3f background_bgr{0.0f, 0.0f, 0.0f};  // where a ray hits nothing
};

class CameraFrameRenderer {
 public:
  // The floor (its lines and look) is fixed for the renderer's lifetime.
  // Throws std::invalid_argument on a non-positive image size or supersample.
  CameraFrameRenderer(const CameraIntrinsics& k, const CameraFrameOptions& options, const std::vector<FloorLine>& lines,
                      const FloorAppearance& appearance);

  // The frame seen from T_world_camera (camera frame: z forward, x right,
  // y down) with `patches` standing on or above the floor. Gaussian pixel
  // noise of noise_sigma_gray (0..255 scale, 0 = none) seeded by noise_seed.
  // `out` keeps its buffer when already of the right size and type.
  void render(const Eigen::Isometry3d& T_world_camera, std::span<const FlatPatch> patches, double noise_sigma_gray,
              std::uint32_t noise_seed, cv::Mat& out);

  const CameraRayCache& rays() const noexcept { return rays_; }
  // Floor lines tested in the last frame (the others cannot reach the view).
  std::size_t lines_tested() const noexcept { return lines_tested_; }
  // Samples the line tests visited in the last frame (sum of the joint bands' rectangles).
  std::size_t line_samples() const noexcept { return line_samples_; }
  // Samples the patch tests visited in the last frame (sum of the rectangles).
  std::size_t patch_samples() const noexcept { return patch_samples_; }

 private:
  struct Line {
    double cos_a, sin_a, rho_m;
  };
  void render_floor(const Eigen::Isometry3d& T_world_camera);
  // Rectangle of samples that can lie in {e1 . r <= 0 and e2 . r <= 0}, r = (x/z, y/z, 1).
  bool band_box(const Eigen::RowVector3d& e1, const Eigen::RowVector3d& e2, cv::Rect& box) const;
  void light_floor(const Eigen::RowVector3d& hW, const Eigen::RowVector3d& hX, const Eigen::RowVector3d& hY,
                   int first_row, int last_row);
  void render_patch(const Eigen::Isometry3d& T_camera_world, const FlatPatch& patch);

  CameraRayCache rays_;
  CameraFrameOptions options_;
  std::vector<Line> lines_;
  double half_width_m_;
  cv::Vec3f tile_bgr_, joint_bgr_;
  FloorLighting lighting_;
  double camera_height_m_ = 0.0;  // |camera z| of the frame being drawn
  std::size_t lines_tested_ = 0;
  std::size_t line_samples_ = 0;
  std::size_t patch_samples_ = 0;
  // Work buffers, sample resolution.
  cv::Mat colour_;         // CV_32FC3 or CV_32FC1 (gray), [0, 1]
  cv::Mat w_;              // CV_32FC1: W of the floor homography, > 0 where the ray meets the floor
  cv::Mat x_, y_;          // CV_32FC1: floor point (line culling), then a patch's plane coordinates
  cv::Mat lo_, hi_, num_;  // CV_32FC1: joint test bounds and a line's numerator, then a patch's t and n.r
  cv::Mat depth_;          // CV_32FC1: nearest hit so far (ray parameter t = depth in the camera)
  cv::Mat floor_, joint_, hit_, not_floor_;  // CV_8UC1 masks (joint_, hit_ reused by the patches)
  cv::Mat floor_rows_;                       // CV_8UC1 column: a sample row sees some floor
  // Pixel resolution.
  cv::Mat small_, noise_;  // CV_32FC3 or CV_32FC1
};

}  // namespace coopnav::sim
