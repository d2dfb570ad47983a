#include "coopnav/pose/pose_refine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace coopnav::pose {
namespace {

constexpr double kMinDepth_m = 1e-9;

// Skew-symmetric matrix [v]x.
Eigen::Matrix3d skew(const Eigen::Vector3d& v) noexcept {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

}  // namespace

double reprojection_rms(const ModelPoints& p_marker_m, const ImagePoints& xn,
                        const Eigen::Isometry3d& T_camera_marker) noexcept {
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < kP4PPointCount; ++i) {
    const Eigen::Vector3d p = T_camera_marker * p_marker_m[i];
    if (!(p.z() > kMinDepth_m)) return std::numeric_limits<double>::infinity();
    sum_sq += (p.head<2>() / p.z() - xn[i]).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(kP4PPointCount));
}

double refine_pose_gauss_newton(const ModelPoints& p_marker_m, const ImagePoints& xn,
                                Eigen::Isometry3d& T_camera_marker, int iterations) noexcept {
  double rms = reprojection_rms(p_marker_m, xn, T_camera_marker);
  // Levenberg–Marquardt damping: lambda grows after a rejected step and
  // shrinks after an accepted one; every iteration (accepted or not) counts.
  double lambda = 1e-3;
  for (int it = 0; it < iterations && std::isfinite(rms); ++it) {
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
    for (std::size_t i = 0; i < kP4PPointCount; ++i) {
      const Eigen::Vector3d p = T_camera_marker * p_marker_m[i];
      const double inv_z = 1.0 / p.z();
      const Eigen::Vector2d r = p.head<2>() * inv_z - xn[i];
      Eigen::Matrix<double, 2, 3> d_proj;  // d pi / d p
      d_proj << inv_z, 0.0, -p.x() * inv_z * inv_z, 0.0, inv_z, -p.y() * inv_z * inv_z;
      Eigen::Matrix<double, 3, 6> d_point;  // d p / d (omega, v) for p <- exp(xi) p
      d_point.leftCols<3>() = -skew(p);
      d_point.rightCols<3>().setIdentity();
      const Eigen::Matrix<double, 2, 6> J = d_proj * d_point;
      H.noalias() += J.transpose() * J;
      g.noalias() += J.transpose() * r;
    }
    Eigen::Matrix<double, 6, 6> damped = H;
    damped.diagonal() *= 1.0 + lambda;
    const Eigen::Matrix<double, 6, 1> xi = -damped.ldlt().solve(g);
    if (!xi.allFinite()) break;
    Eigen::Isometry3d candidate = T_camera_marker;
    const double angle_rad = xi.head<3>().norm();
    const Eigen::Matrix3d dR = angle_rad > 0.0
                                   ? Eigen::AngleAxisd(angle_rad, xi.head<3>() / angle_rad).toRotationMatrix()
                                   : Eigen::Matrix3d::Identity();
    candidate.linear() = dR * T_camera_marker.linear();
    candidate.translation() = dR * T_camera_marker.translation() + xi.tail<3>();
    const double candidate_rms = reprojection_rms(p_marker_m, xn, candidate);
    if (candidate_rms <= rms) {
      T_camera_marker = candidate;
      rms = candidate_rms;
      lambda = std::max(lambda * 0.1, 1e-9);
    } else {
      lambda *= 10.0;
    }
  }
  return rms;
}

}  // namespace coopnav::pose
