// coopnav slam SCENARIO --out DIR [--seed N] [--camera raycast|texture]
// coopnav slam --sweep [--seeds N]
// The thesis's SLAM experiment (§3.5) in simulation; prints Table 3.2 side by
// side and writes DIR/summary.json, DIR/trajectory.csv and two PNG plots.
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "command.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/sim/scenario.hpp"
#include "coopnav/sim/slam_experiment.hpp"
#include "coopnav/sim/slam_sweep.hpp"
#include "coopnav/telemetry/csv_writer.hpp"
#include "coopnav/telemetry/json_writer.hpp"
#include "coopnav/telemetry/path_plot.hpp"
#include "coopnav/telemetry/slam_map_figures.hpp"
#include "operator_stop.hpp"
#include "resources.hpp"

namespace {

using coopnav::Pose2D;
using coopnav::rad_to_deg;
namespace fs = std::filesystem;

constexpr const char* kUsage =
    "usage: coopnav slam SCENARIO --out DIR [--seed N] [--camera raycast|texture]\n"
    "       coopnav slam --sweep [--seeds N] [--turn-noise F] [--init-sigma M,DEG]\n"
    "                    [--unique-gate D2]\n"
    "       coopnav slam --sweep-point K --out DIR [--seed N] [--camera raycast|texture]\n"
    "\n"
    "Runs the EKF-SLAM experiment of the thesis (§3.5) on a simulated floor: the robot\n"
    "follows the scenario's path, the filter (starting at 0,0,0) uses encoder odometry and\n"
    "floor lines found by threshold + Hough in the floor camera's images.\n"
    "\n"
    "  SCENARIO         a scenario file, or the name of a bundled one (tools/scenarios/NAME.yaml),\n"
    "                   e.g. thesis-3.5\n"
    "  --out DIR        output folder (created): summary.json, trajectory.csv,\n"
    "                   path_world.png (Fig. 3.7 style), map_filter_frame.png (Fig. 3.8 style)\n"
    "  --seed N         seed of slip and pixel noise (default: the scenario's seed)\n"
    "  --camera MODE    raycast: the scene renderer (default; slow in debug builds),\n"
    "                   texture: pre-sampled floor warped by the camera's homography (fast)\n"
    "\n"
    "  --sweep          instead of one scenario: the consistency and accuracy sweep over\n"
    "                   generated floors (grid rotation, tile size, camera size, pitch and\n"
    "                   height, odometry errors, three paths; docs/slam.md); prints its table\n"
    "  --seeds N        runs per sweep point, seeds 1..N (default 3)\n"
    "  --sweep-point K  instead of SCENARIO: the sweep's point K (1..12, the table's '#')\n"
    "  --turn-noise F   extra heading noise, sigma = F x |turn| per step (default 0: off)\n"
    "  --unique-gate D2 fuse a line outside the gate when its window holds one landmark and\n"
    "                   d2 <= D2 (default 30; 9.21 = the gate: off)\n"
    "  --init-sigma M,DEG  a line becomes a landmark only when its new covariance is within\n"
    "                   M metres / DEG degrees (default: no limit)\n"
    "\n"
    "Prints Table 3.2 (real; filter frame; corrected with the true start pose; error).\n"
    "Ctrl-C (or SIGTERM) ends the run after the iteration in progress; the outputs of what ran\n"
    "are written (summary.json: stopped_by_operator, iterations) and the exit status is 1; a\n"
    "second Ctrl-C ends at once.\n";

std::string resolve_scenario(const std::string& arg) {
  return coopnav::app::resolve_bundled(arg, "tools/scenarios", "scenario");
}

std::uint32_t parse_seed(const std::string& s) { return coopnav::app::parse_u32(s, "--seed"); }

void print_table(const coopnav::sim::ExperimentResult& r) {
  std::printf("\nTable 3.2 (thesis layout): landmarks after %zu iterations\n", r.steps.size());
  std::printf("  %-15s | %-17s | %-17s | %-15s\n", "Real", "Filter frame", "Corrected", "Error");
  std::printf("  %7s %7s | %8s %8s | %8s %8s | %7s %7s\n", "rho m", "alpha", "rho m", "alpha", "rho m", "alpha",
              "rho m", "alpha");
  for (const auto& l : r.landmarks) {
    if (!l.found && !l.in_view && r.landmarks.size() > 12)
      continue;  // a large floor: the lines never seen are counted below
    if (!l.found) {
      std::printf("  %7.2f %7.1f | %17s | %17s | %15s\n", l.truth_world.rho_m, rad_to_deg(l.truth_world.alpha_rad),
                  l.in_view ? "not found" : "never in view", "-", "-");
      continue;
    }
    std::printf("  %7.2f %7.1f | %8.3f %8.2f | %8.3f %8.2f | %7.4f %7.2f\n", l.truth_world.rho_m,
                rad_to_deg(l.truth_world.alpha_rad), l.estimate_filter.rho_m, rad_to_deg(l.estimate_filter.alpha_rad),
                l.estimate_world.rho_m, rad_to_deg(l.estimate_world.alpha_rad), l.rho_error_m,
                rad_to_deg(l.alpha_error_rad));
  }
  // Over the lines that were found: an unobserved line has no error (it is counted instead).
  double max_rho_m = 0.0, max_alpha_rad = 0.0;
  int found = 0;
  for (const auto& l : r.landmarks) {
    if (!l.found) continue;
    ++found;
    max_rho_m = std::max(max_rho_m, l.rho_error_m);
    max_alpha_rad = std::max(max_alpha_rad, l.alpha_error_rad);
  }
  const int not_found = static_cast<int>(r.landmarks.size()) - found;
  if (found == 0) {
    std::printf("\n  max error: none of the %d lines was found\n", not_found);
  } else {
    std::printf(
        "\n  max error over the %d lines found: %.4f m, %.2f deg   (thesis: 0.05 m, 3 deg; goal: 0.02 m, 1.0 deg)\n",
        found, max_rho_m, rad_to_deg(max_alpha_rad));
    if (not_found > 0) std::printf("  lines not found: %d\n", not_found);
  }
  for (const auto& l : r.spurious_world) {
    std::printf("  spurious landmark (world): rho %.3f m, alpha %.2f deg\n", l.rho_m, rad_to_deg(l.alpha_rad));
  }
  std::printf("  robot position RMSE: SLAM %.4f m, odometry only %.4f m (ratio %.2f; goal <= 0.5)\n",
              r.robot_position_rmse_m, r.odometry_only_position_rmse_m,
              r.robot_position_rmse_m / std::max(1e-12, r.odometry_only_position_rmse_m));
  std::printf("  robot pose NEES mean: %.2f (3 dof; 95 %% band of one run %.2f-%.2f)\n", r.nees_mean,
              r.nees_band_95.low, r.nees_band_95.high);
  std::printf("  lines: %zu true, %d never in view, %d in view but not mapped\n", r.landmarks.size(),
              r.lines_unobserved, r.lines_missed);
  const auto& c = r.counters;
  std::printf(
      "  landmarks: %d in the map, %d spurious; association: %llu updates (%llu unique), %llu new, %llu ambiguous, "
      "%llu "
      "rejected (%llu state full, %llu duplicate, %llu invalid, %llu unconstrained)\n",
      r.steps.empty() ? 0 : r.steps.back().landmarks, r.spurious_landmarks, static_cast<unsigned long long>(c.updates),
      static_cast<unsigned long long>(c.unique_updates), static_cast<unsigned long long>(c.landmarks_added),
      static_cast<unsigned long long>(c.ambiguous_rejected),
      static_cast<unsigned long long>(c.landmarks_rejected + c.duplicates_rejected + c.invalid_measurements +
                                      c.unconstrained_rejected),
      static_cast<unsigned long long>(c.landmarks_rejected), static_cast<unsigned long long>(c.duplicates_rejected),
      static_cast<unsigned long long>(c.invalid_measurements),
      static_cast<unsigned long long>(c.unconstrained_rejected));
}

void write_summary(const fs::path& dir, const coopnav::sim::ExperimentResult& r) {
  coopnav::telemetry::JsonWriter j;
  j.begin_object().key("landmarks").begin_array();
  for (const auto& l : r.landmarks) {
    j.begin_object();
    j.key("true_rho_m").value(l.truth_world.rho_m);
    j.key("true_alpha_deg").value(rad_to_deg(l.truth_world.alpha_rad));
    if (l.found) {
      j.key("est_rho_m").value(l.estimate_world.rho_m);
      j.key("est_alpha_deg").value(rad_to_deg(l.estimate_world.alpha_rad));
    } else {
      j.key("est_rho_m").null();
      j.key("est_alpha_deg").null();
    }
    j.end_object();
  }
  j.end_array();
  j.key("robot_position_rmse_m").value(r.robot_position_rmse_m);
  j.key("odometry_only_position_rmse_m").value(r.odometry_only_position_rmse_m);
  coopnav::telemetry::write_slam_map_keys(j, coopnav::sim::map_figures(r));
  j.key("iterations").value(static_cast<long long>(r.steps.size()));
  j.key("iterations_planned").value(static_cast<long long>(r.iterations_planned));
  j.key("stopped_by_operator").value(r.stopped_early);
  j.end_object();
  coopnav::telemetry::write_text_file((dir / "summary.json").string(), j.str() + "\n");
}

void write_trajectory(const fs::path& dir, const coopnav::sim::ExperimentResult& r, const Pose2D& start) {
  coopnav::telemetry::CsvWriter csv({"iteration", "true_x_m", "true_y_m", "true_yaw_deg", "est_x_m", "est_y_m",
                                     "est_yaw_deg", "odo_x_m", "odo_y_m", "odo_yaw_deg", "filter_est_x_m",
                                     "filter_est_y_m", "filter_est_yaw_deg", "sigma_x_m", "sigma_y_m", "sigma_yaw_deg",
                                     "nees", "lines_detected", "landmarks"});
  for (const auto& s : r.steps) {
    const Pose2D est = coopnav::compose(start, s.estimate);  // corrected into the world
    const Pose2D odo = coopnav::compose(start, s.odometry_only);
    csv.row({static_cast<double>(s.iteration), s.truth_world.x_m, s.truth_world.y_m, rad_to_deg(s.truth_world.yaw_rad),
             est.x_m, est.y_m, rad_to_deg(est.yaw_rad), odo.x_m, odo.y_m, rad_to_deg(odo.yaw_rad), s.estimate.x_m,
             s.estimate.y_m, rad_to_deg(s.estimate.yaw_rad), std::sqrt(s.covariance(0, 0)),
             std::sqrt(s.covariance(1, 1)), rad_to_deg(std::sqrt(s.covariance(2, 2))), s.nees,
             static_cast<double>(s.lines_detected), static_cast<double>(s.landmarks)});
  }
  coopnav::telemetry::write_text_file((dir / "trajectory.csv").string(), csv.str());
}

void write_plots(const fs::path& dir, const coopnav::sim::ExperimentResult& r, const coopnav::sim::Scenario& sc) {
  using coopnav::telemetry::PathPlot;
  using coopnav::telemetry::PlotPoint;
  const Pose2D start = sc.robot.start;
  std::vector<PlotPoint> truth, est, odo, est_filter;
  for (const auto& s : r.steps) {
    truth.push_back({s.truth_world.x_m, s.truth_world.y_m});
    const Pose2D e = coopnav::compose(start, s.estimate);
    const Pose2D o = coopnav::compose(start, s.odometry_only);
    est.push_back({e.x_m, e.y_m});
    odo.push_back({o.x_m, o.y_m});
    est_filter.push_back({s.estimate.x_m, s.estimate.y_m});
  }
  // Fig. 3.7: world frame, true lines and paths.
  double x0 = 0.0, x1 = 0.0, y0 = 0.0, y1 = 0.0;
  for (const auto& p : truth) {
    x0 = std::min(x0, p.x_m);
    x1 = std::max(x1, p.x_m);
    y0 = std::min(y0, p.y_m);
    y1 = std::max(y1, p.y_m);
  }
  PathPlot world(x0 - 0.5, x1 + 0.5, y0 - 0.5, y1 + 0.5);
  world.set_title("world frame: true vs estimated (corrected with the true start)");
  for (const auto& l : sc.floor.lines) world.add_line(l.rho_m, l.alpha_rad, cv::Scalar(160, 160, 160), 3, "true lines");
  for (const auto& l : r.landmarks)
    if (l.found)
      world.add_line(l.estimate_world.rho_m, l.estimate_world.alpha_rad, cv::Scalar(0, 120, 255), 1, "estimated lines");
  world.add_path(truth, cv::Scalar(0, 0, 0), 2, "true path");
  world.add_path(odo, cv::Scalar(200, 0, 200), 1, "odometry only");
  world.add_path(est, cv::Scalar(0, 160, 0), 2, "EKF-SLAM");
  world.save_png((dir / "path_world.png").string());
  // Fig. 3.8: the filter's own frame (start = origin).
  double fx0 = 0.0, fx1 = 0.0, fy0 = 0.0, fy1 = 0.0;
  for (const auto& p : est_filter) {
    fx0 = std::min(fx0, p.x_m);
    fx1 = std::max(fx1, p.x_m);
    fy0 = std::min(fy0, p.y_m);
    fy1 = std::max(fy1, p.y_m);
  }
  PathPlot filter(fx0 - 0.7, fx1 + 0.7, fy0 - 0.7, fy1 + 0.7);
  filter.set_title("filter frame (start at 0, 0, 0): EKF-SLAM map");
  for (const auto& l : r.landmarks)
    if (l.found)
      filter.add_line(l.estimate_filter.rho_m, l.estimate_filter.alpha_rad, cv::Scalar(0, 120, 255), 2,
                      "estimated lines");
  filter.add_path(est_filter, cv::Scalar(0, 160, 0), 2, "EKF-SLAM path");
  filter.save_png((dir / "map_filter_frame.png").string());
}

double parse_number(const std::string& s, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != s.size() || !std::isfinite(v) || v < 0.0)
    throw std::runtime_error(std::string(what) + ": expected a number >= 0, got '" + s + "'");
  return v;
}

