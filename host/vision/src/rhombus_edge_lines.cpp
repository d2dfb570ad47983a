#include "coopnav/vision/rhombus_edge_lines.hpp"

#include <algorithm>
#include <cmath>

namespace coopnav::vision {
namespace {

constexpr int kRefitPasses = 2;

const Eigen::Vector2d& point_of(const BoundaryPair& p, bool upper) { return upper ? p.upper_px : p.lower_px; }

// Table 4.2, steps 1–3 (upper = true) or step 4 (lower). The thesis starts
// each line from the two outermost points; with Δx = 1 px those are 1 px apart
// next to a vertex and their line's direction is mostly noise, so here each
// line starts from the outer quarter of the points (at least two). The
// remaining points, left to right, join the nearer line, refitted each time.
void assign_points(std::span<const BoundaryPair> pairs, bool upper, IncrementalLineFit& left,
                   IncrementalLineFit& right) {
  const std::size_t n = pairs.size();
  const std::size_t quarter = std::max<std::size_t>(2, n / 4);
  left.reset();
  right.reset();
  for (std::size_t i = 0; i < quarter; ++i) {
    left.add(point_of(pairs[i], upper));
    right.add(point_of(pairs[n - 1 - i], upper));
  }
  for (std::size_t i = quarter; i + quarter < n; ++i) {
    const Eigen::Vector2d& p = point_of(pairs[i], upper);
    if (left.line().distance(p) < right.line().distance(p)) {
      left.add(p);
    } else {
      right.add(p);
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
                            RhombusEdgeLines& out) noexcept {
  const std::size_t n = pairs.size();
  if (n < kMinRhombusColumns) return false;

  std::array<IncrementalLineFit, 4> fit;
  assign_points(pairs, true, fit[kUpperLeft], fit[kUpperRight]);
  assign_points(pairs, false, fit[kLowerLeft], fit[kLowerRight]);
  for (std::size_t e = 0; e < 4; ++e) {
    out.lines[e] = fit[e].line();
    out.point_count[e] = fit[e].count();
    out.rms_px[e] = fit[e].rms();
  }
  if (!compute_vertices(out)) return false;

  // Refit away from the vertices, each point assigned by the side of the
  // top (bottom) vertex it lies on; twice, as the vertices move.
  for (int pass = 0; pass < kRefitPasses; ++pass) {
    std::array<IncrementalLineFit, 4> clean;
    const double top_u = out.vertices_px[kTopVertex].x(), bottom_u = out.vertices_px[kBottomVertex].x();
    for (const BoundaryPair& p : pairs) {
      if ((p.upper_px - p.lower_px).norm() < config.min_clean_len_px) continue;
      const double u = p.upper_px.x();
      if (std::abs(u - top_u) > config.vertex_exclusion_px) clean[u < top_u ? kUpperLeft : kUpperRight].add(p.upper_px);
      if (std::abs(u - bottom_u) > config.vertex_exclusion_px) {
        clean[u < bottom_u ? kLowerLeft : kLowerRight].add(p.lower_px);
      }
    }
    RhombusEdgeLines refined = out;
    for (std::size_t e = 0; e < 4; ++e) {
      if (clean[e].count() < 3) continue;
      refined.lines[e] = clean[e].line();
      refined.point_count[e] = clean[e].count();
      refined.rms_px[e] = clean[e].rms();
    }
    if (!compute_vertices(refined)) break;
    out = refined;
  }
  return true;
}

}  // namespace coopnav::vision
