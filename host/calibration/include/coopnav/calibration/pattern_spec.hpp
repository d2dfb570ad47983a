// coopnav/calibration/pattern_spec.hpp — which planar pattern a calibration
// uses, parsed from the command line's --pattern text, and its points.
//
//   lines:COLSxROWS:SPACING_M       the thesis's line grid (§4.3, Fig. 4.2):
//                                   COLS vertical and ROWS horizontal lines,
//                                   SPACING_M apart; COLS x ROWS intersections
//                                   (the thesis: lines:9x9:0.02, 81 points).
//   chessboard:COLSxROWS:SQUARE_M   a chessboard with COLS x ROWS *inner*
//                                   corners (OpenCV's patternSize), squares
//                                   SQUARE_M wide.
//
// Not real-time code (std::string, std::vector).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace coopnav::calibration {

inline constexpr int kMinPatternLines = 3;  // per direction, and inner corners per direction
inline constexpr int kMaxPatternLines = 64;

enum class PatternKind { kLineGrid, kChessboard };

struct PatternSpec {
  PatternKind kind = PatternKind::kLineGrid;
  int cols = 9;             // vertical lines / inner corners along a row
  int rows = 9;             // horizontal lines / inner corners along a column
  double spacing_m = 0.02;  // line spacing / square size
};

// Parses `text`; on failure returns false and sets `error` to a message that
// says what is wrong and what is expected.
bool parse_pattern_spec(std::string_view text, PatternSpec& spec, std::string& error);

// The pattern's points on its plane, row by row: point (r, c) at index
// r * cols + c is (c * spacing_m, r * spacing_m). The detectors return image
// points in this order. O(cols * rows).
std::vector<Eigen::Vector2d> pattern_points(const PatternSpec& spec);

// "lines:9x9:0.02"-style text of a spec.
std::string to_string(const PatternSpec& spec);

}  // namespace coopnav::calibration
