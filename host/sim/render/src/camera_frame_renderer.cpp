// Fast camera frames over the floor and flat patches; see camera_frame_renderer.hpp.
#include "coopnav/sim/camera_frame_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace coopnav::sim {
namespace {

// The reference's thresholds (scene_renderer.cpp): a ray parallel to a plane
// misses it; a hit needs t > kMinDepth (t = depth in the camera frame, the
// rays having unit depth).
constexpr double kParallel = 1e-12;
constexpr double kMinDepth = 1e-9;
// Slack (in x/z, y/z: ~0.1 px) on a joint band's box: the joint test runs
// on float rays and arithmetic, the band's clipping in doubles.
constexpr double kBandMargin = 1e-3;

// OpenCV's BGR -> gray weights (cv::cvtColor, as sim::render's gray output).
float to_gray(const cv::Vec3f& bgr) noexcept { return 0.114f * bgr[0] + 0.587f * bgr[1] + 0.299f * bgr[2]; }

cv::Scalar as_scalar(const cv::Vec3f& bgr, bool gray) {
  if (gray) return cv::Scalar(static_cast<double>(to_gray(bgr)));
  return cv::Scalar(static_cast<double>(bgr[0]), static_cast<double>(bgr[1]), static_cast<double>(bgr[2]));
}

bool finite_bounds(const PlaneBounds& b) noexcept {
  return std::isfinite(b.x_min_m) && std::isfinite(b.x_max_m) && std::isfinite(b.y_min_m) && std::isfinite(b.y_max_m);
}

// Bounding box of (x/z, y/z) over the part of the patch in front of the
// camera (z >= kMinDepth), the quad clipped by that plane (Sutherland-Hodgman).
// False when no part is in front.
bool normalised_box(const Eigen::Isometry3d& T_camera_patch, const PlaneBounds& b, double& x_min, double& x_max,
                    double& y_min, double& y_max) {
  const std::array<Eigen::Vector3d, 4> quad = {T_camera_patch * Eigen::Vector3d(b.x_min_m, b.y_min_m, 0.0),
                                               T_camera_patch * Eigen::Vector3d(b.x_max_m, b.y_min_m, 0.0),
                                               T_camera_patch * Eigen::Vector3d(b.x_max_m, b.y_max_m, 0.0),
                                               T_camera_patch * Eigen::Vector3d(b.x_min_m, b.y_max_m, 0.0)};
  std::array<Eigen::Vector3d, 8> kept;
  std::size_t count = 0;
  for (std::size_t i = 0; i < quad.size(); ++i) {
    const Eigen::Vector3d& a = quad[i];
    const Eigen::Vector3d& c = quad[(i + 1) % quad.size()];
    const bool a_in = a.z() >= kMinDepth, c_in = c.z() >= kMinDepth;
    if (a_in) kept[count++] = a;
    if (a_in != c_in) kept[count++] = a + (c - a) * ((kMinDepth - a.z()) / (c.z() - a.z()));
  }
  if (count == 0) return false;
  x_min = y_min = std::numeric_limits<double>::infinity();
  x_max = y_max = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    // Clipped points sit exactly on z = kMinDepth; keep the divisor from rounding below it.
    const double z = std::max(kept[i].z(), kMinDepth);
    x_min = std::min(x_min, kept[i].x() / z);
    x_max = std::max(x_max, kept[i].x() / z);
    y_min = std::min(y_min, kept[i].y() / z);
    y_max = std::max(y_max, kept[i].y() / z);
  }
  return true;
}

// Clips the convex polygon p[0..count) of the (x/z, y/z) plane to the
// half-plane e . (x, y, 1) <= 0 (Sutherland-Hodgman), in place.
void clip_half_plane(std::array<Eigen::Vector2d, 8>& p, std::size_t& count, const Eigen::RowVector3d& e) {
  std::array<Eigen::Vector2d, 8> kept;
  std::size_t n = 0;
  const auto side = [&e](const Eigen::Vector2d& q) { return e(0) * q.x() + e(1) * q.y() + e(2); };
  for (std::size_t i = 0; i < count && n + 2 <= kept.size(); ++i) {
    const Eigen::Vector2d& a = p[i];
    const Eigen::Vector2d& c = p[(i + 1) % count];
    const double sa = side(a), sc = side(c);
    if (sa <= 0.0) kept[n++] = a;
    if ((sa <= 0.0) != (sc <= 0.0)) kept[n++] = a + (c - a) * (sa / (sa - sc));
  }
  p = kept;
  count = n;
}

}  // namespace

