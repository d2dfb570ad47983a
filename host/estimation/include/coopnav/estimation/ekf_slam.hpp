// coopnav/estimation/ekf_slam.hpp — EKF-SLAM with floor lines as landmarks
// (thesis §3.2–3.3): state s = [x y θ c_R c_L c_b ρ1 α1 … ρk αk] — Eq. 3.7 /
// 3.20 plus the odometry calibration c (relative errors of the two wheel radii
// and the baseline, see odometry_model.hpp). The thesis treats the radius and
// baseline errors as white noise in M (Eq. 3.17); they are constant biases, and
// a white-noise M can only cover them by inflating the per-step noise, so the
// heading drifts between sightings of lines. Estimating c (constant, prior
// σ from EkfSlamConfig) lets every re-observed line calibrate the odometry.
//
// Memory: the state and covariance are fixed-size members sized for
// kMaxLandmarks (kMaxStateDim² doubles ≈ 78 KB for 48 landmarks), plus O(kMaxStateDim)
// workspace; an EkfSlam object is ~82 KB, so create it at start-up (heap or static),
// not on a real-time thread's stack. Only the active block (n = 3 + 2k) is touched.
//
// Real-time safety: after construction, predict(), process_line(),
// begin_frame() and all accessors are noexcept and allocation-free (checked
// with EIGEN_RUNTIME_NO_MALLOC in the debug tests). Errors are enums and counters.
//
// Complexity per call (n = active state dimension, k landmarks):
//   predict        O(n)     (robot rows and columns only)
//   process_line   O(k) association + O(n²) Joseph-form update, or O(n) to add a landmark
//
// Not thread-safe: one owner (the host loop) calls it.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>

#include <Eigen/Core>

#include "coopnav/estimation/line_model.hpp"
#include "coopnav/estimation/odometry_model.hpp"
#include "coopnav/estimation/pose2d.hpp"

namespace coopnav::estimation {

inline constexpr int kMaxLandmarks = 48;
inline constexpr int kRobotStateDim = 3;     // x, y, θ
inline constexpr int kOdometryParamDim = 3;  // c_R, c_L, c_b
inline constexpr int kOdometryParamOffset = kRobotStateDim;
inline constexpr int kFirstLandmarkOffset = kRobotStateDim + kOdometryParamDim;
inline constexpr int kLandmarkDim = 2;
inline constexpr int kMaxStateDim = kFirstLandmarkOffset + kLandmarkDim * kMaxLandmarks;

// 99 % quantile of χ² with 2 degrees of freedom: the Mahalanobis gate.
inline constexpr double kChi2Gate2Dof99 = 9.2103;
// The looser gate for a line with a single landmark in its window (EkfSlamConfig).
inline constexpr double kUniqueCandidateGate = 30.0;

struct EkfSlamConfig {
  DiffDriveGeometry geometry;    // nominal geometry (what the filter believes)
  OdometryNoise odometry_noise;  // M_R, M_L of Eq. 3.17
  Pose2D initial_pose;           // the filter's frame: (0, 0, 0) in the thesis experiment
  Eigen::Matrix3d initial_pose_covariance = Eigen::Matrix3d::Zero();
  // Prior σ of the odometry calibration c = (c_R, c_L, c_b) (relative errors,
  // mean 0). Must be > 0 (Σ positive definite).
  Eigen::Vector3d odometry_param_sigma{0.01, 0.01, 0.05};
  // §3.3.3 comparison in the fixed frame: a landmark is a candidate when the
  // line predicted from the measurement differs from it by less than these.
  double association_rho_window_m = 0.25;
  double association_alpha_window_rad = 0.26;  // 15°
  double mahalanobis_gate = kChi2Gate2Dof99;
  // Rotation-aware prediction noise: the heading's variance grows by
  // (rotation_noise_fraction · |Δθ|)² per step besides V M Vᵀ, for what turns
  // add beyond the wheels' slip (scrub, a baseline that is not one number).
  // 0 (off) by default: no gain measured in the sweep (docs/slam.md).
  double rotation_noise_fraction = 0.0;
  // An ambiguous line (outside the gate) whose §3.3.3 window holds exactly
  // one landmark is fused with it when its d² is within this looser gate (on
  // a tile floor the spacing exceeds the window, so one candidate is not an
  // ambiguity of identity, only of size: rejecting it leaves the error that
  // pushed it out of the gate uncorrected). mahalanobis_gate: off. The
  // sweep's measurement (docs/slam.md): 20 -> 12 goal misses at 30, 14 at 60.
  double unique_candidate_gate = kUniqueCandidateGate;
  // A line becomes a landmark only when its inverse-model covariance (robot
  // and measurement parts) is within these σ: otherwise it is rejected and
  // counted (unconstrained_rejected); a later view initialises it. Off by
  // default (infinite): measured in docs/slam.md, it removes the sweep's
  // spurious far-view landmarks but leaves thesis-3.5 lines unmapped.
  double init_max_sigma_rho_m = std::numeric_limits<double>::infinity();
  double init_max_sigma_alpha_rad = std::numeric_limits<double>::infinity();
  int max_landmarks = kMaxLandmarks;  // <= kMaxLandmarks; lets a test fill the state quickly
};

struct LineMeasurement {
  Line2D line;                                           // (ρM, αM) in the robot frame (Eq. 3.21)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();  // Q_t
};

enum class PredictStatus { kOk, kRejectedNonFinite };

enum class LineOutcome {
  kUpdated,                // associated with a landmark and fused (Eq. 3.3, Joseph form)
  kNewLandmark,            // appended to the state
  kRejectedStateFull,      // a new line but the state holds max_landmarks
  kRejectedAmbiguous,      // near a landmark in F (§3.3.3) but outside the Mahalanobis gate
  kRejectedDuplicate,      // a second line of this frame matched an already updated landmark
  kRejectedInvalid,        // non-finite values or a covariance that is not positive definite
  kRejectedUnconstrained,  // a new line whose landmark covariance exceeds init_max_sigma_*
};

struct EkfSlamCounters {
  std::uint64_t predictions = 0;
  std::uint64_t odometry_rejected = 0;  // NaN / inf odometry
  std::uint64_t updates = 0;
  std::uint64_t landmarks_added = 0;
  std::uint64_t landmarks_rejected = 0;  // state full
  std::uint64_t ambiguous_rejected = 0;
  std::uint64_t duplicates_rejected = 0;
  std::uint64_t invalid_measurements = 0;
  std::uint64_t unconstrained_rejected = 0;  // new lines too uncertain to initialise a landmark
  std::uint64_t unique_updates = 0;          // of `updates`: through unique_candidate_gate
  // Σ of the normalised innovation squared νᵀ S⁻¹ ν of the updates (NIS, 2 dof):
  // nis_sum / updates is the mean NIS. Gated at mahalanobis_gate, so its
  // expected value for a consistent filter is that of a χ²₂ truncated at the
  // gate (1.90 at the 99 % gate), not 2.
  double nis_sum = 0.0;
};

struct Association {
  int landmark = -1;            // index, or -1 when none passed the gate
  double mahalanobis_sq = 0.0;  // of the chosen landmark
  bool any_candidate = false;   // some landmark was inside the §3.3.3 window or the gate
  int window_candidates = 0;    // landmarks inside the §3.3.3 window
  int window_best = -1;         // the one of them with the smallest d²
  double window_best_d2 = 0.0;
};

class EkfSlam {
 public:
  using StateVector = Eigen::Matrix<double, kMaxStateDim, 1>;
  using StateMatrix = Eigen::Matrix<double, kMaxStateDim, kMaxStateDim>;

