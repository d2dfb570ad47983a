// coopnav/vision/rhombus_line_fit.hpp — a 2-D line fitted by incremental
// (total) least squares: each add() updates running sums in O(1); the line
// minimising the sum of squared perpendicular distances is available at any
// time in O(1) (thesis Table 4.2: "recalcule a reta considerando que U_i
// pertence a ela"). No allocation, real-time safe.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace coopnav::vision {

// The line n·p = offset with |n| = 1.
struct Line2d {
  Eigen::Vector2d normal{0.0, 1.0};
  double offset = 0.0;
  double distance(const Eigen::Vector2d& p) const noexcept { return std::abs(normal.dot(p) - offset); }
};

// Intersection of two lines; false (and `p` untouched) when they are parallel
// within |sin(angle)| < 1e-9.
bool intersect(const Line2d& a, const Line2d& b, Eigen::Vector2d& p) noexcept;

class IncrementalLineFit {
 public:
  void reset() noexcept { *this = IncrementalLineFit{}; }
  void add(const Eigen::Vector2d& p) noexcept;
  int count() const noexcept { return n_; }
  // Total-least-squares line through the points so far; needs count() >= 2.
  Line2d line() const noexcept;
  // RMS perpendicular distance of the points from line(), pixels.
  double rms() const noexcept;

 private:
  // Sums relative to the first point, for precision.
  Eigen::Vector2d origin_{0.0, 0.0};
  int n_ = 0;
  double sx_ = 0, sy_ = 0, sxx_ = 0, sxy_ = 0, syy_ = 0;
  void central_moments(double& cxx, double& cxy, double& cyy) const noexcept;
};

}  // namespace coopnav::vision
