// coopnav/vision/image_line.hpp — geometry of a (rho, theta) line in an image
// (Eq. 2.9: rho = x cos(theta) + y sin(theta), x = column, y = row, origin at
// the centre of the top-left pixel). Constant time, no allocation, real-time safe.
#pragma once

#include <Eigen/Core>

namespace coopnav::vision {

// The part of the line inside the image rectangle [-0.5, w - 0.5] x [-0.5, h - 0.5]:
// its two end points, p0 before p1 along the direction (-sin(theta), cos(theta)).
// Returns false (outputs untouched) when the line misses the image or touches
// it in a single point.
bool clip_line_to_image(double rho_px, double theta_rad, int width_px, int height_px, Eigen::Vector2d& p0,
                        Eigen::Vector2d& p1) noexcept;

}  // namespace coopnav::vision
