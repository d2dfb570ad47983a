// coopnav/sim/slam_experiment.hpp — the thesis experiment (§3.5, Table 3.2)
// in simulation: the robot follows the scenario's path (DiffDriveTruth), each
// iteration the EKF predicts with the encoder odometry, and the floor camera's
// frame goes through threshold -> Hough -> image-to-floor conversion (host/vision)
// -> association and updates (host/estimation). The filter starts at (0, 0, 0):
// the true start pose is only used afterwards, to correct the map into the
// world frame for comparison ("Corrigido" of Table 3.2).
//
// NOT real-time code as a whole (construction allocates, results are vectors),
// though the per-frame vision + EKF part it drives runs on preallocated buffers.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "coopnav/estimation/consistency.hpp"
#include "coopnav/estimation/ekf_slam.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/sim/floor_camera.hpp"
#include "coopnav/sim/scenario.hpp"
#include "coopnav/telemetry/slam_map_figures.hpp"
#include "coopnav/vision/floor_lines.hpp"
#include "coopnav/vision/hough.hpp"

namespace coopnav::sim {

struct StepRecord {
  int iteration = 0;
  coopnav::Pose2D truth_world;    // T_world_robot
  coopnav::Pose2D truth_filter;   // the same pose in the filter's frame (true start = origin)
  coopnav::Pose2D estimate;       // EKF, filter frame
  coopnav::Pose2D odometry_only;  // dead reckoning of the same encoder data, filter frame
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double nees = 0.0;  // robot-pose NEES (3 dof)
  int lines_detected = 0;
  int landmarks = 0;
};

struct LandmarkResult {
  estimation::Line2D truth_world;
  bool found = false;                  // some landmark was matched to this line
  bool in_view = false;                // the line crossed the image (LineVisibility) at some step
  estimation::Line2D estimate_filter;  // in the filter's frame ("Calculado")
  estimation::Line2D estimate_world;   // corrected with the true start pose ("Corrigido")
  double rho_error_m = 0.0;
  double alpha_error_rad = 0.0;
};

struct ExperimentResult {
  std::uint32_t seed = 0;
  bool stopped_early = false;  // `stop` was set: the steps are the iterations done
  int iterations_planned = 0;
  std::vector<StepRecord> steps;
  std::vector<LandmarkResult> landmarks;           // one per true floor line
  std::vector<estimation::Line2D> spurious_world;  // those landmarks, corrected into the world
  int spurious_landmarks = 0;                      // landmarks within kSpuriousRhoM / kSpuriousAlphaRad of no true line
  double max_rho_error_m = 0.0;                    // over the lines found in the map; NaN when none was
  double max_alpha_error_rad = 0.0;
  int lines_unobserved = 0;           // true lines never in the camera's view (and not in the map)
  int lines_missed = 0;               // true lines in view at some step but not in the map
  double nees_mean = 0.0;             // time average of the robot-pose NEES (3 dof)
  estimation::Chi2Band nees_band_95;  // its 95 % band (consistency.hpp)
  double robot_position_rmse_m = 0.0;
  double odometry_only_position_rmse_m = 0.0;
  estimation::EkfSlamCounters counters;
  std::size_t hough_lines_dropped = 0;
  std::size_t conversions_rejected = 0;
};

// Filter configuration derived from a scenario (nominal geometry, M of Eq. 3.17, Q).
estimation::EkfSlamConfig filter_config(const Scenario& scenario);

class SlamExperiment {
 public:
  // Allocates the camera, images, Hough accumulator and filter. kFloorTexture
  // covers the path's neighbourhood (the nominal path +- 1 m).
  SlamExperiment(const Scenario& scenario, FloorImageMode mode);
  ~SlamExperiment();

  // One complete run with `seed` (slip and pixel noise). `progress` (optional)
  // is called after each iteration with (done, total). `stop` (optional) is
  // polled after each iteration: once set, the run ends there (stopped_early)
  // and the result covers the iterations done.
  ExperimentResult run(std::uint32_t seed, const std::function<void(int, int)>& progress = {},
                       const std::atomic<bool>* stop = nullptr);

  // The per-frame pipeline on a given gray image (threshold -> Hough -> refine ->
  // conversion -> association / update) with the filter in its current state.
  // Returns the number of lines handed to the filter. For tests of bad frames.
  int observe(const cv::Mat& gray, ExperimentResult& r);
  const estimation::EkfSlam& filter() const noexcept { return *filter_; }
  estimation::EkfSlam& mutable_filter() noexcept { return *filter_; }
  void reset_filter() noexcept { filter_->reset(); }

  const Scenario& scenario() const noexcept { return scenario_; }
  const FloorCamera& camera() const noexcept { return *camera_; }

 private:
  int process_frame(const coopnav::Pose2D& T_world_robot, std::uint32_t noise_seed, ExperimentResult& r);

  Scenario scenario_;
  std::unique_ptr<FloorCamera> camera_;
  std::unique_ptr<loop::FloorObserver> observer_;
  std::unique_ptr<estimation::EkfSlam> filter_;
  Eigen::Matrix3d H_image_floor_, H_floor_image_;
  cv::Mat gray_;
};

// A landmark farther than this from every true line is spurious.
inline constexpr double kSpuriousRhoM = 0.05;
inline constexpr double kSpuriousAlphaRad = 0.05235987755982988;  // 3°

// Matches estimated landmarks (filter frame) to the true lines after correcting
// them with the true start pose (window 0.25 m / 15°, the closest one per line);
// fills landmarks, spurious_landmarks, the max errors over the lines found and
// lines_missed (every line not found; count_observed_lines splits it).
void evaluate_map(const std::vector<estimation::Line2D>& estimated_filter, const coopnav::Pose2D& true_start,
                  const std::vector<FloorLine>& truth_world, ExperimentResult& result);

// After evaluate_map: the lines not found are split into lines_unobserved
// (never in view, LineVisibility) and lines_missed (in view); sets in_view.
void count_observed_lines(const std::vector<bool>& in_view, ExperimentResult& result);

// The summary figures of a run (max errors in degrees, counters, NEES band).
telemetry::SlamMapFigures map_figures(const ExperimentResult& r);
// The map figures from a filter's counters and evaluate_map / count_observed_lines' result (no NEES).
telemetry::SlamMapFigures map_figures(const ExperimentResult& map, const estimation::EkfSlamCounters& c);

}  // namespace coopnav::sim
