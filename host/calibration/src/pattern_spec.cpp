#include "coopnav/calibration/pattern_spec.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace coopnav::calibration {
namespace {

bool parse_int(std::string_view s, int& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

bool parse_double(std::string_view s, double& out) {
  // std::from_chars for double is in libstdc++ 11+ (GCC 12 has it).
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

bool parse_pattern_spec(std::string_view text, PatternSpec& spec, std::string& error) {
  const std::string expected =
      "expected lines:COLSxROWS:SPACING_M (e.g. lines:9x9:0.02) or "
      "chessboard:COLSxROWS:SQUARE_M with inner corners (e.g. chessboard:9x6:0.025)";
  const std::size_t c1 = text.find(':');
  const std::size_t c2 = c1 == std::string_view::npos ? c1 : text.find(':', c1 + 1);
  if (c2 == std::string_view::npos) {
    error = "pattern '" + std::string(text) + "': " + expected;
    return false;
  }
  const std::string_view kind = text.substr(0, c1);
  const std::string_view size = text.substr(c1 + 1, c2 - c1 - 1);
  const std::string_view spacing = text.substr(c2 + 1);
  PatternSpec s;
  if (kind == "lines") {
    s.kind = PatternKind::kLineGrid;
  } else if (kind == "chessboard") {
    s.kind = PatternKind::kChessboard;
  } else {
    error = "pattern kind '" + std::string(kind) + "' unknown: " + expected;
    return false;
  }
  const std::size_t x = size.find('x');
  if (x == std::string_view::npos || !parse_int(size.substr(0, x), s.cols) || !parse_int(size.substr(x + 1), s.rows)) {
    error = "pattern size '" + std::string(size) + "' is not COLSxROWS: " + expected;
    return false;
  }
  if (s.cols < kMinPatternLines || s.rows < kMinPatternLines || s.cols > kMaxPatternLines ||
      s.rows > kMaxPatternLines) {
    error = "pattern size '" + std::string(size) + "': COLS and ROWS must be in " + std::to_string(kMinPatternLines) +
            ".." + std::to_string(kMaxPatternLines);
    return false;
  }
  if (!parse_double(spacing, s.spacing_m) || !(s.spacing_m > 0.0) || !std::isfinite(s.spacing_m)) {
    error = "pattern spacing '" + std::string(spacing) + "' is not a positive length in metres: " + expected;
    return false;
  }
  spec = s;
  return true;
}

std::vector<Eigen::Vector2d> pattern_points(const PatternSpec& spec) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(static_cast<std::size_t>(spec.cols * spec.rows));
  for (int r = 0; r < spec.rows; ++r) {
    for (int c = 0; c < spec.cols; ++c) {
      points.emplace_back(c * spec.spacing_m, r * spec.spacing_m);
    }
  }
  return points;
}

std::string to_string(const PatternSpec& spec) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s:%dx%d:%g", spec.kind == PatternKind::kLineGrid ? "lines" : "chessboard", spec.cols,
                spec.rows, spec.spacing_m);
  return buf;
}

}  // namespace coopnav::calibration
