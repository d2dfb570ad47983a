#include "coopnav/pose/humanoid_pose.hpp"

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/pose/pose_refine.hpp"

namespace coopnav::pose {
namespace {

constexpr double kDerivativeStep_px = 1e-3;

struct ChainResult {
  Eigen::Isometry3d T_camera_marker;
  Eigen::Isometry3d T_world_humanoid;
};

// Pixels -> P4P (-> Gauss–Newton) -> composed humanoid pose.
P4PStatus solve_chain(const HumanoidPoseSetup& s, const std::array<Eigen::Vector2d, 4>& px,
                      const Eigen::Isometry3d& T_world_camera, const Eigen::Isometry3d& T_marker_humanoid,
                      ChainResult& r) {
  ImagePoints xn;
  for (std::size_t i = 0; i < 4; ++i) xn[i] = unproject(s.camera, px[i]).head<2>();
  const ModelPoints model = rhombus_model_points(s.marker);
  const P4PStatus st = solve_kamata_p4p(model, xn, r.T_camera_marker);
  if (st != P4PStatus::kOk) return st;
  if (s.refine_iterations > 0) refine_pose_gauss_newton(model, xn, r.T_camera_marker, s.refine_iterations);
  r.T_world_humanoid = T_world_camera * r.T_camera_marker * T_marker_humanoid;
  return P4PStatus::kOk;
}

}  // namespace

Pose2D floor_pose_of(const Eigen::Isometry3d& T) noexcept {
  return {T.translation().x(), T.translation().y(), std::atan2(T.linear()(1, 0), T.linear()(0, 0))};
}

Eigen::Isometry3d T_robot_pantilt(const PanTiltMount& mount, double pan_rad, double tilt_rad) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = mount.pivot_robot_m;
  T.linear() =
      (Eigen::AngleAxisd(pan_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  return T;
}

Eigen::Isometry3d T_pantilt_camera_forward(const Eigen::Vector3d& p_pantilt_camera_m) noexcept {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T.translation() = p_pantilt_camera_m;
  return T;
}

HumanoidPoseStatus solve_humanoid_pose(const HumanoidPoseSetup& setup,
                                       const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                       double pan_rad, double tilt_rad, HumanoidPoseEstimate& out,
                                       P4PStatus* p4p_status) noexcept {
  const Eigen::Isometry3d T_world_camera =
      to_isometry(world_robot) * T_robot_pantilt(setup.pan_tilt, pan_rad, tilt_rad) * setup.T_pantilt_camera;
  ChainResult r;
  const P4PStatus st =
      solve_chain(setup, vertices_px, T_world_camera, T_humanoid_marker(setup.marker_mount).inverse(), r);
  if (p4p_status != nullptr) *p4p_status = st;
  if (st != P4PStatus::kOk) return HumanoidPoseStatus::kP4PFailed;
  out.world_humanoid = floor_pose_of(r.T_world_humanoid);
  out.T_camera_marker = r.T_camera_marker;
  out.T_world_humanoid = r.T_world_humanoid;
  return HumanoidPoseStatus::kOk;
}

HumanoidPoseStatus estimate_humanoid_pose(const HumanoidPoseSetup& setup,
                                          const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                          double pan_rad, double tilt_rad, const Eigen::Matrix3d& robot_covariance,
                                          HumanoidPoseEstimate& out, P4PStatus* p4p_status) noexcept {
  const Eigen::Isometry3d T_world_camera =
      to_isometry(world_robot) * T_robot_pantilt(setup.pan_tilt, pan_rad, tilt_rad) * setup.T_pantilt_camera;
  const Eigen::Isometry3d T_marker_humanoid = T_humanoid_marker(setup.marker_mount).inverse();

  ChainResult nominal;
  const P4PStatus st = solve_chain(setup, vertices_px, T_world_camera, T_marker_humanoid, nominal);
  if (p4p_status != nullptr) *p4p_status = st;
  if (st != P4PStatus::kOk) return HumanoidPoseStatus::kP4PFailed;
  const Pose2D pose = floor_pose_of(nominal.T_world_humanoid);

  // J: d(x, y, θ) / d(u_i, v_i), central differences.
  Eigen::Matrix<double, 3, 8> J;
  for (int c = 0; c < 8; ++c) {
    std::array<Eigen::Vector2d, 4> plus = vertices_px, minus = vertices_px;
    plus[static_cast<std::size_t>(c / 2)][c % 2] += kDerivativeStep_px;
    minus[static_cast<std::size_t>(c / 2)][c % 2] -= kDerivativeStep_px;
    ChainResult rp, rm;
    if (solve_chain(setup, plus, T_world_camera, T_marker_humanoid, rp) != P4PStatus::kOk ||
        solve_chain(setup, minus, T_world_camera, T_marker_humanoid, rm) != P4PStatus::kOk) {
      return HumanoidPoseStatus::kCovarianceFailed;
    }
    const Pose2D a = floor_pose_of(rp.T_world_humanoid), b = floor_pose_of(rm.T_world_humanoid);
    J.col(c) =
        Eigen::Vector3d(a.x_m - b.x_m, a.y_m - b.y_m, wrap_angle(a.yaw_rad - b.yaw_rad)) / (2.0 * kDerivativeStep_px);
  }
  // J_r: d(humanoid) / d(robot x, y, θ) of x_h = x_r + R(θ_r)·d, θ_h = θ_r + dθ.
  Eigen::Matrix3d J_r = Eigen::Matrix3d::Identity();
  J_r(0, 2) = -(pose.y_m - world_robot.y_m);
  J_r(1, 2) = pose.x_m - world_robot.x_m;

  out.world_humanoid = pose;
  out.covariance =
      setup.vertex_sigma_px * setup.vertex_sigma_px * (J * J.transpose()) + J_r * robot_covariance * J_r.transpose();
  out.T_camera_marker = nominal.T_camera_marker;
  out.T_world_humanoid = nominal.T_world_humanoid;
  return HumanoidPoseStatus::kOk;
}

}  // namespace coopnav::pose
