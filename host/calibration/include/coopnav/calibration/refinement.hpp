// coopnav/calibration/refinement.hpp — Levenberg-Marquardt refinement of all
// calibration parameters (Zhang 2000 §3.3, thesis §2.5's final step):
// fx, fy, cx, cy, k1, k2, p1, p2 (OpenCV's model; skew and k3 held at 0) and
// every view's pose, minimising the sum of squared reprojection errors.
//
// Analytic Jacobians (reprojection.hpp), normal equations accumulated point by
// point (the full Jacobian is never stored), Marquardt's diagonal damping.
// Not real-time code: allocates the (8 + 6 V)^2 normal matrix; time per
// iteration O(points * 14^2 + (8 + 6 V)^3) for V views.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "coopnav/calibration/planar_view.hpp"
#include "coopnav/common/camera_model.hpp"

namespace coopnav::calibration {

struct RefinementOptions {
  int max_iterations = 200;
  double relative_cost_tolerance = 1e-14;  // stop when a step improves the cost less than this
  double initial_damping = 1e-3;           // mu of (J^T J + mu diag(J^T J)) delta = -J^T r
};

enum class RefinementStatus {
  kConverged,
  kMaxIterations,      // the result is the best reached, still usable
  kPointBehindCamera,  // the initial guess puts a pattern point behind the camera
  kSizeMismatch        // poses and views differ in number
};

struct RefinementReport {
  RefinementStatus status = RefinementStatus::kConverged;
  int iterations = 0;
  double initial_rms_px = 0.0;  // sqrt(sum |e|^2 / points), as cv::calibrateCamera's rms
  double final_rms_px = 0.0;
};

// Refines `camera` and `T_camera_pattern` (one per view, in place). The
// camera's skew and k3 are set to 0. On kPointBehindCamera / kSizeMismatch
// nothing is changed.
RefinementReport refine_calibration(const std::vector<PlanarView>& views, CameraIntrinsics& camera,
                                    std::vector<Eigen::Isometry3d>& T_camera_pattern,
                                    const RefinementOptions& options = {});

// Sum of squared reprojection errors of one view (px^2) and its point count.
// Returns false when a point is behind the camera. O(points), no allocation.
bool view_squared_error(const PlanarView& view, const CameraIntrinsics& camera,
                        const Eigen::Isometry3d& T_camera_pattern, double& sum_sq_px2) noexcept;

}  // namespace coopnav::calibration
