#include "coopnav/estimation/ekf_slam.hpp"

#include <algorithm>
#include <cmath>

#include "coopnav/common/angles.hpp"

namespace coopnav::estimation {
namespace {

constexpr int landmark_offset(int i) noexcept { return kFirstLandmarkOffset + kLandmarkDim * i; }

bool is_finite(const Line2D& l) noexcept { return std::isfinite(l.rho_m) && std::isfinite(l.alpha_rad); }

bool is_positive_definite(const Eigen::Matrix2d& m) noexcept {
  return m.allFinite() && m(0, 0) > 0.0 && m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0) > 0.0;
}

Eigen::Matrix2d inverse2(const Eigen::Matrix2d& m) noexcept {
  const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  Eigen::Matrix2d inv;
  inv << m(1, 1) / det, -m(0, 1) / det, -m(1, 0) / det, m(0, 0) / det;
  return inv;
}

}  // namespace

EkfSlam::EkfSlam(const EkfSlamConfig& config) noexcept : config_(config) {
  config_.max_landmarks = std::clamp(config_.max_landmarks, 0, kMaxLandmarks);
  reset();
}

void EkfSlam::reset() noexcept {
  counters_ = {};
  landmark_count_ = 0;
  mu_.setZero();
  sigma_.setZero();
  ph_.setZero();
  gain_.setZero();
  rows_.setZero();
  updated_this_frame_.fill(false);
  mu_(0) = config_.initial_pose.x_m;
  mu_(1) = config_.initial_pose.y_m;
  mu_(2) = wrap_angle(config_.initial_pose.yaw_rad);
  sigma_.topLeftCorner<3, 3>() = config_.initial_pose_covariance;
  sigma_.block<kOdometryParamDim, kOdometryParamDim>(kOdometryParamOffset, kOdometryParamOffset) =
      config_.odometry_param_sigma.cwiseAbs2().asDiagonal();
}

Pose2D EkfSlam::pose() const noexcept { return {mu_(0), mu_(1), mu_(2)}; }

Eigen::Matrix3d EkfSlam::pose_covariance() const noexcept { return sigma_.topLeftCorner<3, 3>(); }

Line2D EkfSlam::landmark(int i) const noexcept {
  const int j = landmark_offset(i);
  return {mu_(j), mu_(j + 1)};
}

Eigen::Matrix2d EkfSlam::landmark_covariance(int i) const noexcept {
  const int j = landmark_offset(i);
  return sigma_.block<2, 2>(j, j);
}

PredictStatus EkfSlam::predict(const WheelIncrement& u) noexcept {
  if (!is_finite(u)) {
    ++counters_.odometry_rejected;
    return PredictStatus::kRejectedNonFinite;
  }
  const Pose2D before = pose();
  const Eigen::Vector3d c = odometry_params();
  const DiffDriveGeometry g = corrected_geometry(config_.geometry, c);           // the calibrated geometry
  const Eigen::Matrix3d G = jacobian_G(before, g, u);                            // Eq. 3.15
  const Eigen::Matrix<double, 3, 2> V = jacobian_V(before, g, u);                // Eq. 3.16
  const Eigen::Matrix2d M = noise_M(config_.odometry_noise, u);                  // Eq. 3.17
  const Eigen::Matrix3d Gc = jacobian_geometry(before, config_.geometry, c, u);  // ∂p/∂c
  const Pose2D after = predict_pose(before, g, u);                               // Eq. 3.8 / 3.10
  mu_(0) = after.x_m;
  mu_(1) = after.y_m;
  mu_(2) = after.yaw_rad;

  // Eq. 3.2 on the active block. The full G is the identity except the robot
  // rows A = [G_rr  Gc] (columns x y θ, c); V is non-zero in the robot rows only:
  //   rows_r' = A Σ[0..5, :],  Σ_rr' = rows_r'[:, 0..5] Aᵀ + V M Vᵀ.   O(n).
  const int n = state_dim();
  Eigen::Matrix<double, 3, kFirstLandmarkOffset> A;
  A << G, Gc;
  rows_.leftCols(n).noalias() = A.lazyProduct(sigma_.topLeftCorner(kFirstLandmarkOffset, n));
  Eigen::Matrix3d sigma_rr = rows_.leftCols<kFirstLandmarkOffset>() * A.transpose() + V * M * V.transpose();
  const double turn_sigma = config_.rotation_noise_fraction * std::abs(wrap_angle(after.yaw_rad - before.yaw_rad));
  sigma_rr(2, 2) += turn_sigma * turn_sigma;
  const int m = n - kRobotStateDim;
  sigma_.block(0, kRobotStateDim, 3, m) = rows_.middleCols(kRobotStateDim, m);
  sigma_.block(kRobotStateDim, 0, m, 3) = rows_.middleCols(kRobotStateDim, m).transpose();
  sigma_.topLeftCorner<3, 3>() = 0.5 * (sigma_rr + sigma_rr.transpose());
  ++counters_.predictions;
  return PredictStatus::kOk;
}

