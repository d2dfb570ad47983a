#include "coopnav/sim/slam_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/diffdrive_truth.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/homography.hpp"
#include "coopnav/vision/image_line.hpp"
#include "coopnav/vision/threshold.hpp"

namespace coopnav::sim {

using estimation::Line2D;
using estimation::Pose2D;

namespace {

constexpr double kRefineBandPx = 5.0;  // half-width of the band refine_line() fits in

// World rectangle the camera can see along the nominal path.
FloorArea path_area(const Scenario& s, const FloorCamera& camera) {
  double reach_m = 0.0;  // farthest floor point of the image corners from the robot origin
  const CameraIntrinsics& k = camera.intrinsics();
  for (const Eigen::Vector2d& uv : {Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(k.width_px - 0.5, -0.5),
                                   Eigen::Vector2d(-0.5, k.height_px - 0.5),
                                   Eigen::Vector2d(k.width_px - 0.5, k.height_px - 0.5)}) {
    const Eigen::Vector3d d = camera.T_robot_camera().linear() * unproject(k, uv);
    if (!(d.z() < -1e-6)) throw std::invalid_argument("camera_floor: an image corner looks above the horizon");
    const Eigen::Vector3d p = camera.T_robot_camera().translation() - d * (camera.T_robot_camera().translation().z() / d.z());
    reach_m = std::max(reach_m, p.head<2>().norm());
  }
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

vision::HoughConfig hough_config(const CameraIntrinsics& k) {
  vision::HoughConfig c;
  c.width_px = k.width_px;
  c.height_px = k.height_px;
  c.rho_resolution_px = 1.0;
  c.theta_bins = 180;
  // A joint crossing a third of the image's smaller side.
  c.vote_threshold = std::max(10, std::min(k.width_px, k.height_px) / 3);
  return c;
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

// Least-squares refinement of a Hough line on the binary image: the set pixels
// within band_px of the line, their centroid and principal axis (total least
// squares) give the line's centre (a joint is several pixels wide, and Hough
// cells are 1 px x 1°). Keeps the Hough line when fewer than 10 pixels fall in
// the band. O(w h), no allocation.
void refine_line(const cv::Mat& binary, double band_px, double& rho_px, double& theta_rad) {
  const double c = std::cos(theta_rad), s = std::sin(theta_rad);
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (int y = 0; y < binary.rows; ++y) {
    const std::uint8_t* row = binary.ptr<std::uint8_t>(y);
    for (int x = 0; x < binary.cols; ++x) {
      if (row[x] == 0 || std::abs(x * c + y * s - rho_px) > band_px) continue;
      n += 1;
      sx += x;
      sy += y;
      sxx += static_cast<double>(x) * x;
      sxy += static_cast<double>(x) * y;
      syy += static_cast<double>(y) * y;
    }
  }
  if (n < 10) return;
  const double mx = sx / n, my = sy / n;
  const double cxx = sxx / n - mx * mx, cxy = sxy / n - mx * my, cyy = syy / n - my * my;
  // Normal = eigenvector of the smaller eigenvalue of the scatter matrix.
  const double axis = 0.5 * std::atan2(2.0 * cxy, cxx - cyy);  // direction of the major axis
  double nx = -std::sin(axis), ny = std::cos(axis);
  if (nx * c + ny * s < 0.0) {
    nx = -nx;
    ny = -ny;
  }
  theta_rad = std::atan2(ny, nx);
  rho_px = nx * mx + ny * my;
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
  hough_ = std::make_unique<vision::HoughDetector>(hough_config(k));
  filter_ = std::make_unique<estimation::EkfSlam>(filter_config(scenario_));
  gray_.create(k.height_px, k.width_px, CV_8UC1);
  binary_.create(k.height_px, k.width_px, CV_8UC1);
}

SlamExperiment::~SlamExperiment() = default;

// Covariance of a floor line (ρM, αM) through the floor images q0, q1 of the
// ends of its image segment: each end is uncertain by sigma_px along the image
// normal, i.e. by e_i ~ N(0, σ_i²) metres across the floor line (σ_i from the
// local scale of the homography). Then δα = (e1 − e0)/D and δρ is the offset
// interpolated at the foot of the perpendicular from the robot origin. Plus the
// scenario's floor terms (sigma_rho_m, sigma_alpha) for what this ignores.
Eigen::Matrix2d SlamExperiment::line_covariance(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1,
                                                const vision::RobotFloorLine& line) const {
  const double sigma_px = scenario_.filter.sigma_image_px;
  Eigen::Vector2d q[2];
  const Eigen::Vector2d dir_px = (p1 - p0).normalized();
  const Eigen::Vector2d normal_px(-dir_px.y(), dir_px.x());
  const Eigen::Vector2d n_floor(std::cos(line.alpha_rad), std::sin(line.alpha_rad));
  double sigma_m[2] = {0.0, 0.0};
  const Eigen::Vector2d ends[2] = {p0, p1};
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d shifted;
    if (!vision::apply_homography(H_floor_image_, ends[i], q[i]) ||
        !vision::apply_homography(H_floor_image_, ends[i] + normal_px, shifted)) {
      return Eigen::Matrix2d::Zero();  // rejected by the filter as invalid
    }
    sigma_m[i] = sigma_px * std::abs(n_floor.dot(shifted - q[i]));
  }
  const Eigen::Vector2d d_floor(-n_floor.y(), n_floor.x());
  const double s0 = d_floor.dot(q[0]), s1 = d_floor.dot(q[1]);
  const double length_m = s1 - s0;
  if (std::abs(length_m) < 1e-6) return Eigen::Matrix2d::Zero();
  // [δρ, δα] = J [e0, e1]: ρ at s = 0 on the line through (s0, e0), (s1, e1).
  const double w1 = (0.0 - s0) / length_m, w0 = 1.0 - w1;
  Eigen::Matrix2d J;
  J << w0, w1, -1.0 / length_m, 1.0 / length_m;
  const Eigen::Matrix2d E = Eigen::Vector2d(sigma_m[0] * sigma_m[0], sigma_m[1] * sigma_m[1]).asDiagonal();
  const double sr = scenario_.filter.sigma_rho_m, sa = scenario_.filter.sigma_alpha_rad;
  return J * E * J.transpose() + Eigen::Matrix2d(Eigen::Vector2d(sr * sr, sa * sa).asDiagonal());
}

int SlamExperiment::process_frame(const Pose2D& T_world_robot, std::uint32_t noise_seed, ExperimentResult& r) {
  camera_->render(T_world_robot, noise_seed, gray_);
  return observe(gray_, r);
}

int SlamExperiment::observe(const cv::Mat& gray, ExperimentResult& r) {
  vision::ThresholdConfig tc;
  tc.threshold = scenario_.camera_floor.threshold;
  tc.polarity = vision::Polarity::kDarkIsSet;
  if (vision::binarize(gray, tc, binary_) != vision::ThresholdStatus::kOk) return 0;
  vision::HoughLines image_lines;
  if (hough_->detect(binary_, image_lines) != vision::HoughStatus::kOk) return 0;
  r.hough_lines_dropped += image_lines.dropped;
  filter_->begin_frame();
  int converted = 0;
  for (std::size_t i = 0; i < image_lines.count; ++i) {
    const vision::HoughLine& h = image_lines.lines[i];
    double rho_px = h.rho_px, theta_rad = h.theta_rad;
    refine_line(binary_, kRefineBandPx, rho_px, theta_rad);
    // §3.4.2: two image points of the line -> floor of M -> (ρM, αM).
    Eigen::Vector2d p0, p1;
    vision::RobotFloorLine line;
    if (!vision::clip_line_to_image(rho_px, theta_rad, gray.cols, gray.rows, p0, p1) ||
        vision::image_line_to_robot_floor(H_floor_image_, rho_px, theta_rad, gray.cols, gray.rows, line) !=
            vision::LineConversionStatus::kOk) {
      ++r.conversions_rejected;
      continue;
    }
    filter_->process_line({{line.rho_m, line.alpha_rad}, line_covariance(p0, p1, line)});  // Eq. 3.21
    ++converted;
  }
  return converted;
}

ExperimentResult SlamExperiment::run(std::uint32_t seed, const std::function<void(int, int)>& progress) {
  ExperimentResult r;
  r.seed = seed;
  filter_->reset();
  DiffDriveTruth truth(scenario_.robot, scenario_.odometry, seed);
  const estimation::DiffDriveGeometry nominal = nominal_geometry(scenario_.odometry);
  const Pose2D start = scenario_.robot.start;
  const Pose2D T_filter_world = estimation::inverse(start);
  Pose2D odometry_only{0.0, 0.0, 0.0};
  r.steps.reserve(static_cast<std::size_t>(truth.iteration_count()));
  double sq_slam = 0.0, sq_odo = 0.0, nees_sum = 0.0;
  TruthStep t;
  while (truth.step(t)) {
    filter_->predict(t.odometry);
    odometry_only = estimation::predict_pose(odometry_only, nominal, t.odometry);
    StepRecord s;
    s.iteration = truth.iterations_done();
    s.lines_detected = process_frame(t.T_world_robot, seed * 100003u + static_cast<std::uint32_t>(s.iteration), r);
    s.truth_world = t.T_world_robot;
    s.truth_filter = estimation::compose(T_filter_world, t.T_world_robot);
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
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, r.steps.size()));
  r.robot_position_rmse_m = std::sqrt(sq_slam / n);
  r.odometry_only_position_rmse_m = std::sqrt(sq_odo / n);
  r.nees_mean = nees_sum / n;
  r.counters = filter_->counters();
  std::vector<Line2D> estimated;
  for (int i = 0; i < filter_->landmark_count(); ++i) estimated.push_back(filter_->landmark(i));
  evaluate_map(estimated, start, scenario_.floor.lines, r);
  return r;
}

void evaluate_map(const std::vector<Line2D>& estimated_filter, const Pose2D& true_start,
                  const std::vector<FloorLine>& truth_world, ExperimentResult& r) {
  constexpr double kMatchRhoM = 0.25, kMatchAlphaRad = 0.26;  // same window as the association
  std::vector<bool> used(estimated_filter.size(), false);
  r.landmarks.clear();
  r.max_rho_error_m = 0.0;
  r.max_alpha_error_rad = 0.0;
  for (const FloorLine& t : truth_world) {
    LandmarkResult lr;
    lr.truth_world = {t.rho_m, t.alpha_rad};
    double best_score = std::numeric_limits<double>::infinity();
    std::size_t best = 0;
    for (std::size_t i = 0; i < estimated_filter.size(); ++i) {
      // Correct into the world: the filter frame's pose in the world is the true start.
      const Line2D w = estimation::landmark_from_measurement(true_start, estimated_filter[i]);
      double d_rho = 0.0, d_alpha = 0.0;
      line_difference(w, lr.truth_world, d_rho, d_alpha);
      if (std::abs(d_rho) > kMatchRhoM || std::abs(d_alpha) > kMatchAlphaRad) continue;
      const double score = std::abs(d_rho) / kMatchRhoM + std::abs(d_alpha) / kMatchAlphaRad;
      if (score < best_score) {
        best_score = score;
        best = i;
        lr.found = true;
        lr.estimate_filter = estimated_filter[i];
        lr.estimate_world = estimation::canonical(w);
        lr.rho_error_m = std::abs(d_rho);
        lr.alpha_error_rad = std::abs(d_alpha);
      }
    }
    if (lr.found) {
      used[best] = true;
      r.max_rho_error_m = std::max(r.max_rho_error_m, lr.rho_error_m);
      r.max_alpha_error_rad = std::max(r.max_alpha_error_rad, lr.alpha_error_rad);
    } else {
      r.max_rho_error_m = std::numeric_limits<double>::infinity();
      r.max_alpha_error_rad = std::numeric_limits<double>::infinity();
    }
    r.landmarks.push_back(lr);
  }
  r.spurious_landmarks = static_cast<int>(std::count(used.begin(), used.end(), false));
}

}  // namespace coopnav::sim
