#include "coopnav/calibration/calibrate.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/calibration/homography.hpp"
#include "coopnav/calibration/zhang_closed_form.hpp"
#include "coopnav/common/angles.hpp"

namespace coopnav::calibration {
namespace {

// Largest angle between the pattern normals (third rotation column) of two views.
double normal_spread_deg(const std::vector<Eigen::Isometry3d>& poses) {
  double largest = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (std::size_t j = i + 1; j < poses.size(); ++j) {
      const double c = std::clamp(poses[i].linear().col(2).dot(poses[j].linear().col(2)), -1.0, 1.0);
      largest = std::max(largest, rad_to_deg(std::acos(c)));
    }
  }
  return largest;
}

CameraIntrinsics from_matrix(const Eigen::Matrix3d& A, int width_px, int height_px) {
  CameraIntrinsics k;
  k.fx = A(0, 0);
  k.skew = A(0, 1);
  k.cx = A(0, 2);
  k.fy = A(1, 1);
  k.cy = A(1, 2);
  k.width_px = width_px;
  k.height_px = height_px;
  return k;
}

}  // namespace

const char* describe(CalibrationStatus status) noexcept {
  switch (status) {
    case CalibrationStatus::kOk: return "ok";
    case CalibrationStatus::kTooFewViews: return "too few usable views";
    case CalibrationStatus::kTooFewPoints: return "a view has too few points";
    case CalibrationStatus::kDegenerateView: return "a view's points are collinear";
    case CalibrationStatus::kNearParallelViews:
      return "the pattern is (nearly) parallel in all views: tilt it differently between views";
    case CalibrationStatus::kClosedFormFailed:
      return "Zhang's closed form found no positive-definite solution (bad detections or "
             "near-parallel views)";
    case CalibrationStatus::kRefinementFailed:
      return "the refinement could not start (a pattern point projects behind the camera)";
  }
  return "unknown status";
}

CalibrationResult calibrate_camera(const std::vector<PlanarView>& views, int width_px, int height_px,
                                   const CalibrationOptions& options) {
  CalibrationResult result;
  if (static_cast<int>(views.size()) < std::max(options.min_views, kMinClosedFormViews)) {
    result.status = CalibrationStatus::kTooFewViews;
    return result;
  }
  std::vector<Eigen::Matrix3d> H(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    if (views[v].pattern_xy_m.size() < static_cast<std::size_t>(kMinPointsPerView) ||
        views[v].pattern_xy_m.size() != views[v].image_px.size()) {
      result.status = CalibrationStatus::kTooFewPoints;
      result.bad_view = static_cast<int>(v);
      return result;
    }
    if (estimate_view_homography(views[v].pattern_xy_m, views[v].image_px, H[v]) != HomographyStatus::kOk) {
      result.status = CalibrationStatus::kDegenerateView;
      result.bad_view = static_cast<int>(v);
      return result;
    }
  }

  ClosedFormIntrinsics closed;
  const ClosedFormStatus cf = zhang_intrinsics(H, width_px, height_px, closed);
  if (cf == ClosedFormStatus::kDegenerateViews) {
    result.status = CalibrationStatus::kNearParallelViews;
    return result;
  }
  if (cf != ClosedFormStatus::kOk) {
    // Tell near-parallel views apart from bad detections with a nominal
    // camera (focal length = the larger image side, centred principal point):
    // the normals it gives are rough, but fine for a 5-degree gate.
    Eigen::Matrix3d A_nominal;
    const double f = std::max(width_px, height_px);
    A_nominal << f, 0, 0.5 * width_px, 0, f, 0.5 * height_px, 0, 0, 1;
    std::vector<Eigen::Isometry3d> rough(views.size());
    for (std::size_t v = 0; v < views.size(); ++v) rough[v] = zhang_extrinsics(A_nominal, H[v]);
    result.view_normal_spread_deg = normal_spread_deg(rough);
    result.status = result.view_normal_spread_deg < options.min_view_normal_spread_deg
                        ? CalibrationStatus::kNearParallelViews
                        : CalibrationStatus::kClosedFormFailed;
    return result;
  }
  result.closed_form = from_matrix(closed.A, width_px, height_px);

  result.T_camera_pattern.resize(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    result.T_camera_pattern[v] = zhang_extrinsics(closed.A, H[v]);
  }
  result.view_normal_spread_deg = normal_spread_deg(result.T_camera_pattern);
  if (result.view_normal_spread_deg < options.min_view_normal_spread_deg) {
    result.status = CalibrationStatus::kNearParallelViews;
    return result;
  }

  // Refinement starts from the closed form with skew 0 (OpenCV's model) and no distortion.
  result.camera = result.closed_form;
  result.camera.skew = 0.0;
  result.refinement = refine_calibration(views, result.camera, result.T_camera_pattern, options.refinement);
  if (result.refinement.status == RefinementStatus::kPointBehindCamera ||
      result.refinement.status == RefinementStatus::kSizeMismatch) {
    result.status = CalibrationStatus::kRefinementFailed;
    return result;
  }
  result.rms_px = result.refinement.final_rms_px;
  result.view_rms_px.resize(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    double e = 0.0;
    view_squared_error(views[v], result.camera, result.T_camera_pattern[v], e);
    result.view_rms_px[v] = std::sqrt(e / static_cast<double>(views[v].pattern_xy_m.size()));
  }
  return result;
}

}  // namespace coopnav::calibration
