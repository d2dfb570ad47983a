#include "coopnav/sim/slam_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/slam_experiment.hpp"

namespace coopnav::sim {

const char* to_string(SweepPath p) noexcept {
  switch (p) {
    case SweepPath::kOutAndBack: return "out-back";
    case SweepPath::kSquareTurns: return "square";
    case SweepPath::kSCurve: return "s-curve";
  }
  return "";
}

std::vector<SweepPoint> default_sweep_points() {
  using P = SweepPath;
  // rotation, spacing, w, h, pitch, height, e_R, e_L, e_b, path
  return {
      {0.0, 0.30, 160, 120, 75.0, 0.30, 0.0015, -0.0010, 0.020, P::kOutAndBack},
      {45.0, 1.00, 320, 240, 60.0, 0.40, -0.0100, 0.0100, -0.020, P::kOutAndBack},
      {23.0, 0.60, 640, 480, 85.0, 0.25, 0.0050, 0.0000, 0.010, P::kOutAndBack},
      {10.0, 0.45, 320, 240, 70.0, 0.35, 0.0100, -0.0050, 0.020, P::kSquareTurns},
      {37.0, 0.80, 160, 120, 65.0, 0.28, -0.0050, -0.0100, -0.010, P::kSquareTurns},
      {30.0, 0.60, 640, 480, 80.0, 0.38, 0.0000, 0.0100, 0.015, P::kSquareTurns},
      {5.0, 0.90, 320, 240, 85.0, 0.40, 0.0080, 0.0080, -0.020, P::kSCurve},
      {45.0, 0.35, 640, 480, 72.0, 0.32, -0.0100, 0.0000, 0.020, P::kSCurve},
      {17.0, 0.50, 160, 120, 60.0, 0.25, 0.0030, -0.0030, -0.005, P::kSCurve},
      {30.0, 0.60, 320, 240, 70.0, 0.35, 0.0015, -0.0010, 0.020, P::kOutAndBack},
      {41.0, 0.75, 480, 360, 78.0, 0.30, -0.0070, 0.0040, 0.012, P::kSquareTurns},
      {0.0, 1.00, 640, 480, 62.0, 0.36, 0.0100, 0.0100, 0.020, P::kSCurve},
  };
}

namespace {

std::vector<PathSegment> sweep_path(SweepPath p) {
  using K = PathSegment::Kind;
  const auto fwd = [](double m) { return PathSegment{K::kForward, m, 0.0, 0.0}; };
  const auto rot = [](double deg) { return PathSegment{K::kRotate, 0.0, deg_to_rad(deg), 0.0}; };
  const auto arc = [](double r, double deg) { return PathSegment{K::kArc, 0.0, deg_to_rad(deg), r}; };
  switch (p) {
    case SweepPath::kOutAndBack: return {fwd(2.4), rot(180.0), fwd(2.4)};
    case SweepPath::kSquareTurns:
      return {fwd(1.2), rot(90.0), fwd(1.2), rot(90.0), fwd(1.2), rot(90.0), fwd(1.2), rot(90.0)};
    case SweepPath::kSCurve: return {fwd(0.3), arc(0.3, 90.0), arc(0.3, -90.0), fwd(0.5), arc(0.4, 180.0), fwd(1.2)};
  }
  return {};
}

}  // namespace

Scenario sweep_scenario(const SweepPoint& p) {
  Scenario s;
  s.source = "sweep";
  s.seed = 1;
  s.robot.start = {0.0, 0.0, 0.0};
  s.robot.step_m = 0.03;
  s.robot.step_rad = deg_to_rad(6.0);
  s.robot.path = sweep_path(p.path);
  // A grid over [-3, 3] m around the start, its lines a third of a tile off the start.
  FloorGrid g;
  g.spacing_x_m = g.spacing_y_m = p.spacing_m;
  g.count_x = g.count_y = static_cast<int>(std::ceil(6.0 / p.spacing_m)) + 1;
  g.rotation_rad = deg_to_rad(p.grid_rotation_deg);
  const double half = 0.5 * (g.count_x - 1) * p.spacing_m + p.spacing_m / 3.0;  // grid frame offset
  const double c = std::cos(g.rotation_rad), sn = std::sin(g.rotation_rad);
  g.origin_x_m = -half * c + half * sn;  // origin = R(θ) (-half, -half)
  g.origin_y_m = -half * sn - half * c;
  s.floor.lines = grid_lines(g);
  s.floor.appearance.line_width_m = 0.01;
  s.floor.appearance.tile_bgr = cv::Vec3f::all(0.80f);
  s.floor.appearance.line_bgr = cv::Vec3f::all(0.25f);
  CameraFloorSpec& cam = s.camera_floor;
  cam.width_px = p.width_px;
  cam.height_px = p.height_px;
  cam.hfov_rad = deg_to_rad(60.0);
  cam.mount = {0.10, 0.0, p.height_m, deg_to_rad(p.pitch_deg)};
  cam.noise_sigma_gray = 6.0;
  cam.supersample = 2;
  cam.threshold = 110;
  OdometrySpec& o = s.odometry;
  o.wheel_radius_m = 0.030;
  o.baseline_m = 0.250;
  o.ticks_per_rev = 2048;
  o.wheel_radius_right_error = p.radius_right_error;
  o.wheel_radius_left_error = p.radius_left_error;
  o.baseline_error = p.baseline_error;
  o.slip_sigma = 0.005;
  o.noise_gain = 0.005;
  FilterSpec& f = s.filter;
  f.sigma_image_px = 0.5;
  f.sigma_rho_m = 0.002;
  f.sigma_alpha_rad = deg_to_rad(0.2);
  f.initial_sigma_xy_m = 1e-4;
  f.initial_sigma_yaw_rad = deg_to_rad(0.01);
  f.calibration_sigma_radius = 0.005;
  f.calibration_sigma_baseline = 0.01;
  return s;
}

SweepRow run_sweep_point(const SweepPoint& p, int runs, std::uint32_t first_seed, const FilterSpec* filter) {
  SweepRow row;
  row.point = p;
  row.runs = std::max(1, runs);
  row.nees_band_95 = estimation::nees_band_95(3, row.runs);
  Scenario sc = sweep_scenario(p);
  if (filter != nullptr) {
    sc.filter.rotation_noise_fraction = filter->rotation_noise_fraction;
    sc.filter.unique_candidate_gate = filter->unique_candidate_gate;
    sc.filter.init_max_sigma_rho_m = filter->init_max_sigma_rho_m;
    sc.filter.init_max_sigma_alpha_rad = filter->init_max_sigma_alpha_rad;
  }
  row.lines_total = static_cast<int>(sc.floor.lines.size());
  SlamExperiment e(sc, FloorImageMode::kFloorTexture);
  double nees_sum = 0.0, nis_sum = 0.0;
  int found_any = 0;
  for (int k = 0; k < row.runs; ++k) {
    const ExperimentResult r = e.run(first_seed + static_cast<std::uint32_t>(k));
    if (std::isfinite(r.max_rho_error_m)) {
      ++found_any;
      row.worst_rho_error_m = std::max(row.worst_rho_error_m, r.max_rho_error_m);
      row.worst_alpha_error_deg = std::max(row.worst_alpha_error_deg, rad_to_deg(r.max_alpha_error_rad));
    }
    nees_sum += r.nees_mean;
    nis_sum += r.counters.nis_sum;
    row.lines_unobserved_max = std::max(row.lines_unobserved_max, r.lines_unobserved);
    row.lines_missed_max = std::max(row.lines_missed_max, r.lines_missed);
    row.spurious_total += r.spurious_landmarks;
    row.updates += r.counters.updates;
    row.new_landmarks += r.counters.landmarks_added;
    row.ambiguous += r.counters.ambiguous_rejected;
    row.rejected += r.counters.landmarks_rejected + r.counters.duplicates_rejected + r.counters.invalid_measurements +
                    r.counters.unconstrained_rejected;
  }
  if (found_any == 0) row.worst_rho_error_m = row.worst_alpha_error_deg = std::numeric_limits<double>::quiet_NaN();
  row.nees_mean = nees_sum / row.runs;
  row.nis_mean =
      row.updates > 0 ? nis_sum / static_cast<double>(row.updates) : std::numeric_limits<double>::quiet_NaN();
  return row;
}

}  // namespace coopnav::sim
