#include "coopnav/vision/rhombus_edge_lines.hpp"

#include <cmath>

namespace coopnav::vision {
namespace {

constexpr std::uint8_t kUpperRightBit = 1;  // label bit set: U_i belongs to L^U_R (else L^U_L)
constexpr std::uint8_t kLowerRightBit = 2;  // label bit set: D_i belongs to L^D_R (else L^D_L)

const Eigen::Vector2d& point_of(const BoundaryPair& p, bool upper) { return upper ? p.upper_px : p.lower_px; }

// Table 4.2, steps 1–3 (upper, upper = true) or step 4 (lower).
void assign_points(std::span<const BoundaryPair> pairs, bool upper, std::span<std::uint8_t> labels,
                   IncrementalLineFit& left, IncrementalLineFit& right) {
  const std::size_t n = pairs.size();
  const std::uint8_t right_bit = upper ? kUpperRightBit : kLowerRightBit;
  left.reset();
  right.reset();
  left.add(point_of(pairs[0], upper));
  left.add(point_of(pairs[1], upper));
  right.add(point_of(pairs[n - 1], upper));
  right.add(point_of(pairs[n - 2], upper));
  labels[n - 1] = static_cast<std::uint8_t>(labels[n - 1] | right_bit);
  labels[n - 2] = static_cast<std::uint8_t>(labels[n - 2] | right_bit);
  for (std::size_t i = 2; i + 2 < n; ++i) {
    const Eigen::Vector2d& p = point_of(pairs[i], upper);
    if (left.line().distance(p) < right.line().distance(p)) {
      left.add(p);
    } else {
      right.add(p);
      labels[i] = static_cast<std::uint8_t>(labels[i] | right_bit);
    }
  }
}

bool compute_vertices(RhombusEdgeLines& e) {
  return intersect(e.lines[kUpperLeft], e.lines[kLowerLeft], e.vertices_px[kLeftVertex]) &&
         intersect(e.lines[kUpperLeft], e.lines[kUpperRight], e.vertices_px[kTopVertex]) &&
         intersect(e.lines[kUpperRight], e.lines[kLowerRight], e.vertices_px[kRightVertex]) &&
         intersect(e.lines[kLowerLeft], e.lines[kLowerRight], e.vertices_px[kBottomVertex]);
}

}  // namespace

bool fit_rhombus_edge_lines(std::span<const BoundaryPair> pairs, const EdgeLineConfig& config,
                            std::span<std::uint8_t> labels, RhombusEdgeLines& out) noexcept {
  const std::size_t n = pairs.size();
  if (n < kMinRhombusColumns || labels.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i) labels[i] = 0;

  std::array<IncrementalLineFit, 4> fit;
  assign_points(pairs, true, labels, fit[kUpperLeft], fit[kUpperRight]);
  assign_points(pairs, false, labels, fit[kLowerLeft], fit[kLowerRight]);
  for (std::size_t e = 0; e < 4; ++e) {
    out.lines[e] = fit[e].line();
    out.point_count[e] = fit[e].count();
    out.rms_px[e] = fit[e].rms();
  }
  if (!compute_vertices(out)) return false;

  // Refit away from the vertices.
  std::array<IncrementalLineFit, 4> clean;
  const double top_u = out.vertices_px[kTopVertex].x(), bottom_u = out.vertices_px[kBottomVertex].x();
  for (std::size_t i = 0; i < n; ++i) {
    const BoundaryPair& p = pairs[i];
    if ((p.upper_px - p.lower_px).norm() < config.min_clean_len_px) continue;
    const double u = p.upper_px.x();
    if (std::abs(u - top_u) > config.vertex_exclusion_px) {
      clean[(labels[i] & kUpperRightBit) ? kUpperRight : kUpperLeft].add(p.upper_px);
    }
    if (std::abs(u - bottom_u) > config.vertex_exclusion_px) {
      clean[(labels[i] & kLowerRightBit) ? kLowerRight : kLowerLeft].add(p.lower_px);
    }
  }
  RhombusEdgeLines refined = out;
  for (std::size_t e = 0; e < 4; ++e) {
    if (clean[e].count() < 3) continue;
    refined.lines[e] = clean[e].line();
    refined.point_count[e] = clean[e].count();
    refined.rms_px[e] = clean[e].rms();
  }
  if (compute_vertices(refined)) out = refined;
  return true;
}

}  // namespace coopnav::vision
