#include "coopnav/sim/slam_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "coopnav/common/angles.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/sim/diffdrive_truth.hpp"
#include "coopnav/sim/line_visibility.hpp"
#include "coopnav/vision/floor_lines.hpp"

namespace coopnav::sim {

using coopnav::Pose2D;
using estimation::Line2D;

namespace {

// World rectangle the camera can see along the nominal path.
FloorArea path_area(const Scenario& s, const FloorCamera& camera) {
  const double reach_m = floor_camera_reach_m(camera.intrinsics(), camera.T_robot_camera());
  const double margin_m = reach_m + 0.3;  // + the truth's drift from the nominal path
  Pose2D p = s.robot.start;
  FloorArea a{p.x_m, p.x_m, p.y_m, p.y_m};
  const estimation::DiffDriveGeometry g{1.0, 1.0, 2.0};
  for (const estimation::RobotDisplacement& d : plan_iterations(s.robot)) {
    p = estimation::predict_pose(p, g, {d.linear_m + d.angular_rad, d.linear_m - d.angular_rad});
    a.x_min_m = std::min(a.x_min_m, p.x_m);
    a.x_max_m = std::max(a.x_max_m, p.x_m);
    a.y_min_m = std::min(a.y_min_m, p.y_m);
    a.y_max_m = std::max(a.y_max_m, p.y_m);
  }
  return {a.x_min_m - margin_m, a.x_max_m + margin_m, a.y_min_m - margin_m, a.y_max_m + margin_m};
}

// (ρ, α) distance with the (−ρ, α + π) equivalence.
void line_difference(const Line2D& a, const Line2D& b, double& d_rho_m, double& d_alpha_rad) {
  d_alpha_rad = wrap_angle(a.alpha_rad - b.alpha_rad);
  d_rho_m = a.rho_m - b.rho_m;
  const double flipped = wrap_angle(a.alpha_rad + kPi - b.alpha_rad);
  if (std::abs(flipped) < std::abs(d_alpha_rad)) {
    d_alpha_rad = flipped;
    d_rho_m = -a.rho_m - b.rho_m;
  }
}

}  // namespace

estimation::EkfSlamConfig filter_config(const Scenario& s) {
  estimation::EkfSlamConfig c;
  c.geometry = nominal_geometry(s.odometry);
  const OdometrySpec& o = s.odometry;
  // M of Eq. 3.17: the scenario's gain, or the slip (the radius and baseline
  // errors are constant biases; the filter estimates them in its state).
  const double gain = o.noise_gain > 0.0 ? o.noise_gain : o.slip_sigma;
  c.odometry_noise = {gain, gain};
  const double sr = s.filter.calibration_sigma_radius, sb = s.filter.calibration_sigma_baseline;
  c.odometry_param_sigma = {sr, sr, sb};
  c.initial_pose = {0.0, 0.0, 0.0};
  c.rotation_noise_fraction = s.filter.rotation_noise_fraction;
  c.unique_candidate_gate = s.filter.unique_candidate_gate;
  c.init_max_sigma_rho_m = s.filter.init_max_sigma_rho_m;
  c.init_max_sigma_alpha_rad = s.filter.init_max_sigma_alpha_rad;
  const double sxy = s.filter.initial_sigma_xy_m, syaw = s.filter.initial_sigma_yaw_rad;
  c.initial_pose_covariance = Eigen::Vector3d(sxy * sxy, sxy * sxy, syaw * syaw).asDiagonal();
  return c;
}

SlamExperiment::SlamExperiment(const Scenario& scenario, FloorImageMode mode) : scenario_(scenario) {
  camera_ = std::make_unique<FloorCamera>(scenario_, FloorImageMode::kRayCast);
  if (mode == FloorImageMode::kFloorTexture) {
    camera_ = std::make_unique<FloorCamera>(scenario_, mode, path_area(scenario_, *camera_), 0.0015);
  }
  const CameraIntrinsics& k = camera_->intrinsics();
  if (vision::floor_homography_from_pose(k, camera_->T_robot_camera(), H_image_floor_, H_floor_image_) !=
      vision::FloorHomographyStatus::kOk) {
    throw std::invalid_argument("camera_floor: the mounting does not image the floor");
  }
  loop::FloorObserverConfig oc;
  oc.width_px = k.width_px;
  oc.height_px = k.height_px;
  oc.threshold = scenario_.camera_floor.threshold;
  oc.local_threshold = scenario_.camera_floor.local_threshold;
  oc.hough_votes = loop::default_hough_votes(k.width_px, k.height_px);
  oc.H_floor_image = H_floor_image_;  // undistorted pixels: the observer removes the lens first
  oc.lens = k;
  oc.noise = {scenario_.filter.sigma_image_px, scenario_.filter.sigma_rho_m, scenario_.filter.sigma_alpha_rad};
  observer_ = std::make_unique<loop::FloorObserver>(oc);
  filter_ = std::make_unique<estimation::EkfSlam>(filter_config(scenario_));
  gray_.create(k.height_px, k.width_px, CV_8UC1);
}

SlamExperiment::~SlamExperiment() = default;

int SlamExperiment::process_frame(const Pose2D& T_world_robot, std::uint32_t noise_seed, ExperimentResult& r) {
  camera_->render(T_world_robot, noise_seed, gray_);
  return observe(gray_, r);
}

int SlamExperiment::observe(const cv::Mat& gray, ExperimentResult& r) {
  const loop::FloorObservation o = observer_->observe(gray, *filter_);
  r.hough_lines_dropped += o.hough_dropped;
  r.conversions_rejected += static_cast<std::size_t>(o.conversions_rejected);
  return o.lines_used;
}

ExperimentResult SlamExperiment::run(std::uint32_t seed, const std::function<void(int, int)>& progress,
                                     const std::atomic<bool>* stop) {
  ExperimentResult r;
  r.seed = seed;
  filter_->reset();
  DiffDriveTruth truth(scenario_.robot, scenario_.odometry, seed);
  const estimation::DiffDriveGeometry nominal = nominal_geometry(scenario_.odometry);
  const Pose2D start = scenario_.robot.start;
  const Pose2D T_filter_world = coopnav::inverse(start);
  Pose2D odometry_only{0.0, 0.0, 0.0};
  r.iterations_planned = truth.iteration_count();
  r.steps.reserve(static_cast<std::size_t>(truth.iteration_count()));
  double sq_slam = 0.0, sq_odo = 0.0, nees_sum = 0.0;
  LineVisibility visibility(camera_->intrinsics(), camera_->T_robot_camera(), scenario_.floor.lines,
                            loop::default_hough_votes(camera_->intrinsics().width_px, camera_->intrinsics().height_px));
  TruthStep t;
  while (truth.step(t)) {
    filter_->predict(t.odometry);
    odometry_only = estimation::predict_pose(odometry_only, nominal, t.odometry);
    StepRecord s;
    s.iteration = truth.iterations_done();
    s.lines_detected = process_frame(t.T_world_robot, seed * 100003u + static_cast<std::uint32_t>(s.iteration), r);
    s.truth_world = t.T_world_robot;
    visibility.add_pose(t.T_world_robot);
    s.truth_filter = coopnav::compose(T_filter_world, t.T_world_robot);
    s.estimate = filter_->pose();
    s.odometry_only = odometry_only;
    s.covariance = filter_->pose_covariance();
    s.landmarks = filter_->landmark_count();
    const Eigen::Vector3d e(s.truth_filter.x_m - s.estimate.x_m, s.truth_filter.y_m - s.estimate.y_m,
                            wrap_angle(s.truth_filter.yaw_rad - s.estimate.yaw_rad));
    s.nees = e.dot(s.covariance.ldlt().solve(e));
    nees_sum += s.nees;
    sq_slam += e.head<2>().squaredNorm();
    sq_odo += std::pow(s.truth_filter.x_m - odometry_only.x_m, 2) + std::pow(s.truth_filter.y_m - odometry_only.y_m, 2);
    r.steps.push_back(s);
    if (progress) progress(s.iteration, truth.iteration_count());
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
      r.stopped_early = truth.iterations_done() < truth.iteration_count();
      break;
    }
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, r.steps.size()));
  r.robot_position_rmse_m = std::sqrt(sq_slam / n);
  r.odometry_only_position_rmse_m = std::sqrt(sq_odo / n);
  r.nees_mean = nees_sum / n;
  r.nees_band_95 = estimation::nees_band_95(3, 1);  // one run (consistency.hpp)
  r.counters = filter_->counters();
  std::vector<Line2D> estimated;
  for (int i = 0; i < filter_->landmark_count(); ++i) estimated.push_back(filter_->landmark(i));
  evaluate_map(estimated, start, scenario_.floor.lines, r);
  count_observed_lines(visibility.in_view(), r);
  return r;
}