// --turn-noise F (fraction of each turn, σ) and --init-sigma M,DEG.
void parse_filter_option(std::string_view a, const std::string& v, coopnav::sim::FilterSpec& f) {
  if (a == "--turn-noise") {
    f.rotation_noise_fraction = parse_number(v, "--turn-noise");
    return;
  }
  if (a == "--unique-gate") {
    f.unique_candidate_gate = parse_number(v, "--unique-gate");
    return;
  }
  const std::size_t comma = v.find(',');
  if (comma == std::string::npos) throw std::runtime_error("--init-sigma: expected M,DEG (e.g. 0.01,1)");
  f.init_max_sigma_rho_m = parse_number(v.substr(0, comma), "--init-sigma");
  f.init_max_sigma_alpha_rad = coopnav::deg_to_rad(parse_number(v.substr(comma + 1), "--init-sigma"));
}

std::string ok_or_fail(bool ok) { return ok ? "" : " !"; }

int sweep_main(int seeds, const coopnav::sim::FilterSpec& options) {
  const std::vector<coopnav::sim::SweepPoint> points = coopnav::sim::default_sweep_points();
  std::vector<coopnav::sim::SweepRow> rows;
  const std::atomic<bool>& stop = coopnav::app::install_operator_stop();
  for (std::size_t i = 0; i < points.size() && !stop.load(); ++i) {
    const auto& p = points[i];
    std::fprintf(stderr, "sweep: point %zu / %zu (%s, %.0f deg, %.2f m, %dx%d, pitch %.0f, h %.2f), %d seeds\n", i + 1,
                 points.size(), to_string(p.path), p.grid_rotation_deg, p.spacing_m, p.width_px, p.height_px,
                 p.pitch_deg, p.height_m, seeds);
    rows.push_back(coopnav::sim::run_sweep_point(p, seeds, 1, &options));
  }
  std::printf(
      "\nSLAM sweep: %d seeds per point; goal: worst rho <= 0.02 m, alpha <= 1.0 deg, 0 spurious,\n"
      "NEES mean inside chi2_{3R}(0.025, 0.975) / R (R = runs); '!' marks a miss\n\n",
      seeds);
  std::printf(
      "| # | path | grid deg | tile m | camera | pitch deg | height m | e_R %% | e_L %% | e_b %% | worst rho m | "
      "worst alpha deg | NEES | NEES band | NIS | lines | unobs. | missed | spurious | updates | new | "
      "ambiguous | rejected |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  int misses = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const auto& p = r.point;
    const bool rho_ok = std::isfinite(r.worst_rho_error_m) && r.worst_rho_error_m <= 0.02;
    const bool alpha_ok = std::isfinite(r.worst_alpha_error_deg) && r.worst_alpha_error_deg <= 1.0;
    const bool nees_ok = r.nees_band_95.contains(r.nees_mean);
    misses += (rho_ok ? 0 : 1) + (alpha_ok ? 0 : 1) + (nees_ok ? 0 : 1) + (r.spurious_total == 0 ? 0 : 1);
    std::printf(
        "| %zu | %s | %.0f | %.2f | %dx%d | %.0f | %.2f | %+.2f | %+.2f | %+.1f | %.4f%s | %.2f%s | %.2f%s | "
        "%.2f-%.2f | %.2f | %d | %d | %d | %d%s | %llu | %llu | %llu | %llu |\n",
        i + 1, to_string(p.path), p.grid_rotation_deg, p.spacing_m, p.width_px, p.height_px, p.pitch_deg, p.height_m,
        100 * p.radius_right_error, 100 * p.radius_left_error, 100 * p.baseline_error, r.worst_rho_error_m,
        ok_or_fail(rho_ok).c_str(), r.worst_alpha_error_deg, ok_or_fail(alpha_ok).c_str(), r.nees_mean,
        ok_or_fail(nees_ok).c_str(), r.nees_band_95.low, r.nees_band_95.high, r.nis_mean, r.lines_total,
        r.lines_unobserved_max, r.lines_missed_max, r.spurious_total, ok_or_fail(r.spurious_total == 0).c_str(),
        static_cast<unsigned long long>(r.updates), static_cast<unsigned long long>(r.new_landmarks),
        static_cast<unsigned long long>(r.ambiguous), static_cast<unsigned long long>(r.rejected));
  }
  std::printf("\n%d goal misses over %zu points ('unobs.' and 'missed': the largest count of one run)\n", misses,
              rows.size());
  return rows.size() < points.size() ? coopnav::app::kExitFailed : coopnav::app::kExitDone;
}

