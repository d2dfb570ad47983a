#include "coopnav/pose/humanoid_pose.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/pose/pose_refine.hpp"

namespace coopnav::pose {
namespace {

constexpr double kDerivativeStep_px = 1e-3;

struct ChainResult {
  Eigen::Isometry3d T_camera_marker;
  Eigen::Isometry3d T_world_humanoid;
  Eigen::Isometry3d T_world_humanoid_alternative;
  PlanarPoseResult marker;
};

struct ChainStatus {
  P4PStatus p4p = P4PStatus::kOk;
  PlanarPoseStatus planar = PlanarPoseStatus::kOk;
  bool ok() const noexcept { return p4p == P4PStatus::kOk && planar == PlanarPoseStatus::kOk; }
};

// Pixels -> marker solver -> composed humanoid pose.
ChainStatus solve_chain(const HumanoidPoseSetup& s, const std::array<Eigen::Vector2d, 4>& px,
                        const Eigen::Isometry3d& T_world_camera, const Eigen::Isometry3d& T_marker_humanoid,
                        const HumanoidPoseOptions& o, ChainResult& r) noexcept {
  ImagePoints xn;
  for (std::size_t i = 0; i < 4; ++i) xn[i] = unproject(s.camera, px[i]).head<2>();
  const ModelPoints model = rhombus_model_points(s.marker);
  ChainStatus st;
  if (s.solver == MarkerSolver::kTwoBranch) {
    PlanarPoseConfig c = s.planar;
    c.vertex_sigma = s.vertex_sigma_px / std::sqrt(s.camera.fx * s.camera.fy);
    Eigen::Isometry3d T_prior;
    const Eigen::Isometry3d* prior = nullptr;
    if (o.previous_world_humanoid != nullptr) {
      // The marker where the last humanoid pose (upright on the floor) puts it, in this camera.
      T_prior = T_world_camera.inverse() * to_isometry(*o.previous_world_humanoid) * T_marker_humanoid.inverse();
      prior = &T_prior;
    }
    st.planar = solve_planar_pose(model, xn, prior, c, r.marker, o.counters);
    st.p4p = r.marker.p4p_status;
    if (st.planar != PlanarPoseStatus::kOk) return st;
    st.p4p = P4PStatus::kOk;  // the two-branch solver succeeded (from another vertex or the homography)
    r.T_camera_marker = r.marker.T_camera_marker;
  } else {
    st.p4p = solve_kamata_p4p(model, xn, r.T_camera_marker);
    if (st.p4p != P4PStatus::kOk) return st;
    if (s.refine_iterations > 0) refine_pose_gauss_newton(model, xn, r.T_camera_marker, s.refine_iterations);
    r.marker = PlanarPoseResult{};
  }
  r.T_world_humanoid = T_world_camera * r.T_camera_marker * T_marker_humanoid;
  r.T_world_humanoid_alternative = s.solver == MarkerSolver::kTwoBranch
                                       ? T_world_camera * r.marker.T_alternative * T_marker_humanoid
                                       : r.T_world_humanoid;
  return st;
}

HumanoidPoseStatus report(const ChainStatus& st, const HumanoidPoseOptions& o) noexcept {
  if (o.p4p_status != nullptr) *o.p4p_status = st.p4p;
  if (o.planar_status != nullptr) *o.planar_status = st.planar;
  if (st.planar != PlanarPoseStatus::kOk) return HumanoidPoseStatus::kMarkerPoseFailed;
  if (st.p4p != P4PStatus::kOk) return HumanoidPoseStatus::kP4PFailed;
  return HumanoidPoseStatus::kOk;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) noexcept {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

}  // namespace

Eigen::Matrix<double, 3, 6> floor_pose_jacobian(const Eigen::Isometry3d& T_world_camera,
                                                const Eigen::Isometry3d& T_camera_marker,
                                                const Eigen::Isometry3d& T_marker_humanoid) noexcept {
  const Eigen::Matrix3d& R_wc = T_world_camera.linear();
  // The humanoid origin in the camera, q = R·o + t: dq = ω × (R·o) + v.
  const Eigen::Vector3d Ro = T_camera_marker.linear() * T_marker_humanoid.translation();
  Eigen::Matrix<double, 3, 6> J = Eigen::Matrix<double, 3, 6>::Zero();
  J.block<2, 3>(0, 0) = (R_wc * -skew(Ro)).topRows<2>();
  J.block<2, 3>(0, 3) = R_wc.topRows<2>();
  // Heading of a = R_wh·e_x, θ = atan2(a_y, a_x); R_wh <- exp(R_wc·ω)·R_wh, so
  // dθ = (ω_w,z·h² − a_z·(a_x·ω_w,x + a_y·ω_w,y)) / h², h² = a_x² + a_y².
  const Eigen::Vector3d a = (R_wc * T_camera_marker.linear() * T_marker_humanoid.linear()).col(0);
  const double h2 = std::max(a.x() * a.x() + a.y() * a.y(), 1e-12);
  const Eigen::RowVector3d d_theta(-a.z() * a.x() / h2, -a.z() * a.y() / h2, 1.0);
  J.block<1, 3>(2, 0) = d_theta * R_wc;
  return J;
}

Pose2D floor_pose_of(const Eigen::Isometry3d& T) noexcept {
  return {T.translation().x(), T.translation().y(), std::atan2(T.linear()(1, 0), T.linear()(0, 0))};
}

HumanoidPoseStatus solve_humanoid_pose(const HumanoidPoseSetup& setup,
                                       const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                       double pan_rad, double tilt_rad, HumanoidPoseEstimate& out,
                                       P4PStatus* p4p_status) noexcept {
  HumanoidPoseOptions o;
  o.p4p_status = p4p_status;
  return solve_humanoid_pose(setup, vertices_px, world_robot, pan_rad, tilt_rad, o, out);
}

HumanoidPoseStatus solve_humanoid_pose(const HumanoidPoseSetup& setup,
                                       const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                       double pan_rad, double tilt_rad, const HumanoidPoseOptions& options,
                                       HumanoidPoseEstimate& out) noexcept {
  const Eigen::Isometry3d T_world_camera =
      to_isometry(world_robot) * T_robot_pan_tilt(setup.pan_tilt, pan_rad, tilt_rad) * setup.T_pan_tilt_camera;
  ChainResult r;
  const ChainStatus st =
      solve_chain(setup, vertices_px, T_world_camera, T_humanoid_marker(setup.marker_mount).inverse(), options, r);
  const HumanoidPoseStatus hs = report(st, options);
  if (hs != HumanoidPoseStatus::kOk) return hs;
  out.world_humanoid = floor_pose_of(r.T_world_humanoid);
  out.world_humanoid_alternative = floor_pose_of(r.T_world_humanoid_alternative);
  out.T_camera_marker = r.T_camera_marker;
  out.T_world_humanoid = r.T_world_humanoid;
  out.marker = r.marker;
  return HumanoidPoseStatus::kOk;
}

HumanoidPoseStatus estimate_humanoid_pose(const HumanoidPoseSetup& setup,
                                          const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                          double pan_rad, double tilt_rad, const Eigen::Matrix3d& robot_covariance,
                                          HumanoidPoseEstimate& out, P4PStatus* p4p_status) noexcept {
  HumanoidPoseOptions o;
  o.p4p_status = p4p_status;
  return estimate_humanoid_pose(setup, vertices_px, world_robot, pan_rad, tilt_rad, robot_covariance, o, out);
}

HumanoidPoseStatus estimate_humanoid_pose(const HumanoidPoseSetup& setup,
                                          const std::array<Eigen::Vector2d, 4>& vertices_px, const Pose2D& world_robot,
                                          double pan_rad, double tilt_rad, const Eigen::Matrix3d& robot_covariance,
                                          const HumanoidPoseOptions& options, HumanoidPoseEstimate& out) noexcept {
  const Eigen::Isometry3d T_world_camera =
      to_isometry(world_robot) * T_robot_pan_tilt(setup.pan_tilt, pan_rad, tilt_rad) * setup.T_pan_tilt_camera;
  const Eigen::Isometry3d T_marker_humanoid = T_humanoid_marker(setup.marker_mount).inverse();

  ChainResult nominal;
  const HumanoidPoseStatus hs =
      report(solve_chain(setup, vertices_px, T_world_camera, T_marker_humanoid, options, nominal), options);
  if (hs != HumanoidPoseStatus::kOk) return hs;
  const Pose2D pose = floor_pose_of(nominal.T_world_humanoid);

  Eigen::Matrix3d marker_part;
  if (setup.solver == MarkerSolver::kTwoBranch) {
    // σ²(JᵀJ)⁻¹ of the marker pose, through the chain's analytic Jacobian.
    const Eigen::Matrix<double, 3, 6> J_m =
        floor_pose_jacobian(T_world_camera, nominal.T_camera_marker, T_marker_humanoid);
    marker_part = J_m * nominal.marker.covariance * J_m.transpose();
  } else {
    // J: d(x, y, θ) / d(u_i, v_i), central differences (no prior, no counting).
    const HumanoidPoseOptions quiet;
    Eigen::Matrix<double, 3, 8> J;
    for (int c = 0; c < 8; ++c) {
      std::array<Eigen::Vector2d, 4> plus = vertices_px, minus = vertices_px;
      plus[static_cast<std::size_t>(c / 2)][c % 2] += kDerivativeStep_px;
      minus[static_cast<std::size_t>(c / 2)][c % 2] -= kDerivativeStep_px;
      ChainResult rp, rm;
      if (!solve_chain(setup, plus, T_world_camera, T_marker_humanoid, quiet, rp).ok() ||
          !solve_chain(setup, minus, T_world_camera, T_marker_humanoid, quiet, rm).ok()) {
        return HumanoidPoseStatus::kCovarianceFailed;
      }
      const Pose2D a = floor_pose_of(rp.T_world_humanoid), b = floor_pose_of(rm.T_world_humanoid);
      J.col(c) =
          Eigen::Vector3d(a.x_m - b.x_m, a.y_m - b.y_m, wrap_angle(a.yaw_rad - b.yaw_rad)) / (2.0 * kDerivativeStep_px);
    }
    marker_part = setup.vertex_sigma_px * setup.vertex_sigma_px * (J * J.transpose());
  }
  // J_r: d(humanoid) / d(robot x, y, θ) of x_h = x_r + R(θ_r)·d, θ_h = θ_r + dθ.
  Eigen::Matrix3d J_r = Eigen::Matrix3d::Identity();
  J_r(0, 2) = -(pose.y_m - world_robot.y_m);
  J_r(1, 2) = pose.x_m - world_robot.x_m;

  out.world_humanoid = pose;
  out.world_humanoid_alternative = floor_pose_of(nominal.T_world_humanoid_alternative);
  out.covariance = marker_part + J_r * robot_covariance * J_r.transpose();
  out.T_camera_marker = nominal.T_camera_marker;
  out.T_world_humanoid = nominal.T_world_humanoid;
  out.marker = nominal.marker;
  return HumanoidPoseStatus::kOk;
}

}  // namespace coopnav::pose
