#include "coopnav/calibration/reprojection.hpp"

namespace coopnav::calibration {
namespace {

Eigen::Matrix3d skew_matrix(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

}  // namespace

bool project_pattern_point(const CameraIntrinsics& k, const Eigen::Isometry3d& T_camera_pattern,
                           const Eigen::Vector2d& pattern_xy_m, Eigen::Vector2d& uv_px, IntrinsicJacobian* J_intrinsics,
                           PoseJacobian* J_pose) noexcept {
  const Eigen::Vector3d X(pattern_xy_m.x(), pattern_xy_m.y(), 0.0);
  const Eigen::Vector3d RX = T_camera_pattern.linear() * X;
  const Eigen::Vector3d p = RX + T_camera_pattern.translation();
  Eigen::Vector2d uv;
  if (!project(k, p, uv)) return false;  // the one camera model (host/common)
  uv_px = uv;
  if (J_intrinsics == nullptr && J_pose == nullptr) return true;

  // Derivatives of OpenCV's distortion at the normalised point (x, y).
  const double inv_z = 1.0 / p.z();
  const double x = p.x() * inv_z, y = p.y() * inv_z;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k.k1 + r2 * k.k2);  // k3 is fixed at 0 here
  const double d_radial_d_r2 = k.k1 + 2.0 * k.k2 * r2;
  const Eigen::Vector2d xd = distort_normalized(k, {x, y});

  if (J_intrinsics != nullptr) {
    IntrinsicJacobian& J = *J_intrinsics;
    J.setZero();
    J(0, 0) = xd.x();         // du/dfx
    J(1, 1) = xd.y();         // dv/dfy
    J(0, 2) = 1.0;            // du/dcx
    J(1, 3) = 1.0;            // dv/dcy
    J(0, 4) = k.fx * x * r2;  // k1
    J(1, 4) = k.fy * y * r2;
    J(0, 5) = k.fx * x * r2 * r2;  // k2
    J(1, 5) = k.fy * y * r2 * r2;
    J(0, 6) = k.fx * 2.0 * x * y;  // p1
    J(1, 6) = k.fy * (r2 + 2.0 * y * y);
    J(0, 7) = k.fx * (r2 + 2.0 * x * x);  // p2
    J(1, 7) = k.fy * 2.0 * x * y;
  }
  if (J_pose != nullptr) {
    // d(xd, yd) / d(x, y)
    Eigen::Matrix2d D;
    D(0, 0) = radial + x * d_radial_d_r2 * 2.0 * x + 2.0 * k.p1 * y + 6.0 * k.p2 * x;
    D(0, 1) = x * d_radial_d_r2 * 2.0 * y + 2.0 * k.p1 * x + 2.0 * k.p2 * y;
    D(1, 0) = y * d_radial_d_r2 * 2.0 * x + 2.0 * k.p1 * x + 2.0 * k.p2 * y;
    D(1, 1) = radial + y * d_radial_d_r2 * 2.0 * y + 6.0 * k.p1 * y + 2.0 * k.p2 * x;
    // d(x, y) / dp for x = p_x / p_z, y = p_y / p_z
    Eigen::Matrix<double, 2, 3> P;
    P << inv_z, 0, -x * inv_z, 0, inv_z, -y * inv_z;
    Eigen::Matrix2d F = Eigen::Matrix2d::Zero();
    F(0, 0) = k.fx;
    F(1, 1) = k.fy;
    const Eigen::Matrix<double, 2, 3> J_p = F * D * P;
    // p = exp([w]x) R X + t + dt  =>  dp/dw = -[R X]x, dp/ddt = I.
    J_pose->leftCols<3>() = -J_p * skew_matrix(RX);
    J_pose->rightCols<3>() = J_p;
  }
  return true;
}

void apply_intrinsic_increment(CameraIntrinsics& k, const Eigen::Matrix<double, kIntrinsicParams, 1>& delta) noexcept {
  k.fx += delta(0);
  k.fy += delta(1);
  k.cx += delta(2);
  k.cy += delta(3);
  k.k1 += delta(4);
  k.k2 += delta(5);
  k.p1 += delta(6);
  k.p2 += delta(7);
}

void apply_pose_increment(Eigen::Isometry3d& T_camera_pattern,
                          const Eigen::Matrix<double, kPoseParams, 1>& delta) noexcept {
  const Eigen::Vector3d w = delta.head<3>();
  const double angle = w.norm();
  if (angle > 0.0) {
    const Eigen::Matrix3d dR = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
    T_camera_pattern.linear() = dR * T_camera_pattern.linear();
  }
  T_camera_pattern.translation() += delta.tail<3>();
}

}  // namespace coopnav::calibration
