#include "coopnav/vision/homography.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace coopnav::vision {
namespace {

// Relative size below which an eigen- or singular value counts as zero.
constexpr double kRankTolerance = 1e-10;

// Hartley normalisation: translate the centroid to the origin and scale so
// the mean distance from it is sqrt(2). Returns false for coincident points.
bool hartley_normalisation(std::span<const Eigen::Vector2d> pts, Eigen::Matrix3d& T) noexcept {
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : pts) centroid += p;
  centroid /= static_cast<double>(pts.size());
  double mean_distance = 0.0;
  for (const Eigen::Vector2d& p : pts) mean_distance += (p - centroid).norm();
  mean_distance /= static_cast<double>(pts.size());
  const double extent = centroid.cwiseAbs().maxCoeff() + mean_distance;
  if (!(mean_distance > kRankTolerance * extent)) return false;
  const double s = std::sqrt(2.0) / mean_distance;
  T << s, 0.0, -s * centroid.x(), 0.0, s, -s * centroid.y(), 0.0, 0.0, 1.0;
  return true;
}

// True when all points lie (nearly) on one line: the smaller eigenvalue of
// their scatter matrix vanishes next to the larger one.
bool collinear(std::span<const Eigen::Vector2d> pts, const Eigen::Matrix3d& T) noexcept {
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : pts) {
    const Eigen::Vector2d q = T.topLeftCorner<2, 2>() * p + T.topRightCorner<2, 1>();
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0) <= kRankTolerance * eig.eigenvalues()(1);
}

}  // namespace

HomographyStatus estimate_homography(std::span<const Eigen::Vector2d> src, std::span<const Eigen::Vector2d> dst,
                                     Eigen::Matrix3d& H_dst_src) noexcept {
  if (src.size() != dst.size() || src.size() < kMinHomographyPoints) return HomographyStatus::kTooFewPoints;
  for (std::size_t i = 0; i < src.size(); ++i) {
    if (!src[i].allFinite() || !dst[i].allFinite()) return HomographyStatus::kNonFinite;
  }
  Eigen::Matrix3d T_src, T_dst;
  if (!hartley_normalisation(src, T_src) || !hartley_normalisation(dst, T_dst)) {
    return HomographyStatus::kDegenerate;
  }
  if (collinear(src, T_src) || collinear(dst, T_dst)) return HomographyStatus::kDegenerate;

  // Eq. 3.28 for each pair, with s eliminated: two rows of the DLT system
  // a . h = 0 in the unknowns h = (a11 .. a33), accumulated as M = sum a a^T.
  Eigen::Matrix<double, 9, 9> M = Eigen::Matrix<double, 9, 9>::Zero();
  for (std::size_t i = 0; i < src.size(); ++i) {
    const Eigen::Vector3d p = T_src * src[i].homogeneous();
    const Eigen::Vector3d q = T_dst * dst[i].homogeneous();
    const double x = p.x() / p.z(), y = p.y() / p.z(), u = q.x() / q.z(), v = q.y() / q.z();
    Eigen::Matrix<double, 9, 1> r1, r2;
    r1 << x, y, 1.0, 0.0, 0.0, 0.0, -u * x, -u * y, -u;
    r2 << 0.0, 0.0, 0.0, x, y, 1.0, -v * x, -v * y, -v;
    M.noalias() += r1 * r1.transpose();
    M.noalias() += r2 * r2.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(M);
  if (eig.info() != Eigen::Success) return HomographyStatus::kDegenerate;
  const auto& lambda = eig.eigenvalues();  // ascending
  // A second (near-)null vector means the points leave the homography undetermined.
  if (lambda(1) <= kRankTolerance * lambda(8)) return HomographyStatus::kDegenerate;
  const Eigen::Matrix<double, 9, 1> h = eig.eigenvectors().col(0);
  Eigen::Matrix3d Hn;
  Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Hn);
  const auto& sigma = svd.singularValues();
  if (sigma(2) <= kRankTolerance * sigma(0)) return HomographyStatus::kDegenerate;  // singular map

  Eigen::Matrix3d H = T_dst.inverse() * Hn * T_src;
  if (!(std::abs(H(2, 2)) > kRankTolerance * H.cwiseAbs().maxCoeff())) return HomographyStatus::kDegenerate;
  H /= H(2, 2);  // footnote 7: a33 = 1
  if (!H.allFinite()) return HomographyStatus::kDegenerate;
  H_dst_src = H;
  return HomographyStatus::kOk;
}

bool apply_homography(const Eigen::Matrix3d& H, const Eigen::Vector2d& p, Eigen::Vector2d& dst) noexcept {
  const Eigen::Vector3d q = H * p.homogeneous();
  if (!(std::abs(q.z()) > 1e-12 * (std::abs(q.x()) + std::abs(q.y()) + 1e-300))) return false;
  dst = q.head<2>() / q.z();
  return true;
}

}  // namespace coopnav::vision
