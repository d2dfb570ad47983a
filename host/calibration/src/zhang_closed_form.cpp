#include "coopnav/calibration/zhang_closed_form.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace coopnav::calibration {
namespace {

// v_ij of Eq. 2.30: h_i^T B h_j = v_ij^T b, b = [B11 B12 B22 B13 B23 B33].
Eigen::Matrix<double, 1, 6> v_ij(const Eigen::Matrix3d& H, int i, int j) {
  const Eigen::Vector3d hi = H.col(i), hj = H.col(j);
  Eigen::Matrix<double, 1, 6> v;
  v << hi(0) * hj(0), hi(0) * hj(1) + hi(1) * hj(0), hi(1) * hj(1), hi(2) * hj(0) + hi(0) * hj(2),
      hi(2) * hj(1) + hi(1) * hj(2), hi(2) * hj(2);
  return v;
}

}  // namespace

ClosedFormStatus zhang_intrinsics(const std::vector<Eigen::Matrix3d>& H_image_pattern, int width_px, int height_px,
                                  ClosedFormIntrinsics& out) {
  const std::size_t n = H_image_pattern.size();
  if (n < static_cast<std::size_t>(kMinClosedFormViews)) return ClosedFormStatus::kTooFewViews;

  // Condition the image coordinates: u' = (u - w/2) / s, v' = (v - h/2) / s.
  // N has the same upper-triangular form as A, so A = N^-1 A' (A' of the
  // conditioned camera) keeps the form of Eq. 2.24.
  const double s = 0.5 * static_cast<double>(width_px + height_px);
  Eigen::Matrix3d N;
  N << 1.0 / s, 0, -0.5 * width_px / s, 0, 1.0 / s, -0.5 * height_px / s, 0, 0, 1;

  const bool add_zero_skew = n == 2;
  Eigen::MatrixXd V(static_cast<Eigen::Index>(2 * n + (add_zero_skew ? 1 : 0)), 6);
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Matrix3d H = N * H_image_pattern[k];
    H /= H.norm();
    const Eigen::Index r = static_cast<Eigen::Index>(2 * k);
    V.row(r) = v_ij(H, 0, 1);                      // Eq. 2.28 as Eq. 2.31, first row
    V.row(r + 1) = v_ij(H, 0, 0) - v_ij(H, 1, 1);  // Eq. 2.29 as Eq. 2.31, second row
  }
  if (add_zero_skew) V.row(V.rows() - 1) << 0, 1, 0, 0, 0, 0;  // gamma = 0 (§2.5, n = 2)

  // Eq. 2.32: b is the right singular vector of the smallest singular value.
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(V, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  out.null_space_margin = sv(0) > 0.0 ? sv(4) / sv(0) : 0.0;
  if (!(out.null_space_margin > 1e-6)) return ClosedFormStatus::kDegenerateViews;
  Eigen::Matrix<double, 6, 1> b = svd.matrixV().col(5);
  if (b(0) < 0.0) b = -b;  // B is positive definite up to the sign of the scale
  const double B11 = b(0), B12 = b(1), B22 = b(2), B13 = b(3), B23 = b(4), B33 = b(5);

  // Eq. 2.33 (Zhang 2000, Appendix B).
  const double den = B11 * B22 - B12 * B12;
  if (!(B11 > 0.0) || !(den > 0.0)) return ClosedFormStatus::kNotPositiveDefinite;
  const double v0 = (B12 * B13 - B11 * B23) / den;
  const double lambda = B33 - (B13 * B13 + v0 * (B12 * B13 - B11 * B23)) / B11;
  if (!(lambda / B11 > 0.0)) return ClosedFormStatus::kNotPositiveDefinite;
  const double alpha = std::sqrt(lambda / B11);
  const double beta = std::sqrt(lambda * B11 / den);
  const double gamma = -B12 * alpha * alpha * beta / lambda;
  const double u0 = gamma * v0 / beta - B13 * alpha * alpha / lambda;

  Eigen::Matrix3d A_conditioned;
  A_conditioned << alpha, gamma, u0, 0, beta, v0, 0, 0, 1;
  out.A = N.inverse() * A_conditioned;
  return ClosedFormStatus::kOk;
}

Eigen::Isometry3d zhang_extrinsics(const Eigen::Matrix3d& A, const Eigen::Matrix3d& H_image_pattern) noexcept {
  const Eigen::Matrix3d A_inv = A.inverse();
  const Eigen::Vector3d a1 = A_inv * H_image_pattern.col(0);
  const Eigen::Vector3d a2 = A_inv * H_image_pattern.col(1);
  const Eigen::Vector3d a3 = A_inv * H_image_pattern.col(2);
  double scale = 2.0 / (a1.norm() + a2.norm());
  if (a3.z() * scale < 0.0) scale = -scale;  // the pattern lies in front of the camera
  Eigen::Matrix3d Q;
  Q.col(0) = scale * a1;
  Q.col(1) = scale * a2;
  Q.col(2) = Q.col(0).cross(Q.col(1));
  // Nearest rotation to Q in the Frobenius norm.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Q, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0.0) {
    Eigen::Matrix3d U = svd.matrixU();
    U.col(2) = -U.col(2);
    R = U * svd.matrixV().transpose();
  }
  Eigen::Isometry3d T_camera_pattern = Eigen::Isometry3d::Identity();
  T_camera_pattern.linear() = R;
  T_camera_pattern.translation() = scale * a3;
  return T_camera_pattern;
}

}  // namespace coopnav::calibration