  explicit EkfSlam(const EkfSlamConfig& config) noexcept;

  // Back to the initial pose with no landmarks; counters cleared.
  void reset() noexcept;

  // EKF prediction (Eq. 3.2) with the encoder increments as input.
  PredictStatus predict(const WheelIncrement& u) noexcept;

  // Marks the start of a camera frame (footnote 5: one update per detected line per frame).
  void begin_frame() noexcept;
  // Association (§3.3.3 + gate) and then an update, a new landmark, or a counted rejection.
  LineOutcome process_line(const LineMeasurement& z) noexcept;

  // The association process_line would make, without changing the filter.
  Association associate(const LineMeasurement& z) const noexcept;

  Pose2D pose() const noexcept;
  Eigen::Matrix3d pose_covariance() const noexcept;
  // Current odometry calibration estimate c = (c_R, c_L, c_b).
  Eigen::Vector3d odometry_params() const noexcept { return mu_.segment<kOdometryParamDim>(kOdometryParamOffset); }
  int landmark_count() const noexcept { return landmark_count_; }
  Line2D landmark(int i) const noexcept;
  Eigen::Matrix2d landmark_covariance(int i) const noexcept;
  int state_dim() const noexcept { return kFirstLandmarkOffset + kLandmarkDim * landmark_count_; }
  // Active blocks of the mean and covariance.
  Eigen::VectorBlock<const StateVector> mean() const noexcept { return mu_.head(state_dim()); }
  Eigen::Block<const StateMatrix> covariance() const noexcept { return sigma_.topLeftCorner(state_dim(), state_dim()); }
  const EkfSlamCounters& counters() const noexcept { return counters_; }
  const EkfSlamConfig& config() const noexcept { return config_; }

 private:
  bool innovation_for(const LineMeasurement& z, int i, Eigen::Vector2d& nu, SensorJacobian& H,
                      Eigen::Matrix2d& S) const noexcept;
  void update(int i, const Eigen::Vector2d& nu, const SensorJacobian& H, const Eigen::Matrix2d& S,
              const Eigen::Matrix2d& Q) noexcept;
  bool constrained(const LineMeasurement& z) const noexcept;  // the new landmark's σ within init_max_sigma_*
  void add_landmark(const LineMeasurement& z) noexcept;
  void symmetrize() noexcept;

  EkfSlamConfig config_;
  EkfSlamCounters counters_;
  int landmark_count_ = 0;
  StateVector mu_;
  StateMatrix sigma_;
  // Workspace, sized once.
  Eigen::Matrix<double, kMaxStateDim, 2> ph_;    // Σ Hᵀ
  Eigen::Matrix<double, kMaxStateDim, 2> gain_;  // K
  Eigen::Matrix<double, 3, kMaxStateDim> rows_;  // scratch rows
  std::array<bool, kMaxLandmarks> updated_this_frame_{};
};

}  // namespace coopnav::estimation
