#include "mission_plots.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coopnav/common/angles.hpp"
#include "coopnav/telemetry/mission_report.hpp"
#include "coopnav/telemetry/path_plot.hpp"
#include "coopnav/telemetry/time_plot.hpp"

namespace coopnav::telemetry {

namespace {

namespace colours = mission_colours;

// Top-view canvas: the data's extent plus a margin, at most kMaxInner px of plot area, at least kMinInner
// (a narrow extent is widened around its centre), and room on the right for PathPlot's legend.
constexpr int kPathPlotMarginPx = 50;  // PathPlot's frame margin on each side
constexpr double kMaxInnerWidthPx = 900.0, kMaxInnerHeightPx = 760.0;
constexpr double kMinInnerWidthPx = 420.0, kMinInnerHeightPx = 320.0;
constexpr double kLegendWidthPx = 220.0;
constexpr double kMinMarginM = 0.3, kMarginFraction = 0.08;
constexpr double kEstimateReach_m = 5.0;  // how far estimates may widen the view beyond the ground truth
constexpr double kDrawBound_m = 1.0e5;    // |coordinate| bound of drawn points (≤ 1.5e8 px at the largest scale)

// Time panels: four of these stacked make one image (x, y, θ unwrapped, θ wrapped).
constexpr int kPanelWidthPx = 1000, kPanelHeightPx = 250;

struct Extent {
  double x_min = std::numeric_limits<double>::infinity(), x_max = -std::numeric_limits<double>::infinity();
  double y_min = std::numeric_limits<double>::infinity(), y_max = -std::numeric_limits<double>::infinity();
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  bool empty() const { return !(x_min <= x_max); }
};

void widen(double& lo, double& hi, double span) {
  const double centre = 0.5 * (lo + hi);
  lo = centre - 0.5 * span;
  hi = centre + 0.5 * span;
}

PathPlot fitted_path_plot(Extent e) {
  if (e.empty()) e = {-1.0, 1.0, -1.0, 1.0};
  const double margin_m = std::max(kMinMarginM, kMarginFraction * std::max(e.x_max - e.x_min, e.y_max - e.y_min));
  e.x_min -= margin_m;
  e.x_max += margin_m;
  e.y_min -= margin_m;
  e.y_max += margin_m;
  const double scale_px_per_m =
      std::min(kMaxInnerWidthPx / (e.x_max - e.x_min), kMaxInnerHeightPx / (e.y_max - e.y_min));
  if ((e.x_max - e.x_min) * scale_px_per_m < kMinInnerWidthPx)
    widen(e.x_min, e.x_max, kMinInnerWidthPx / scale_px_per_m);
  if ((e.y_max - e.y_min) * scale_px_per_m < kMinInnerHeightPx)
    widen(e.y_min, e.y_max, kMinInnerHeightPx / scale_px_per_m);
  e.x_max += kLegendWidthPx / scale_px_per_m;
  const int width_px = static_cast<int>(std::lround((e.x_max - e.x_min) * scale_px_per_m)) + 2 * kPathPlotMarginPx;
  return PathPlot(e.x_min, e.x_max, e.y_min, e.y_max, width_px);
}

// The view follows the ground truth (both true paths, the ideal path); estimates widen it by at most
// kEstimateReach_m, so a diverged estimate cannot shrink everything else to a dot.
Extent extent_of(const MissionRecord& record) {
  Extent truth;
  for (const MissionSample& m : record.samples) {
    truth.add(m.robot_true.x_m, m.robot_true.y_m);
    truth.add(m.humanoid_true.x_m, m.humanoid_true.y_m);
  }
  for (const coopnav::Pose2D& p : record.ideal_path) truth.add(p.x_m, p.y_m);
  Extent e = truth;
  const auto add_estimate = [&](double x, double y) {
    if (truth.empty()) {
      e.add(std::clamp(x, -kEstimateReach_m, kEstimateReach_m), std::clamp(y, -kEstimateReach_m, kEstimateReach_m));
      return;
    }
    e.add(std::clamp(x, truth.x_min - kEstimateReach_m, truth.x_max + kEstimateReach_m),
          std::clamp(y, truth.y_min - kEstimateReach_m, truth.y_max + kEstimateReach_m));
  };
  for (const MissionSample& m : record.samples) {
    add_estimate(m.robot_estimate.x_m, m.robot_estimate.y_m);
    if (m.humanoid_estimate_valid) add_estimate(m.humanoid_estimate.x_m, m.humanoid_estimate.y_m);
  }
  return e;
}

// One path per run of usable samples (valid and finite); coordinates bounded so that PathPlot's pixel
// arithmetic stays within int (drawing clips what lies outside the view).
void add_pose_path(PathPlot& plot, const std::vector<MissionSample>& samples, coopnav::Pose2D MissionSample::*pose,
                   bool only_valid_humanoid_estimates, const cv::Scalar& bgr, int thickness_px,
                   const std::string& label) {
  std::vector<PlotPoint> run;
  run.reserve(samples.size());
  for (const MissionSample& m : samples) {
    const coopnav::Pose2D& p = m.*pose;
    const bool usable =
        (!only_valid_humanoid_estimates || m.humanoid_estimate_valid) && std::isfinite(p.x_m) && std::isfinite(p.y_m);
    if (usable) {
      run.push_back({std::clamp(p.x_m, -kDrawBound_m, kDrawBound_m), std::clamp(p.y_m, -kDrawBound_m, kDrawBound_m)});
      continue;
    }
    if (!run.empty()) plot.add_path(run, bgr, thickness_px, label);
    run.clear();
  }
  if (!run.empty()) plot.add_path(run, bgr, thickness_px, label);
}

std::vector<PlotPoint> ideal_path_points(const MissionRecord& record) {
  std::vector<PlotPoint> out;
  for (const coopnav::Pose2D& p : record.ideal_path)
    if (std::isfinite(p.x_m) && std::isfinite(p.y_m)) out.push_back({p.x_m, p.y_m});
  return out;
}

bool finite_line(double rho_m, double alpha_rad) { return std::isfinite(rho_m) && std::isfinite(alpha_rad); }

double wrap_deg(double deg) { return rad_to_deg(wrap_angle(deg_to_rad(deg))); }

}  // namespace

void write_top_view_png(const MissionRecord& record, const std::string& path) {
  PathPlot plot = fitted_path_plot(extent_of(record));
  plot.set_title("top view: " + record.summary.scenario + ", seed " + std::to_string(record.summary.seed) +
                 (record.summary.mission_completed ? " (completed)" : " (not completed)"));
  for (const LineComparison& line : record.lines)
    if (finite_line(line.true_rho_m, line.true_alpha_rad))
      plot.add_line(line.true_rho_m, line.true_alpha_rad, colours::kFloorLine, 1, "floor lines");
  if (record.ideal_path.size() >= 2) plot.add_path(ideal_path_points(record), colours::kIdealPath, 1, "ideal path");
  add_pose_path(plot, record.samples, &MissionSample::robot_true, false, colours::kRobotTrue, 3, "robot true");
  add_pose_path(plot, record.samples, &MissionSample::robot_estimate, false, colours::kRobotEstimate, 1,
                "robot estimate");
  add_pose_path(plot, record.samples, &MissionSample::humanoid_true, false, colours::kHumanoidTrue, 3, "humanoid true");
  add_pose_path(plot, record.samples, &MissionSample::humanoid_estimate, true, colours::kHumanoidEstimate, 1,
                "humanoid estimate");
  plot.save_png(path);
}

void write_xy_theta_png(const std::vector<MissionSample>& samples, TrackedRobot robot, const std::string& path) {
  const bool wheeled = robot == TrackedRobot::kWheeled;
  const auto true_pose = wheeled ? &MissionSample::robot_true : &MissionSample::humanoid_true;
  const auto estimate_pose = wheeled ? &MissionSample::robot_estimate : &MissionSample::humanoid_estimate;
  constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

  std::vector<double> t_s, true_x, true_y, true_yaw, est_x, est_y, est_yaw, true_wrapped, est_wrapped;
  for (std::vector<double>* v :
       {&t_s, &true_x, &true_y, &true_yaw, &est_x, &est_y, &est_yaw, &true_wrapped, &est_wrapped})
    v->reserve(samples.size());
  double unwrapped_deg = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const MissionSample& m = samples[i];
    const coopnav::Pose2D& truth = m.*true_pose;
    const coopnav::Pose2D& estimate = m.*estimate_pose;
    const double yaw_deg = rad_to_deg(truth.yaw_rad);
    // θ unwrapped along the true series; the estimate on the branch nearest the truth.
    unwrapped_deg = i == 0 ? wrap_deg(yaw_deg) : unwrapped_deg + wrap_deg(yaw_deg - unwrapped_deg);
    const bool valid = wheeled || m.humanoid_estimate_valid;
    t_s.push_back(m.t_s);
    true_x.push_back(truth.x_m);
    true_y.push_back(truth.y_m);
    true_yaw.push_back(unwrapped_deg);
    est_x.push_back(valid ? estimate.x_m : kNan);
    est_y.push_back(valid ? estimate.y_m : kNan);
    est_yaw.push_back(valid ? unwrapped_deg + wrap_deg(rad_to_deg(estimate.yaw_rad) - unwrapped_deg) : kNan);
    // Wrapped to (−180°, 180°]: a jump across ±180° is a gap, not a line across the panel.
    true_wrapped.push_back(wrap_deg(yaw_deg));
    est_wrapped.push_back(valid ? wrap_deg(rad_to_deg(estimate.yaw_rad)) : kNan);
    if (i > 0 && std::abs(true_wrapped[i] - true_wrapped[i - 1]) > 180.0) true_wrapped[i - 1] = kNan;
    if (i > 0 && std::abs(est_wrapped[i] - est_wrapped[i - 1]) > 180.0) est_wrapped[i - 1] = kNan;
  }

