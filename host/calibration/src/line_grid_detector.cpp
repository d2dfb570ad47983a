#include "coopnav/calibration/line_grid_detector.hpp"

#include <algorithm>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "coopnav/calibration/crossing_refiner.hpp"

namespace coopnav::calibration {
namespace {

// Distance from crossing (r, c) to its nearest 4-neighbour in the coarse grid.
double nearest_neighbour_px(const std::vector<Eigen::Vector2d>& p, int cols, int rows, int r, int c) {
  double best = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d& q = p[static_cast<std::size_t>(r * cols + c)];
  const int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
  for (int k = 0; k < 4; ++k) {
    const int rr = r + dr[k], cc = c + dc[k];
    if (rr < 0 || rr >= rows || cc < 0 || cc >= cols) continue;
    best = std::min(best, (p[static_cast<std::size_t>(rr * cols + cc)] - q).norm());
  }
  return best;
}

}  // namespace

const char* describe(LineGridStatus status) noexcept {
  switch (status) {
    case LineGridStatus::kFound: return "found";
    case LineGridStatus::kBadImage: return "not an 8-bit gray or BGR image";
    case LineGridStatus::kLinesNotFound: return "the pattern's lines were not found";
    case LineGridStatus::kCrossingOutside: return "the pattern is not entirely inside the image";
    case LineGridStatus::kRefinementFailed: return "an intersection could not be refined";
  }
  return "unknown status";
}

LineGridStatus detect_line_grid(const cv::Mat& image, int cols, int rows, const LineGridOptions& options,
                                std::vector<Eigen::Vector2d>& points_px) {
  if (image.empty() || image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    return LineGridStatus::kBadImage;
  }
  cv::Mat gray;
  if (image.channels() == 3) {
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  } else {
    gray = image;
  }
  // Line strength: black-hat with a disc wider than the widest line.
  const int k = 2 * options.max_line_width_px + 1;
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
  cv::Mat blackhat;
  cv::morphologyEx(gray, blackhat, cv::MORPH_BLACKHAT, disc, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::Mat binary;
  const double otsu = cv::threshold(blackhat, binary, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);

  GridLines lines;
  if (find_grid_lines(binary, cols, rows, options.lines, lines) != GridLinesStatus::kOk) {
    return LineGridStatus::kLinesNotFound;
  }

  // Coarse crossings, row by row.
  std::vector<Eigen::Vector2d> coarse(static_cast<std::size_t>(cols * rows));
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      Eigen::Vector2d p;
      if (!intersect(lines.columns[static_cast<std::size_t>(c)], lines.rows[static_cast<std::size_t>(r)], p)) {
        return LineGridStatus::kLinesNotFound;
      }
      if (p.x() < 0 || p.y() < 0 || p.x() > gray.cols - 1 || p.y() > gray.rows - 1) {
        return LineGridStatus::kCrossingOutside;
      }
      coarse[static_cast<std::size_t>(r * cols + c)] = p;
    }
  }

  cv::Mat strength;
  blackhat.convertTo(strength, CV_32F);
  CrossingOptions crossing;
  crossing.weight_floor = 0.5 * otsu;
  std::vector<Eigen::Vector2d> refined(coarse.size());
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r * cols + c);
      const double radius = std::clamp(options.window_fraction * nearest_neighbour_px(coarse, cols, rows, r, c),
                                       options.min_window_radius_px, options.max_window_radius_px);
      CrossingEstimate e{coarse[i], lines.columns[static_cast<std::size_t>(c)].direction(),
                         lines.rows[static_cast<std::size_t>(r)].direction()};
      const CrossingStatus s = refine_crossing(strength, radius, crossing, e);
      if (s == CrossingStatus::kOutsideImage) return LineGridStatus::kCrossingOutside;
      if (s != CrossingStatus::kOk) return LineGridStatus::kRefinementFailed;
      refined[i] = e.point_px;
    }
  }
  points_px = std::move(refined);
  return LineGridStatus::kFound;
}

}  // namespace coopnav::calibration
