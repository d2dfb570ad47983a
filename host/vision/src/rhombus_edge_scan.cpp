#include "coopnav/vision/rhombus_edge_scan.hpp"

#include <algorithm>
#include <cmath>

namespace coopnav::vision {
namespace {

// Sub-pixel position (row) of the boundary that lies between member row
// `r_in` and non-member row r_in + dir (dir = -1 up, +1 down) in column u.
// `inside_extent` bounds how far inside the level may be read (half the run).
double subpixel_boundary_row(const cv::Mat& img, const RhombusMembership& m, int u, int r_in, int dir, int level_offset,
                             int inside_extent) {
  const int rows = img.rows;
  auto score = [&](int r) { return membership_score(img, u, std::clamp(r, 0, rows - 1), m); };
  const int in_offset = std::clamp(inside_extent, 0, level_offset);
  const float inside_level = score(r_in - dir * in_offset);
  const float outside_level = score(r_in + dir * (1 + level_offset));
  float tau = 0.5f * (inside_level + outside_level);
  if (!(inside_level > tau)) tau = m.threshold;  // no contrast to split: fall back to the global threshold

  // Find j with score(j) >= tau > score(j + dir), starting at the member/non-member step.
  int j = r_in;
  for (int s = 0; s < level_offset && score(j) < tau && j - dir >= 0 && j - dir < rows; ++s) j -= dir;
  for (int s = 0; s < level_offset && score(j + dir) >= tau && j + 2 * dir >= 0 && j + 2 * dir < rows; ++s) {
    j += dir;
  }
  const float s_in = score(j), s_out = score(j + dir);
  const float drop = s_in - s_out;
  const double t = drop > 0.0f ? std::clamp(static_cast<double>((s_in - tau) / drop), 0.0, 1.0) : 0.5;
  return static_cast<double>(j) + dir * t;
}

enum class ColumnResult { kOk, kOutside, kBorder };

// Searches column u from row r (a member) up and down (Table 4.1, step 3a).
ColumnResult scan_column(const cv::Mat& img, const RhombusMembership& m, const EdgeScanConfig& c, int u, int r,
                         BoundaryPair& pair) {
  if (u < 0 || u >= img.cols || r < 0 || r >= img.rows) return ColumnResult::kBorder;
  if (!is_member(img, u, r, m)) return ColumnResult::kOutside;
  if (u == 0 || u == img.cols - 1) return ColumnResult::kBorder;
  int top = r;
  while (top > 0 && is_member(img, u, top - 1, m)) --top;
  int bottom = r;
  while (bottom < img.rows - 1 && is_member(img, u, bottom + 1, m)) ++bottom;
  if (top == 0 || bottom == img.rows - 1) return ColumnResult::kBorder;
  const int half_run = (bottom - top) / 2;
  const double u_px = static_cast<double>(u);
  pair.upper_px = {u_px, subpixel_boundary_row(img, m, u, top, -1, c.level_offset_px, half_run)};
  pair.lower_px = {u_px, subpixel_boundary_row(img, m, u, bottom, +1, c.level_offset_px, half_run)};
  return ColumnResult::kOk;
}

// One direction of Table 4.1 (dir = +1: steps 2–3, right; -1: steps 4–5, left),
// starting at point p. Appends to out[count ...].
EdgeScanStatus scan_direction(const cv::Mat& img, const RhombusMembership& m, const EdgeScanConfig& c,
                              Eigen::Vector2d p, int dir, std::span<BoundaryPair> out, std::size_t& count) {
  const double step = static_cast<double>(std::max(c.step_px, 1) * dir);
  for (;;) {
    BoundaryPair pair;
    const ColumnResult r =
        scan_column(img, m, c, static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())), pair);
    if (r == ColumnResult::kBorder) return EdgeScanStatus::kTouchesBorder;
    if (r == ColumnResult::kOutside) return EdgeScanStatus::kOk;                            // P_k left the marker
    if ((pair.upper_px - pair.lower_px).norm() < c.min_len_px) return EdgeScanStatus::kOk;  // step 3b
    if (count >= out.size()) return EdgeScanStatus::kCapacityExceeded;
    out[count++] = pair;
    p = 0.5 * (pair.upper_px + pair.lower_px) + Eigen::Vector2d(step, 0.0);  // step 3c
  }
}

}  // namespace

EdgeScanStatus scan_rhombus_edges(const cv::Mat& image, const RhombusMembership& membership,
                                  const EdgeScanConfig& config, const Eigen::Vector2d& seed_px,
                                  std::span<BoundaryPair> out, std::size_t& count) noexcept {
  count = 0;
  const int u0 = static_cast<int>(std::lround(seed_px.x())), v0 = static_cast<int>(std::lround(seed_px.y()));
  if (!supported_marker_image(image) || u0 < 0 || v0 < 0 || u0 >= image.cols || v0 >= image.rows ||
      !is_member(image, u0, v0, membership)) {
    return EdgeScanStatus::kSeedOutside;
  }
  // Left first (it includes P0's column), then reversed so the buffer runs left to right.
  EdgeScanStatus s = scan_direction(image, membership, config, seed_px, -1, out, count);
  std::reverse(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(count));
  if (s != EdgeScanStatus::kOk) return s;
  if (count == 0) return EdgeScanStatus::kOk;
  const Eigen::Vector2d p_right = 0.5 * (out[count - 1].upper_px + out[count - 1].lower_px) +
                                  Eigen::Vector2d(static_cast<double>(std::max(config.step_px, 1)), 0.0);
  return scan_direction(image, membership, config, p_right, +1, out, count);
}

}  // namespace coopnav::vision