CameraFrameRenderer::CameraFrameRenderer(const CameraIntrinsics& k, const CameraFrameOptions& options,
                                         const std::vector<FloorLine>& lines, const FloorAppearance& appearance)
    : rays_(k, options.supersample),
      options_(options),
      half_width_m_(0.5 * appearance.line_width_m),
      tile_bgr_(appearance.tile_bgr),
      joint_bgr_(appearance.line_bgr),
      lighting_(appearance.lighting) {
  lines_.reserve(lines.size());
  for (const FloorLine& l : lines) lines_.push_back({std::cos(l.alpha_rad), std::sin(l.alpha_rad), l.rho_m});
  const cv::Size samples(rays_.sample_cols(), rays_.sample_rows());
  const int colour_type = options.gray_output ? CV_32FC1 : CV_32FC3;
  colour_.create(samples, colour_type);
  for (cv::Mat* m : {&w_, &x_, &y_, &lo_, &hi_, &num_, &depth_}) m->create(samples, CV_32FC1);
  for (cv::Mat* m : {&floor_, &joint_, &hit_, &not_floor_}) m->create(samples, CV_8UC1);
  floor_rows_.create(samples.height, 1, CV_8UC1);
  small_.create(k.height_px, k.width_px, colour_type);
  noise_.create(k.height_px, k.width_px, colour_type);
}

bool CameraFrameRenderer::band_box(const Eigen::RowVector3d& e1, const Eigen::RowVector3d& e2, cv::Rect& box) const {
  // The view (box of all sample rays) and both half-planes grown by
  // kBandMargin, so that a sample the float test puts on the joint is inside.
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  rays_.normalised_extent(x0, x1, y0, y1);
  x0 -= kBandMargin;
  y0 -= kBandMargin;
  x1 += kBandMargin;
  y1 += kBandMargin;
  std::array<Eigen::Vector2d, 8> p = {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x1, y1),
                                      Eigen::Vector2d(x0, y1)};
  std::size_t count = 4;
  for (const Eigen::RowVector3d* e : {&e1, &e2}) {
    Eigen::RowVector3d grown = *e;
    grown(2) -= kBandMargin * std::hypot((*e)(0), (*e)(1));
    clip_half_plane(p, count, grown);
  }
  if (count == 0) return false;
  double bx0 = std::numeric_limits<double>::infinity(), bx1 = -bx0, by0 = bx0, by1 = -bx0;
  for (std::size_t i = 0; i < count; ++i) {
    bx0 = std::min(bx0, p[i].x());
    bx1 = std::max(bx1, p[i].x());
    by0 = std::min(by0, p[i].y());
    by1 = std::max(by1, p[i].y());
  }
  return rays_.sample_box(bx0, bx1, by0, by1, box);
}

