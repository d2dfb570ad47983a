// coopnav/vision/floor_line_covariance.hpp — the measurement covariance Q_t of
// a floor line (ρM, αM) in the robot frame (the input of Eq. 3.25–3.27's
// update), from the image segment it was measured on.
//
// Each end of the image segment is uncertain by sigma_px along the image
// normal, i.e. by e_i ~ N(0, σ_i²) metres across the floor line (σ_i from the
// local scale of the image -> floor homography). Then δα = (e1 − e0)/D and δρ
// is the offset interpolated at the foot of the perpendicular from the robot
// origin. Plus constant floor terms (sigma_rho_m, sigma_alpha_rad) for what
// this ignores (joint width, calibration).
//
// O(1), no allocation, no exceptions: real-time safe.
#pragma once

#include <Eigen/Core>

#include "coopnav/vision/floor_lines.hpp"

namespace coopnav::vision {

struct FloorLineNoise {
  double sigma_image_px = 0.7;
  double sigma_rho_m = 0.003;
  double sigma_alpha_rad = 0.0035;
};

// p0_px, p1_px: the ends of the line's segment inside the image; `line`: its
// (ρM, αM). Returns the zero matrix (which the EKF rejects as invalid) when an
// end does not map to the floor or the segment is degenerate on the floor.
Eigen::Matrix2d floor_line_covariance(const Eigen::Matrix3d& H_floor_image, const Eigen::Vector2d& p0_px,
                                      const Eigen::Vector2d& p1_px, const RobotFloorLine& line,
                                      const FloorLineNoise& noise) noexcept;

}  // namespace coopnav::vision
