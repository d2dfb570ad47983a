#include "coopnav/calibration/refinement.hpp"

#include <cmath>

#include <Eigen/Dense>

#include "coopnav/calibration/reprojection.hpp"

namespace coopnav::calibration {
namespace {

bool total_squared_error(const std::vector<PlanarView>& views, const CameraIntrinsics& camera,
                         const std::vector<Eigen::Isometry3d>& poses, double& sum_sq_px2) {
  double total = 0.0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    double e = 0.0;
    if (!view_squared_error(views[v], camera, poses[v], e)) return false;
    total += e;
  }
  sum_sq_px2 = total;
  return true;
}

std::size_t point_count(const std::vector<PlanarView>& views) {
  std::size_t n = 0;
  for (const auto& v : views) n += v.pattern_xy_m.size();
  return n;
}

// Normal equations J^T J and J^T r over all points; false if a point is behind the camera.
bool accumulate_normal_equations(const std::vector<PlanarView>& views, const CameraIntrinsics& camera,
                                 const std::vector<Eigen::Isometry3d>& poses, Eigen::MatrixXd& JtJ,
                                 Eigen::VectorXd& Jtr) {
  JtJ.setZero();
  Jtr.setZero();
  IntrinsicJacobian Ji;
  PoseJacobian Jp;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const Eigen::Index o = kIntrinsicParams + static_cast<Eigen::Index>(v) * kPoseParams;
    const PlanarView& view = views[v];
    for (std::size_t i = 0; i < view.pattern_xy_m.size(); ++i) {
      Eigen::Vector2d uv;
      if (!project_pattern_point(camera, poses[v], view.pattern_xy_m[i], uv, &Ji, &Jp)) {
        return false;
      }
      const Eigen::Vector2d r = uv - view.image_px[i];
      JtJ.topLeftCorner<kIntrinsicParams, kIntrinsicParams>().noalias() += Ji.transpose() * Ji;
      JtJ.block<kIntrinsicParams, kPoseParams>(0, o).noalias() += Ji.transpose() * Jp;
      JtJ.block<kPoseParams, kPoseParams>(o, o).noalias() += Jp.transpose() * Jp;
      Jtr.head<kIntrinsicParams>().noalias() += Ji.transpose() * r;
      Jtr.segment<kPoseParams>(o).noalias() += Jp.transpose() * r;
    }
    JtJ.block<kPoseParams, kIntrinsicParams>(o, 0) = JtJ.block<kIntrinsicParams, kPoseParams>(0, o).transpose();
  }
  return true;
}

}  // namespace

bool view_squared_error(const PlanarView& view, const CameraIntrinsics& camera,
                        const Eigen::Isometry3d& T_camera_pattern, double& sum_sq_px2) noexcept {
  double sum = 0.0;
  for (std::size_t i = 0; i < view.pattern_xy_m.size(); ++i) {
    Eigen::Vector2d uv;
    if (!project_pattern_point(camera, T_camera_pattern, view.pattern_xy_m[i], uv, nullptr, nullptr)) {
      return false;
    }
    sum += (uv - view.image_px[i]).squaredNorm();
  }
  sum_sq_px2 = sum;
  return true;
}

RefinementReport refine_calibration(const std::vector<PlanarView>& views, CameraIntrinsics& camera,
                                    std::vector<Eigen::Isometry3d>& T_camera_pattern,
                                    const RefinementOptions& options) {
  RefinementReport report;
  if (T_camera_pattern.size() != views.size()) {
    report.status = RefinementStatus::kSizeMismatch;
    return report;
  }
  CameraIntrinsics k = camera;
  k.skew = 0.0;
  k.k3 = 0.0;
  std::vector<Eigen::Isometry3d> poses = T_camera_pattern;
  const double n_points = static_cast<double>(point_count(views));

  double cost = 0.0;
  if (!total_squared_error(views, k, poses, cost)) {
    report.status = RefinementStatus::kPointBehindCamera;
    return report;
  }
  report.initial_rms_px = std::sqrt(cost / n_points);

  const Eigen::Index dim = kIntrinsicParams + static_cast<Eigen::Index>(views.size()) * kPoseParams;
  Eigen::MatrixXd JtJ(dim, dim);
  Eigen::VectorXd Jtr(dim);
  double mu = options.initial_damping;
  report.status = RefinementStatus::kMaxIterations;
  bool need_jacobian = true;

  for (int it = 0; it < options.max_iterations; ++it) {
    report.iterations = it + 1;
    if (need_jacobian && !accumulate_normal_equations(views, k, poses, JtJ, Jtr)) break;
    // Marquardt: damp each parameter by its own curvature (scale invariant).
    Eigen::MatrixXd damped = JtJ;
    damped.diagonal() += mu * JtJ.diagonal().cwiseMax(1e-12);
    const Eigen::VectorXd delta = damped.ldlt().solve(-Jtr);

    CameraIntrinsics k_new = k;
    std::vector<Eigen::Isometry3d> poses_new = poses;
    double cost_new = 0.0;
    bool ok = delta.allFinite();
    if (ok) {
      apply_intrinsic_increment(k_new, delta.head<kIntrinsicParams>());
      for (std::size_t v = 0; v < views.size(); ++v) {
        const Eigen::Index o = kIntrinsicParams + static_cast<Eigen::Index>(v) * kPoseParams;
        apply_pose_increment(poses_new[v], delta.segment<kPoseParams>(o));
      }
      ok = total_squared_error(views, k_new, poses_new, cost_new);
    }
    if (ok && cost_new < cost) {
      const double improvement = cost - cost_new;
      k = k_new;
      poses = poses_new;
      cost = cost_new;
      mu = std::max(mu / 10.0, 1e-12);
      need_jacobian = true;
      if (improvement <= options.relative_cost_tolerance * cost) {
        report.status = RefinementStatus::kConverged;
        break;
      }
    } else {
      mu *= 10.0;
      need_jacobian = false;
      if (mu > 1e12) {  // no step improves the cost any more: at the minimum
        report.status = RefinementStatus::kConverged;
        break;
      }
    }
  }
  camera = k;
  T_camera_pattern = poses;
  report.final_rms_px = std::sqrt(cost / n_points);
  return report;
}

}  // namespace coopnav::calibration