void EkfSlam::begin_frame() noexcept { updated_this_frame_.fill(false); }

bool EkfSlam::innovation_for(const LineMeasurement& z, int i, Eigen::Vector2d& nu, SensorJacobian& H,
                             Eigen::Matrix2d& S) const noexcept {
  const Pose2D p = pose();
  const Line2D lm = landmark(i);
  const SensorBranch branch = closest_branch(p, lm, z.line);  // §3.3.2 closest-α choice
  nu = innovation(z.line, expected_measurement(p, lm, branch));
  H = jacobian_H(p, lm, branch);  // Eq. 3.27
  const int j = landmark_offset(i);
  const Eigen::Matrix3d srr = sigma_.topLeftCorner<3, 3>();
  const Eigen::Matrix<double, 3, 2> srl = sigma_.block<3, 2>(0, j);
  const Eigen::Matrix2d sll = sigma_.block<2, 2>(j, j);
  const Eigen::Matrix2d cross = H.robot * srl * H.landmark.transpose();
  S = H.robot * srr * H.robot.transpose() + cross + cross.transpose() + H.landmark * sll * H.landmark.transpose() +
      z.covariance;
  return is_positive_definite(S);
}

Association EkfSlam::associate(const LineMeasurement& z) const noexcept {
  Association best;
  const Pose2D p = pose();
  // §3.3.3: the line in F predicted from the measurement, compared with each landmark.
  const Line2D predicted_F = landmark_from_measurement(p, z.line);
  for (int i = 0; i < landmark_count_; ++i) {
    const Line2D lm = landmark(i);
    double d_alpha = wrap_angle(lm.alpha_rad - predicted_F.alpha_rad);
    double d_rho = lm.rho_m - predicted_F.rho_m;
    const double d_alpha_flip = wrap_angle(lm.alpha_rad + kPi - predicted_F.alpha_rad);
    if (std::abs(d_alpha_flip) < std::abs(d_alpha)) {  // (−ρ, α + π) is the same line
      d_alpha = d_alpha_flip;
      d_rho = -lm.rho_m - predicted_F.rho_m;
    }
    const bool in_window =
        std::abs(d_alpha) < config_.association_alpha_window_rad && std::abs(d_rho) < config_.association_rho_window_m;
    Eigen::Vector2d nu;
    SensorJacobian H;
    Eigen::Matrix2d S;
    if (!innovation_for(z, i, nu, H, S)) continue;
    const double d2 = nu.dot(inverse2(S) * nu);  // Mahalanobis gate
    const bool gated = d2 <= config_.mahalanobis_gate;
    if (in_window) {
      ++best.window_candidates;
      if (best.window_best < 0 || d2 < best.window_best_d2) {
        best.window_best = i;
        best.window_best_d2 = d2;
      }
    }
    best.any_candidate = best.any_candidate || in_window || gated;
    if (gated && (best.landmark < 0 || d2 < best.mahalanobis_sq)) {
      best.landmark = i;
      best.mahalanobis_sq = d2;
    }
  }
  return best;
}

LineOutcome EkfSlam::process_line(const LineMeasurement& z) noexcept {
  if (!is_finite(z.line) || !is_positive_definite(z.covariance)) {
    ++counters_.invalid_measurements;
    return LineOutcome::kRejectedInvalid;
  }
  Association a = associate(z);
  if (a.landmark < 0 && a.window_candidates == 1 && a.window_best_d2 <= config_.unique_candidate_gate) {
    a.landmark = a.window_best;  // one landmark in the window: the same line, farther than the gate
    a.mahalanobis_sq = a.window_best_d2;
    if (!updated_this_frame_[static_cast<std::size_t>(a.landmark)]) ++counters_.unique_updates;
  }
  if (a.landmark >= 0) {
    if (updated_this_frame_[static_cast<std::size_t>(a.landmark)]) {
      ++counters_.duplicates_rejected;
      return LineOutcome::kRejectedDuplicate;
    }
    Eigen::Vector2d nu;
    SensorJacobian H;
    Eigen::Matrix2d S;
    innovation_for(z, a.landmark, nu, H, S);
    update(a.landmark, nu, H, S, z.covariance);
    updated_this_frame_[static_cast<std::size_t>(a.landmark)] = true;
    ++counters_.updates;
    counters_.nis_sum += a.mahalanobis_sq;
    return LineOutcome::kUpdated;
  }
  if (a.any_candidate) {
    ++counters_.ambiguous_rejected;
    return LineOutcome::kRejectedAmbiguous;
  }
  if (!constrained(z)) {
    ++counters_.unconstrained_rejected;
    return LineOutcome::kRejectedUnconstrained;
  }
  if (landmark_count_ >= config_.max_landmarks) {
    ++counters_.landmarks_rejected;
    return LineOutcome::kRejectedStateFull;
  }
  add_landmark(z);
  updated_this_frame_[static_cast<std::size_t>(landmark_count_ - 1)] = true;
  ++counters_.landmarks_added;
  return LineOutcome::kNewLandmark;
}