void evaluate_map(const std::vector<Line2D>& estimated_filter, const Pose2D& true_start,
                  const std::vector<FloorLine>& truth_world, ExperimentResult& r) {
  constexpr double kMatchRhoM = 0.25, kMatchAlphaRad = 0.26;  // same window as the association
  r.landmarks.clear();
  r.max_rho_error_m = 0.0;
  r.max_alpha_error_rad = 0.0;
  int found = 0;
  for (const FloorLine& t : truth_world) {
    LandmarkResult lr;
    lr.truth_world = {t.rho_m, t.alpha_rad};
    double best_score = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < estimated_filter.size(); ++i) {
      // Correct into the world: the filter frame's pose in the world is the true start.
      const Line2D w = estimation::landmark_from_measurement(true_start, estimated_filter[i]);
      double d_rho = 0.0, d_alpha = 0.0;
      line_difference(w, lr.truth_world, d_rho, d_alpha);
      if (std::abs(d_rho) > kMatchRhoM || std::abs(d_alpha) > kMatchAlphaRad) continue;
      const double score = std::abs(d_rho) / kMatchRhoM + std::abs(d_alpha) / kMatchAlphaRad;
      if (score < best_score) {
        best_score = score;
        lr.found = true;
        lr.estimate_filter = estimated_filter[i];
        lr.estimate_world = estimation::canonical(w);
        lr.rho_error_m = std::abs(d_rho);
        lr.alpha_error_rad = std::abs(d_alpha);
      }
    }
    if (lr.found) {
      ++found;
      r.max_rho_error_m = std::max(r.max_rho_error_m, lr.rho_error_m);
      r.max_alpha_error_rad = std::max(r.max_alpha_error_rad, lr.alpha_error_rad);
    }
    r.landmarks.push_back(lr);
  }
  if (found == 0) {  // no error to report (NaN: null in summary.json)
    r.max_rho_error_m = std::numeric_limits<double>::quiet_NaN();
    r.max_alpha_error_rad = std::numeric_limits<double>::quiet_NaN();
  }
  // Spurious: a landmark within kSpuriousRhoM / kSpuriousAlphaRad of no true line.
  r.spurious_landmarks = 0;
  r.spurious_world.clear();
  for (const Line2D& e : estimated_filter) {
    const Line2D w = estimation::landmark_from_measurement(true_start, e);
    bool near_truth = false;
    for (const FloorLine& t : truth_world) {
      double d_rho = 0.0, d_alpha = 0.0;
      line_difference(w, {t.rho_m, t.alpha_rad}, d_rho, d_alpha);
      near_truth = near_truth || (std::abs(d_rho) <= kSpuriousRhoM && std::abs(d_alpha) <= kSpuriousAlphaRad);
    }
    if (!near_truth) {
      ++r.spurious_landmarks;
      r.spurious_world.push_back(estimation::canonical(w));
    }
  }
  r.lines_unobserved = 0;
  r.lines_missed = static_cast<int>(truth_world.size()) - found;
}