  const std::string name = wheeled ? "robot" : "humanoid";
  const cv::Scalar true_bgr = wheeled ? colours::kRobotTrue : colours::kHumanoidTrue;
  const cv::Scalar est_bgr = wheeled ? colours::kRobotEstimate : colours::kHumanoidEstimate;
  const std::string est_label = wheeled ? "robot estimate" : "humanoid (marker)";
  TimePlot x_panel("x (m)", kPanelWidthPx, kPanelHeightPx), y_panel("y (m)", kPanelWidthPx, kPanelHeightPx),
      yaw_panel("theta unwrapped (deg)", kPanelWidthPx, kPanelHeightPx),
      wrapped_panel("theta (deg, -180..180]", kPanelWidthPx, kPanelHeightPx);
  x_panel.set_title((wheeled ? "wheeled robot" : "humanoid") +
                    std::string(": x, y, theta over time, true vs estimated"));
  const bool timed = samples.size() >= 2 && samples.back().t_s > samples.front().t_s;
  for (TimePlot* panel : {&x_panel, &y_panel, &yaw_panel, &wrapped_panel})
    if (timed) panel->set_time_range(samples.front().t_s, samples.back().t_s);
  x_panel.add_series(name + " true", t_s, std::move(true_x), true_bgr, 2);
  x_panel.add_series(est_label, t_s, std::move(est_x), est_bgr, 1);
  y_panel.add_series(name + " true", t_s, std::move(true_y), true_bgr, 2);
  y_panel.add_series(est_label, t_s, std::move(est_y), est_bgr, 1);
  yaw_panel.add_series(name + " true", t_s, std::move(true_yaw), true_bgr, 2);
  yaw_panel.add_series(est_label, t_s, std::move(est_yaw), est_bgr, 1);
  wrapped_panel.add_series(name + " true", t_s, std::move(true_wrapped), true_bgr, 2);
  wrapped_panel.add_series(est_label, std::move(t_s), std::move(est_wrapped), est_bgr, 1);
  write_png(path, stack_panels({x_panel.render(), y_panel.render(), yaw_panel.render(), wrapped_panel.render()}));
}

void write_slam_map_png(const MissionRecord& record, const std::string& path) {
  PathPlot plot = fitted_path_plot(extent_of(record));
  std::size_t found = 0;
  for (const LineComparison& line : record.lines) found += line.found ? 1U : 0U;
  plot.set_title(cv::format("SLAM map: %zu/%zu lines, max err %.3f m, %.2f deg", found, record.lines.size(),
                            record.summary.max_rho_error_m, record.summary.max_alpha_error_deg));
  for (const LineComparison& line : record.lines)
    if (finite_line(line.true_rho_m, line.true_alpha_rad))
      plot.add_line(line.true_rho_m, line.true_alpha_rad, colours::kTrueLine, 3, "true lines");
  for (const LineComparison& line : record.lines)
    if (line.found && finite_line(line.estimate_rho_m, line.estimate_alpha_rad))
      plot.add_line(line.estimate_rho_m, line.estimate_alpha_rad, colours::kLandmark, 1, "SLAM landmarks");
  add_pose_path(plot, record.samples, &MissionSample::robot_estimate, false, colours::kRobotEstimate, 1,
                "robot estimate");
  plot.save_png(path);
}

}  // namespace coopnav::telemetry
