#include "coopnav/common/camera_model.hpp"

namespace coopnav {

Eigen::Vector2d distort_normalized(const CameraIntrinsics& k, const Eigen::Vector2d& xn) noexcept {
  const double x = xn.x(), y = xn.y();
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k.k1 + r2 * (k.k2 + r2 * k.k3));
  const double xd = x * radial + 2.0 * k.p1 * x * y + k.p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + k.p1 * (r2 + 2.0 * y * y) + 2.0 * k.p2 * x * y;
  return {xd, yd};
}

Eigen::Vector2d undistort_normalized(const CameraIntrinsics& k, const Eigen::Vector2d& xd) noexcept {
  Eigen::Vector2d x = xd;
  for (int i = 0; i < 20; ++i) {
    const double r2 = x.squaredNorm();
    const double radial = 1.0 + r2 * (k.k1 + r2 * (k.k2 + r2 * k.k3));
    const double dx = 2.0 * k.p1 * x.x() * x.y() + k.p2 * (r2 + 2.0 * x.x() * x.x());
    const double dy = k.p1 * (r2 + 2.0 * x.y() * x.y()) + 2.0 * k.p2 * x.x() * x.y();
    x = Eigen::Vector2d((xd.x() - dx) / radial, (xd.y() - dy) / radial);
  }
  return x;
}

bool project(const CameraIntrinsics& k, const Eigen::Vector3d& p_camera, Eigen::Vector2d& uv) noexcept {
  if (!(p_camera.z() > 1e-9)) return false;
  const Eigen::Vector2d d = distort_normalized(k, p_camera.head<2>() / p_camera.z());
  uv = Eigen::Vector2d(k.fx * d.x() + k.skew * d.y() + k.cx, k.fy * d.y() + k.cy);
  return true;
}

Eigen::Vector3d unproject(const CameraIntrinsics& k, const Eigen::Vector2d& uv) noexcept {
  const double yd = (uv.y() - k.cy) / k.fy;
  const double xd = (uv.x() - k.cx - k.skew * yd) / k.fx;
  const Eigen::Vector2d x = undistort_normalized(k, {xd, yd});
  return {x.x(), x.y(), 1.0};
}

Eigen::Isometry3d pitched_camera_mount(double x_m, double y_m, double z_m, double pitch_rad) noexcept {
  const double c = std::cos(pitch_rad), s = std::sin(pitch_rad);
  Eigen::Matrix3d R_robot_camera;
  // Columns: camera x (robot right), camera y (image down), camera z (optical axis).
  R_robot_camera.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R_robot_camera.col(1) = Eigen::Vector3d(-s, 0.0, -c);
  R_robot_camera.col(2) = Eigen::Vector3d(c, 0.0, -s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R_robot_camera;
  T.translation() = Eigen::Vector3d(x_m, y_m, z_m);
  return T;
}

}  // namespace coopnav
