// coopnav/vision/rhombus_edge_lines.hpp — the four edge lines and vertices of
// the rhombus from the scanned boundary points (thesis Table 4.2).
//
// Upper points U_i (left to right): the line L^U_L starts from the leftmost
// points, L^U_R from the rightmost (the thesis: the two outermost; here the
// outer quarter, see the source); every other U_i joins the nearer of the two
// lines, which is refitted incrementally. Same for the lower points
// (L^D_L, L^D_R). The vertices are the intersections: left = L^U_L ∩ L^D_L,
// top = L^U_L ∩ L^U_R, right = L^U_R ∩ L^D_R, bottom = L^D_L ∩ L^D_R.
//
// Then two refits (an addition to the thesis, needed for ≤ 0.3 px): each point
// is assigned by the side of the top (bottom) vertex it lies on, and each line
// refitted from its points minus those near a vertex, where a column crosses
// two edges and the boundary estimate mixes them: columns shorter than
// min_clean_len_px (near the left/right vertices) and columns within
// vertex_exclusion_px of the top/bottom vertex. A line left with fewer than
// three points keeps its Table 4.2 fit.
//
// O(number of pairs), no allocation, real-time safe.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "coopnav/vision/rhombus_edge_scan.hpp"
#include "coopnav/vision/rhombus_line_fit.hpp"

namespace coopnav::vision {

inline constexpr std::size_t kMinRhombusColumns = 6;

enum RhombusEdge : std::uint8_t { kUpperLeft = 0, kUpperRight = 1, kLowerLeft = 2, kLowerRight = 3 };
enum RhombusVertex : std::uint8_t { kLeftVertex = 0, kTopVertex = 1, kRightVertex = 2, kBottomVertex = 3 };

struct EdgeLineConfig {
  double min_clean_len_px = 8.0;
  double vertex_exclusion_px = 2.0;
};

struct RhombusEdgeLines {
  std::array<Line2d, 4> lines;                 // indexed by RhombusEdge
  std::array<int, 4> point_count{};            // points in each final fit
  std::array<double, 4> rms_px{};              // RMS distance of those points from their line
  std::array<Eigen::Vector2d, 4> vertices_px;  // indexed by RhombusVertex (perimeter order)
};

// Returns false when there are fewer than kMinRhombusColumns pairs or two
// lines do not intersect.
bool fit_rhombus_edge_lines(std::span<const BoundaryPair> pairs, const EdgeLineConfig& config,
                            RhombusEdgeLines& out) noexcept;

}  // namespace coopnav::vision