int slam_main(int argc, char** argv) {
  std::string scenario_arg, out_dir, seed_arg, camera = "raycast", seeds_arg, sweep_point_arg;
  bool sweep = false;
  coopnav::sim::FilterSpec options;  // the filter options only
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--sweep") {
      sweep = true;
      continue;
    }
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (a == "--turn-noise" || a == "--init-sigma" || a == "--unique-gate") {
      if (i + 1 >= argc) throw std::runtime_error(std::string(a) + " needs a value (see 'coopnav slam --help')");
      parse_filter_option(a, argv[++i], options);
      continue;
    }
    if (a == "--out" || a == "--seed" || a == "--camera" || a == "--seeds" || a == "--sweep-point") {
      if (i + 1 >= argc) throw std::runtime_error(std::string(a) + " needs a value (see 'coopnav slam --help')");
      (a == "--out"           ? out_dir
       : a == "--seed"        ? seed_arg
       : a == "--seeds"       ? seeds_arg
       : a == "--sweep-point" ? sweep_point_arg
                              : camera) = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      throw std::runtime_error("unknown option '" + std::string(a) + "' (see 'coopnav slam --help')");
    } else if (scenario_arg.empty()) {
      scenario_arg = a;
    } else {
      throw std::runtime_error("more than one SCENARIO given (see 'coopnav slam --help')");
    }
  }
  if (sweep) {
    if (!scenario_arg.empty()) throw std::runtime_error("--sweep takes no SCENARIO (see 'coopnav slam --help')");
    const std::uint32_t n = seeds_arg.empty() ? 3u : coopnav::app::parse_u32(seeds_arg, "--seeds");
    if (n < 1 || n > 100) throw std::runtime_error("--seeds must be 1..100");
    return sweep_main(static_cast<int>(n), options);
  }
  if ((scenario_arg.empty() == sweep_point_arg.empty()) || out_dir.empty()) {
    std::fputs(kUsage, stderr);
    return 2;
  }
  if (camera != "raycast" && camera != "texture") throw std::runtime_error("--camera must be raycast or texture");
  coopnav::sim::Scenario sc;
  if (sweep_point_arg.empty()) {
    sc = coopnav::sim::load_scenario(resolve_scenario(scenario_arg));
  } else {
    const auto points = coopnav::sim::default_sweep_points();
    const std::uint32_t k = coopnav::app::parse_u32(sweep_point_arg, "--sweep-point");
    if (k < 1 || k > points.size())
      throw std::runtime_error("--sweep-point must be 1.." + std::to_string(points.size()));
    sc = coopnav::sim::sweep_scenario(points[k - 1]);
  }
  sc.filter.rotation_noise_fraction = options.rotation_noise_fraction;
  sc.filter.unique_candidate_gate = options.unique_candidate_gate;
  sc.filter.init_max_sigma_rho_m = options.init_max_sigma_rho_m;
  sc.filter.init_max_sigma_alpha_rad = options.init_max_sigma_alpha_rad;
  const std::uint32_t seed = seed_arg.empty() ? sc.seed : parse_seed(seed_arg);
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the output folder '" + out_dir + "': " + ec.message());

  // Ctrl-C: the run ends after the iteration in progress and what ran is written; a second one ends at once.
  const std::atomic<bool>& stop = coopnav::app::install_operator_stop();
  std::fprintf(stderr, "slam: %s, seed %u, camera %s\n", sc.source.c_str(), seed, camera.c_str());
  coopnav::sim::SlamExperiment experiment(
      sc, camera == "texture" ? coopnav::sim::FloorImageMode::kFloorTexture : coopnav::sim::FloorImageMode::kRayCast);
  const coopnav::sim::ExperimentResult r = experiment.run(
      seed,
      [](int done, int total) {
        if (done % 25 == 0 || done == total) std::fprintf(stderr, "slam: iteration %d / %d\n", done, total);
      },
      &stop);
  if (r.stopped_early) {
    std::fprintf(stderr, "slam: stopped by the operator after %zu of %d iterations; writing what ran\n", r.steps.size(),
                 r.iterations_planned);
  }
  print_table(r);
  write_summary(dir, r);
  write_trajectory(dir, r, sc.robot.start);
  write_plots(dir, r, sc);
  std::printf("\nwrote %s, %s, %s, %s\n", (dir / "summary.json").c_str(), (dir / "trajectory.csv").c_str(),
              (dir / "path_world.png").c_str(), (dir / "map_filter_frame.png").c_str());
  return r.stopped_early ? coopnav::app::kExitFailed : coopnav::app::kExitDone;
}

const coopnav::app::CommandRegistration reg{
    {"slam", "EKF-SLAM on floor lines: the thesis experiment (Table 3.2) in simulation", &slam_main}};

}  // namespace