void count_observed_lines(const std::vector<bool>& in_view, ExperimentResult& r) {
  r.lines_unobserved = 0;
  r.lines_missed = 0;
  for (std::size_t i = 0; i < r.landmarks.size() && i < in_view.size(); ++i) {
    r.landmarks[i].in_view = in_view[i];
    if (r.landmarks[i].found) continue;
    if (in_view[i]) {
      ++r.lines_missed;
    } else {
      ++r.lines_unobserved;
    }
  }
}

telemetry::SlamMapFigures map_figures(const ExperimentResult& map, const estimation::EkfSlamCounters& c) {
  telemetry::SlamMapFigures f;
  f.max_rho_error_m = map.max_rho_error_m;
  f.max_alpha_error_deg = rad_to_deg(map.max_alpha_error_rad);
  f.lines_total = static_cast<int>(map.landmarks.size());
  f.lines_unobserved = map.lines_unobserved;
  f.lines_missed = map.lines_missed;
  f.spurious_landmarks = map.spurious_landmarks;
  f.updates = c.updates;
  f.updates_unique = c.unique_updates;
  f.new_landmarks = c.landmarks_added;
  f.ambiguous = c.ambiguous_rejected;
  f.rejected_state_full = c.landmarks_rejected;
  f.rejected_duplicate = c.duplicates_rejected;
  f.rejected_invalid = c.invalid_measurements;
  f.rejected_unconstrained = c.unconstrained_rejected;
  return f;
}

telemetry::SlamMapFigures map_figures(const ExperimentResult& r) {
  telemetry::SlamMapFigures f = map_figures(r, r.counters);
  f.landmarks = r.steps.empty() ? 0 : r.steps.back().landmarks;
  f.nees_mean = r.nees_mean;
  f.nees_band_low = r.nees_band_95.low;
  f.nees_band_high = r.nees_band_95.high;
  return f;
}

}  // namespace coopnav::sim
