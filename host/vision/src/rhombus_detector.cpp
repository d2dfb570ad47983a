#include "coopnav/vision/rhombus_detector.hpp"

#include <algorithm>
#include <cmath>
#include <span>

namespace coopnav::vision {
namespace {

double polygon_area(const std::array<Eigen::Vector2d, 4>& v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[(i + 1) % 4];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

}  // namespace

const char* to_string(RhombusReject r) noexcept {
  switch (r) {
    case RhombusReject::kNone: return "none";
    case RhombusReject::kUnsupportedImage: return "unsupported image type";
    case RhombusReject::kNoMemberPixel: return "no marker-coloured pixel";
    case RhombusReject::kTouchesBorder: return "region touches the image border";
    case RhombusReject::kCapacityExceeded: return "too many columns";
    case RhombusReject::kTooFewColumns: return "too few columns";
    case RhombusReject::kEdgesNotStraight: return "edges not straight";
    case RhombusReject::kBadVertices: return "vertices inconsistent with the region";
    case RhombusReject::kAreaMismatch: return "area differs from the region's";
  }
  return "unknown";
}

RhombusDetector::RhombusDetector(const RhombusDetectorConfig& config) : config_(config), pairs_(kMaxRhombusColumns) {
  config_.max_attempts = std::clamp(config_.max_attempts, 1, kMaxRhombusAttemptsPerFrame);
  config_.scan.step_px = std::max(config_.scan.step_px, 1);
  config_.grid_step_px = std::max(config_.grid_step_px, 1);
}

bool RhombusDetector::validate(std::size_t count, const RhombusEdgeLines& e) noexcept {
  for (std::size_t i = 0; i < 4; ++i) {
    if (e.point_count[i] < 3 || !(e.rms_px[i] <= config_.max_line_rms_px)) {
      last_reject_ = RhombusReject::kEdgesNotStraight;
      return false;
    }
  }
  const auto& v = e.vertices_px;
  const double u_first = pairs_[0].upper_px.x(), u_last = pairs_[count - 1].upper_px.x();
  double v_min = pairs_[0].upper_px.y(), v_max = pairs_[0].lower_px.y(), scanned_area = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    v_min = std::min(v_min, pairs_[i].upper_px.y());
    v_max = std::max(v_max, pairs_[i].lower_px.y());
    scanned_area += (pairs_[i].lower_px.y() - pairs_[i].upper_px.y()) * config_.scan.step_px;
  }
  const double end_tol = config_.end_tolerance_px + config_.scan.step_px + 0.05 * (u_last - u_first);
  const bool ends_ok =
      std::abs(v[kLeftVertex].x() - u_first) <= end_tol && std::abs(v[kRightVertex].x() - u_last) <= end_tol;
  const bool top_ok = v[kTopVertex].x() > u_first && v[kTopVertex].x() < u_last &&
                      std::abs(v[kTopVertex].y() - v_min) <= config_.end_tolerance_px;
  const bool bottom_ok = v[kBottomVertex].x() > u_first && v[kBottomVertex].x() < u_last &&
                         std::abs(v[kBottomVertex].y() - v_max) <= config_.end_tolerance_px;
  const bool order_ok = v[kTopVertex].y() < std::min(v[kLeftVertex].y(), v[kRightVertex].y()) &&
                        v[kBottomVertex].y() > std::max(v[kLeftVertex].y(), v[kRightVertex].y());
  if (!(ends_ok && top_ok && bottom_ok && order_ok)) {
    last_reject_ = RhombusReject::kBadVertices;
    return false;
  }
  // Columns stand for Δx-wide strips; the strip beyond each end column is missing.
  const double quad_area = polygon_area(v);
  if (!(std::abs(quad_area / std::max(scanned_area, 1e-9) - 1.0) <= config_.max_area_mismatch)) {
    last_reject_ = RhombusReject::kAreaMismatch;
    return false;
  }
  return true;
}

bool RhombusDetector::attempt(const cv::Mat& image, const Eigen::Vector2d& seed, RhombusDetection& out) noexcept {
  ++attempts_;
  std::size_t count = 0;
  const EdgeScanStatus s =
      scan_rhombus_edges(image, config_.membership, config_.scan, seed, std::span<BoundaryPair>(pairs_), count);
  bool ok = false;
  RhombusEdgeLines edges;
  if (s == EdgeScanStatus::kTouchesBorder) {
    last_reject_ = RhombusReject::kTouchesBorder;
  } else if (s == EdgeScanStatus::kCapacityExceeded) {
    last_reject_ = RhombusReject::kCapacityExceeded;
    ++capacity_exceeded_;
  } else if (s == EdgeScanStatus::kSeedOutside) {
    last_reject_ = RhombusReject::kNoMemberPixel;
  } else if (!fit_rhombus_edge_lines(std::span<const BoundaryPair>(pairs_.data(), count), config_.lines, edges)) {
    last_reject_ = RhombusReject::kTooFewColumns;
  } else {
    ok = validate(count, edges);
  }
  if (!ok) {
    // Remember the failed region so the re-acquisition does not try it again.
    Box b{seed.x(), seed.x(), seed.y(), seed.y()};
    for (std::size_t i = 0; i < count; ++i) {
      b.u_min = std::min(b.u_min, pairs_[i].upper_px.x() - config_.scan.step_px);
      b.u_max = std::max(b.u_max, pairs_[i].upper_px.x() + config_.scan.step_px);
      b.v_min = std::min(b.v_min, pairs_[i].upper_px.y() - 1.0);
      b.v_max = std::max(b.v_max, pairs_[i].lower_px.y() + 1.0);
    }
    rejected_.push_back(b);  // full: the region is tried again (attempts are bounded anyway)
    return false;
  }
  out.vertices_px = edges.vertices_px;
  out.centroid_px = 0.25 * (edges.vertices_px[0] + edges.vertices_px[1] + edges.vertices_px[2] + edges.vertices_px[3]);
  out.edge_rms_px = edges.rms_px;
  out.edge_points = edges.point_count;
  out.columns = static_cast<int>(count);
  out.attempts = attempts_;
  last_reject_ = RhombusReject::kNone;
  return true;
}

bool RhombusDetector::already_rejected(const Eigen::Vector2d& p) const noexcept {
  for (const Box& b : rejected_) {
    if (p.x() >= b.u_min && p.x() <= b.u_max && p.y() >= b.v_min && p.y() <= b.v_max) return true;
  }
  return false;
}

bool RhombusDetector::try_seed(const cv::Mat& image, const Eigen::Vector2d& p, RhombusDetection& out) noexcept {
  const int u = static_cast<int>(std::lround(p.x())), v = static_cast<int>(std::lround(p.y()));
  if (u < 0 || v < 0 || u >= image.cols || v >= image.rows) return false;
  if (!is_member(image, u, v, config_.membership) || already_rejected(p)) return false;
  return attempt(image, p, out);
}

RhombusStatus RhombusDetector::detect(const cv::Mat& image, RhombusDetection& out) noexcept {
  attempts_ = 0;
  rejected_.clear();
  last_reject_ = RhombusReject::kNoMemberPixel;
  if (!supported_marker_image(image)) {
    last_reject_ = RhombusReject::kUnsupportedImage;
    has_track_ = false;
    return RhombusStatus::kNotFound;
  }
  auto found = [&] {
    p0_px_ = out.centroid_px;
    has_track_ = true;
    return RhombusStatus::kFound;
  };
  if (has_track_) {
    if (try_seed(image, p0_px_, out)) return found();
    // Rings around the previous P0, 8 probes each.
    for (int ring = 1; ring <= config_.reacquire_rings && attempts_ < config_.max_attempts; ++ring) {
      const double r = ring * config_.reacquire_ring_step_px;
      for (int k = 0; k < 8 && attempts_ < config_.max_attempts; ++k) {
        const double a = k * (2.0 * 3.14159265358979323846 / 8.0);
        if (try_seed(image, p0_px_ + r * Eigen::Vector2d(std::cos(a), std::sin(a)), out)) return found();
      }
    }
  }
  // Grid over the whole image.
  const int g = config_.grid_step_px;
  for (int v = g / 2; v < image.rows && attempts_ < config_.max_attempts; v += g) {
    for (int u = g / 2; u < image.cols && attempts_ < config_.max_attempts; u += g) {
      if (try_seed(image, Eigen::Vector2d(u, v), out)) return found();
    }
  }
  has_track_ = false;
  return RhombusStatus::kNotFound;
}

}  // namespace coopnav::vision
