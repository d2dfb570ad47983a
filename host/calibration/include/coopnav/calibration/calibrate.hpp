// coopnav/calibration/calibrate.hpp — intrinsic calibration by Zhang's
// method, end to end: a homography per view (Eq. 2.26), the closed form
// (Eq. 2.28-2.33), extrinsics per view, a check that the views are not
// (nearly) parallel, then Levenberg-Marquardt refinement of all parameters
// with k1, k2, p1, p2 (refinement.hpp).
//
// Not real-time code: a start-up / tool call that allocates; time
// O(points) per refinement iteration plus O(views^3) for its normal equations.
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "coopnav/calibration/planar_view.hpp"
#include "coopnav/calibration/refinement.hpp"
#include "coopnav/common/camera_model.hpp"

namespace coopnav::calibration {

inline constexpr int kMinCalibrationViews = 3;          // §4.3: three or more images
inline constexpr int kMinPointsPerView = 6;             // §4.3: at least six points per image
inline constexpr double kMinViewNormalSpreadDeg = 5.0;  // below: views are "near-parallel"

enum class CalibrationStatus {
  kOk,
  kTooFewViews,        // fewer than options.min_views views
  kTooFewPoints,       // a view has fewer than kMinPointsPerView points (see bad_view)
  kDegenerateView,     // a view's points are collinear: no homography (see bad_view)
  kNearParallelViews,  // the pattern planes are (nearly) parallel: Zhang is degenerate
  kClosedFormFailed,   // B of Eq. 2.33 not positive definite (bad detections)
  kRefinementFailed    // the refinement could not start (point behind the camera)
};

// A short English explanation of a status, for messages.
const char* describe(CalibrationStatus status) noexcept;

struct CalibrationOptions {
  int min_views = kMinCalibrationViews;
  double min_view_normal_spread_deg = kMinViewNormalSpreadDeg;
  RefinementOptions refinement;
};

struct CalibrationResult {
  CalibrationStatus status = CalibrationStatus::kOk;
  int bad_view = -1;                                // index of the offending view, if any
  CameraIntrinsics closed_form;                     // Eq. 2.33 (skew kept, no distortion)
  CameraIntrinsics camera;                          // refined (skew = 0, k3 = 0)
  std::vector<Eigen::Isometry3d> T_camera_pattern;  // refined pose of the pattern, per view
  std::vector<double> view_rms_px;                  // per-view RMS reprojection error
  double rms_px = 0.0;                              // over all points, as cv::calibrateCamera
  double view_normal_spread_deg = 0.0;              // largest angle between two views' normals
  RefinementReport refinement;
};

CalibrationResult calibrate_camera(const std::vector<PlanarView>& views, int width_px, int height_px,
                                   const CalibrationOptions& options = {});

}  // namespace coopnav::calibration
