#include "coopnav/vision/line_refine.hpp"

#include <cmath>
#include <cstdint>

namespace coopnav::vision {

bool refine_line(const cv::Mat& binary, double band_px, double& rho_px, double& theta_rad) noexcept {
  if (binary.type() != CV_8UC1) return false;
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (int y = 0; y < binary.rows; ++y) {
    const std::uint8_t* row = binary.ptr<std::uint8_t>(y);
    for (int x = 0; x < binary.cols; ++x) {
      if (row[x] == 0 || std::abs(x * c + y * s - rho_px) > band_px) continue;
      n += 1;
      sx += x;
      sy += y;
      sxx += static_cast<double>(x) * x;
      sxy += static_cast<double>(x) * y;
      syy += static_cast<double>(y) * y;
    }
  }
  if (n < kMinRefinePixels) return false;
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cxy = sxy / n - mx * my, cyy = syy / n - my * my;
  // Normal = eigenvector of the smaller eigenvalue of the scatter matrix.
  const double axis = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);  // direction of the major axis
  double nx = -std::sin(axis), ny = std::cos(axis);
  if (nx * c + ny * s < 0.0) {
    nx = -nx;
    ny = -ny;
  }
  theta_rad = std::atan2(ny, nx);
  rho_px = nx * mx + ny * my;
  return true;
}

}  // namespace coopnav::vision