void CameraFrameRenderer::render_floor(const Eigen::Isometry3d& T_world_camera) {
  const bool gray = options_.gray_output;
  colour_.setTo(as_scalar(options_.background_bgr, gray));
  lines_tested_ = 0;
  line_samples_ = 0;
  const Eigen::Matrix3d R = T_world_camera.linear();
  const Eigen::Vector3d o = T_world_camera.translation();
  camera_height_m_ = std::abs(o.z());
  if (o.z() == 0.0) {  // in the floor's plane: every ray meets it at t = 0 or never
    floor_.setTo(0);
    return;
  }
  // Ray r = (x/z, y/z, 1), world direction d = R r. Floor hit t = -o_z / d_z,
  // point (x, y) = (o_x d_z - o_z d_x, o_y d_z - o_z d_y) / d_z. With
  // s = -sign(o_z) the homogeneous rows below give W = s d_z > 0 exactly when
  // t > 0, and then t = |o_z| / W, x = X / W, y = Y / W.
  const double s = o.z() > 0.0 ? -1.0 : 1.0;
  const Eigen::RowVector3d hW = s * R.row(2);
  const Eigen::RowVector3d hX = s * (o.x() * R.row(2) - o.z() * R.row(0));
  const Eigen::RowVector3d hY = s * (o.y() * R.row(2) - o.z() * R.row(1));
  const auto affine = [](const Eigen::RowVector3d& h) { return cv::Matx13d(h(0), h(1), h(2)); };
  cv::transform(rays_.rays32(), w_, affine(hW));
  // The reference's tests: |d_z| >= kParallel and t = |o_z| / W > kMinDepth.
  cv::inRange(w_, cv::Scalar(kParallel), cv::Scalar(camera_height_m_ / kMinDepth), floor_);
  colour_.setTo(as_scalar(tile_bgr_, gray), floor_);

  // Only the rows of samples that see some floor need the line tests (the
  // marker camera's upper rows often see only the background).
  joint_.setTo(0);
  cv::reduce(floor_, floor_rows_, 1, cv::REDUCE_MAX);
  int first_row = -1, last_row = -1;
  for (int r = 0; r < floor_rows_.rows; ++r) {
    if (floor_rows_.at<std::uint8_t>(r) == 0) continue;
    if (first_row < 0) first_row = r;
    last_row = r;
  }
  if (first_row < 0) return;
  const cv::Rect floor_rows(0, first_row, rays_.sample_cols(), last_row - first_row + 1);
  // Joint: |l^T H r| <= half_width W (Eq. 2.9 times W > 0).
  cv::Mat hi = hi_(floor_rows), lo = lo_(floor_rows);
  w_(floor_rows).convertTo(hi, CV_32F, half_width_m_);
  w_(floor_rows).convertTo(lo, CV_32F, -half_width_m_);
  for (const Line& l : lines_) {
    const Eigen::RowVector3d g = l.cos_a * hX + l.sin_a * hY - l.rho_m * hW;
    // The joint's samples lie in a band of the (x/z, y/z) plane between the
    // lines (g -/+ half_width hW) r = 0; its box over the view bounds the
    // samples to test (none: the joint is out of view).
    cv::Rect box;
    if (!band_box(g - half_width_m_ * hW, -g - half_width_m_ * hW, box)) continue;
    box &= floor_rows;
    if (box.empty()) continue;
    cv::Mat num = num_(box), hit = hit_(box), joint = joint_(box);
    cv::transform(rays_.rays32()(box), num, affine(g));
    cv::inRange(num, lo_(box), hi_(box), hit);
    cv::bitwise_or(joint, hit, joint);
    ++lines_tested_;
    line_samples_ += static_cast<std::size_t>(box.area());
  }
  cv::bitwise_and(joint_, floor_, joint_);
  colour_.setTo(as_scalar(joint_bgr_, gray), joint_);
  if (!lighting_.even()) light_floor(hW, hX, hY, first_row, last_row);
}

// Each floor sample's colour times the light where its ray meets the floor
// (x = X / W, y = Y / W, as above). O(samples seeing the floor), no allocation.
void CameraFrameRenderer::light_floor(const Eigen::RowVector3d& hW, const Eigen::RowVector3d& hX,
                                      const Eigen::RowVector3d& hY, int first_row, int last_row) {
  const int channels = colour_.channels();
  for (int r = first_row; r <= last_row; ++r) {
    const std::uint8_t* on_floor = floor_.ptr<std::uint8_t>(r);
    const cv::Vec2d* ray = rays_.rays64().ptr<cv::Vec2d>(r);
    float* colour = colour_.ptr<float>(r);
    for (int c = 0; c < colour_.cols; ++c) {
      if (on_floor[c] == 0) continue;
      const Eigen::Vector3d v(ray[c][0], ray[c][1], 1.0);
      const double W = hW.dot(v);
      const auto light = static_cast<float>(lighting_.at(hX.dot(v) / W, hY.dot(v) / W));
      for (int k = 0; k < channels; ++k) colour[c * channels + k] *= light;
    }
  }
}