void EkfSlam::update(int i, const Eigen::Vector2d& nu, const SensorJacobian& H, const Eigen::Matrix2d& S,
                     const Eigen::Matrix2d& Q) noexcept {
  const int n = state_dim();
  const int j = landmark_offset(i);
  auto sigma = sigma_.topLeftCorner(n, n);
  auto ph = ph_.topRows(n);
  auto gain = gain_.topRows(n);
  // Σ Hᵀ with H non-zero in columns 0..2 and j..j+1 only (Eq. 3.27).
  ph.noalias() = sigma.leftCols(3).lazyProduct(H.robot.transpose());
  ph.noalias() += sigma.middleCols(j, 2).lazyProduct(H.landmark.transpose());
  gain.noalias() = ph.lazyProduct(inverse2(S));  // Eq. 3.3: K = Σ Hᵀ S⁻¹
  mu_.head(n).noalias() += gain.lazyProduct(nu);
  mu_(2) = wrap_angle(mu_(2));
  for (int l = 0; l < landmark_count_; ++l) mu_(landmark_offset(l) + 1) = wrap_angle(mu_(landmark_offset(l) + 1));

  // Joseph form Σ' = (I − K H) Σ (I − K H)ᵀ + K Q Kᵀ, factored for the sparse H:
  //   W = Σ (I − K H)ᵀ = Σ − (Σ Hᵀ) Kᵀ;  Σ' = W − K (H W) + K Q Kᵀ.   O(n²).
  sigma.noalias() -= ph.lazyProduct(gain.transpose());
  auto hw = rows_.topLeftCorner(2, n);
  hw.noalias() = H.robot.lazyProduct(sigma.topRows(3));
  hw.noalias() += H.landmark.lazyProduct(sigma.middleRows(j, 2));
  sigma.noalias() -= gain.lazyProduct(hw);
  ph.noalias() = gain.lazyProduct(Q);  // reuse: K Q
  sigma.noalias() += ph.lazyProduct(gain.transpose());
  symmetrize();
}

bool EkfSlam::constrained(const LineMeasurement& z) const noexcept {
  const Pose2D p = pose();
  const InverseJacobian J = jacobian_inverse(p, z.line);
  const Eigen::Matrix3d srr = sigma_.topLeftCorner<3, 3>();
  const Eigen::Matrix2d P =
      J.pose * srr * J.pose.transpose() + J.measurement * z.covariance * J.measurement.transpose();
  return P(0, 0) <= config_.init_max_sigma_rho_m * config_.init_max_sigma_rho_m &&
         P(1, 1) <= config_.init_max_sigma_alpha_rad * config_.init_max_sigma_alpha_rad;
}

void EkfSlam::add_landmark(const LineMeasurement& z) noexcept {
  const int n = state_dim();
  const Pose2D p = pose();
  const Line2D lm = landmark_from_measurement(p, z.line);
  const InverseJacobian J = jacobian_inverse(p, z.line);
  mu_(n) = lm.rho_m;
  mu_(n + 1) = lm.alpha_rad;
  // Covariance of the new landmark from the Jacobian of the inverse model.
  const Eigen::Matrix3d srr = sigma_.topLeftCorner<3, 3>();
  sigma_.block<2, 2>(n, n) =
      J.pose * srr * J.pose.transpose() + J.measurement * z.covariance * J.measurement.transpose();
  auto cross = rows_.topLeftCorner(2, n);
  cross.noalias() = J.pose.lazyProduct(sigma_.topLeftCorner(3, n));
  sigma_.block(n, 0, 2, n) = cross;
  sigma_.block(0, n, n, 2) = cross.transpose();
  ++landmark_count_;
}

void EkfSlam::symmetrize() noexcept {
  const int n = state_dim();
  for (int c = 0; c < n; ++c) {
    for (int r = c + 1; r < n; ++r) {
      const double v = 0.5 * (sigma_(r, c) + sigma_(c, r));
      sigma_(r, c) = v;
      sigma_(c, r) = v;
    }
  }
}

}  // namespace coopnav::estimation