void CameraFrameRenderer::render_patch(const Eigen::Isometry3d& T_camera_world, const FlatPatch& patch) {
  const Eigen::Isometry3d T_camera_patch = T_camera_world * patch.T_world_patch;
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  cv::Rect box;
  if (!normalised_box(T_camera_patch, patch.bounds, x_min, x_max, y_min, y_max) ||
      !rays_.sample_box(x_min, x_max, y_min, y_max, box)) {
    return;
  }
  patch_samples_ += static_cast<std::size_t>(box.area());
  // Plane z = 0 of the patch in the camera frame: normal n, origin p, axes a,
  // b. Ray r = (x/z, y/z, 1) meets it at t = (n.p) / (n.r), plane coordinates
  // a.(t r - p) = ((n.p) a - (a.p) n).r / (n.r) and likewise for b: one
  // homography per patch, evaluated over the sample rectangle by OpenCV.
  const Eigen::Matrix3d Rcp = T_camera_patch.linear();
  const Eigen::Vector3d n = Rcp.col(2), a = Rcp.col(0), b = Rcp.col(1), p = T_camera_patch.translation();
  const double n_dot_p = n.dot(p);
  const Eigen::Vector3d hx = n_dot_p * a - a.dot(p) * n, hy = n_dot_p * b - b.dot(p) * n;
  const auto affine = [](const Eigen::Vector3d& h) { return cv::Matx13d(h(0), h(1), h(2)); };
  const cv::Mat rays = rays_.rays32()(box);
  cv::Mat denom = num_(box), x = x_(box), y = y_(box), t = lo_(box), depth = depth_(box);
  cv::Mat inside = hit_(box), test = joint_(box);
  cv::transform(rays, denom, affine(n));
  cv::transform(rays, x, affine(hx));
  cv::transform(rays, y, affine(hy));
  cv::divide(x, denom, x);
  cv::divide(y, denom, y);
  cv::divide(n_dot_p, denom, t);
  // The reference's tests: in the bounds, in front (t > kMinDepth), nearer
  // than anything so far (t < depth; the floor's t to begin with). A ray
  // parallel to the patch has n.r = 0: t and x, y are then infinite or NaN
  // and fail these tests, as the reference skips it.
  const PlaneBounds& bd = patch.bounds;
  cv::inRange(x, cv::Scalar(bd.x_min_m), cv::Scalar(bd.x_max_m), inside);
  cv::inRange(y, cv::Scalar(bd.y_min_m), cv::Scalar(bd.y_max_m), test);
  cv::bitwise_and(inside, test, inside);
  cv::compare(t, cv::Scalar(kMinDepth), test, cv::CMP_GT);
  cv::bitwise_and(inside, test, inside);
  cv::compare(t, depth, test, cv::CMP_LT);
  cv::bitwise_and(inside, test, inside);
  t.copyTo(depth, inside);
  cv::Mat colour = colour_(box);
  const bool gray = options_.gray_output;
  colour.setTo(as_scalar(patch.bgr, gray), inside);
  if (patch.shade == FlatPatch::Shade::kRhombus) {
    // patch_colour(): |x| / half_w + |y| / half_h <= 1 inside the rhombus.
    cv::absdiff(x, cv::Scalar(0.0), x);
    cv::absdiff(y, cv::Scalar(0.0), y);
    cv::addWeighted(x, 1.0 / patch.half_w_m, y, 1.0 / patch.half_h_m, 0.0, x);
    cv::compare(x, cv::Scalar(1.0), test, cv::CMP_LE);
    cv::bitwise_and(inside, test, inside);
    colour.setTo(as_scalar(patch.inside_bgr, gray), inside);
  }
}

void CameraFrameRenderer::render(const Eigen::Isometry3d& T_world_camera, std::span<const FlatPatch> patches,
                                 double noise_sigma_gray, std::uint32_t noise_seed, cv::Mat& out) {
  for (const FlatPatch& p : patches) {
    if (!finite_bounds(p.bounds)) throw std::invalid_argument("camera frame renderer: a patch has infinite bounds");
    if (p.shade == FlatPatch::Shade::kRhombus && !(p.half_w_m > 0.0 && p.half_h_m > 0.0))
      throw std::invalid_argument("camera frame renderer: a rhombus patch needs positive half diagonals");
  }
  render_floor(T_world_camera);
  patch_samples_ = 0;
  if (!patches.empty()) {
    // Depth of the floor hit (t = |o_z| / W), infinite where there is none.
    cv::divide(camera_height_m_, w_, depth_);
    cv::bitwise_not(floor_, not_floor_);
    depth_.setTo(cv::Scalar(std::numeric_limits<double>::infinity()), not_floor_);
    const Eigen::Isometry3d T_camera_world = T_world_camera.inverse();
    for (const FlatPatch& p : patches) render_patch(T_camera_world, p);
  }
  // N x N average (INTER_AREA at an integer factor is the block mean), then
  // the 0..255 scale, noise, rounding and saturation.
  if (rays_.supersample() > 1) {
    cv::resize(colour_, small_, small_.size(), 0.0, 0.0, cv::INTER_AREA);
  } else {
    colour_.copyTo(small_);
  }
  const int out_type = options_.gray_output ? CV_8UC1 : CV_8UC3;
  if (noise_sigma_gray > 0.0) {
    cv::RNG rng(noise_seed);
    rng.fill(noise_, cv::RNG::NORMAL, 0.0, noise_sigma_gray);
    cv::scaleAdd(small_, 255.0, noise_, small_);
    small_.convertTo(out, out_type);
  } else {
    small_.convertTo(out, out_type, 255.0);
  }
}

}  // namespace coopnav::sim
