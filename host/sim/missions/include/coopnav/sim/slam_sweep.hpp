// coopnav/sim/slam_sweep.hpp — the SLAM consistency and accuracy sweep
// (`coopnav slam --sweep`, docs/slam.md "Sweep"): generated floors and
// cameras beyond the thesis geometry, each run over several seeds through the
// same SlamExperiment as `coopnav slam`.
//
// A point: a square tile grid rotated 0–45° from the world axes, spacing
// 0.3–1.0 m, a floor camera of 160×120 to 640×480 (60° horizontal field of
// view) pitched 60–85° at 0.25–0.40 m, odometry radius errors up to ±1 % and a
// baseline error up to ±2 %, slip 0.5 %, and one of three paths (out and back
// with a 180° turn in place; a square with four 90° turns in place; an S of
// 0.3 m radius arcs, then a 180° arc and a straight). The filter's
// calibration prior is σ 0.5 % (radii) / 1 % (baseline), so the largest
// errors are 2 σ.
//
// Not real-time code: builds scenarios and runs whole experiments (allocates).
// Cost: O(points · seeds · iterations · frame); the default design (12 points,
// 3 seeds) takes about a minute on one core in the release build (docs/slam.md).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "coopnav/estimation/consistency.hpp"
#include "coopnav/sim/scenario.hpp"

namespace coopnav::sim {

enum class SweepPath { kOutAndBack, kSquareTurns, kSCurve };

struct SweepPoint {
  double grid_rotation_deg = 0.0;
  double spacing_m = 0.5;
  int width_px = 320, height_px = 240;
  double pitch_deg = 75.0;
  double height_m = 0.30;
  double radius_right_error = 0.0, radius_left_error = 0.0, baseline_error = 0.0;
  SweepPath path = SweepPath::kOutAndBack;
};

const char* to_string(SweepPath p) noexcept;

// The default design: 12 points covering the ranges above (each range's ends
// appear at least once; every path with several cameras).
std::vector<SweepPoint> default_sweep_points();

// The scenario of a point: the grid covers the path's neighbourhood, the
// robot starts off the grid lines.
Scenario sweep_scenario(const SweepPoint& p);

struct SweepRow {
  SweepPoint point;
  int runs = 0;
  double worst_rho_error_m = 0.0;  // over the runs and the lines found (NaN when none was)
  double worst_alpha_error_deg = 0.0;
  double nees_mean = 0.0;             // mean over runs and steps (3 dof)
  estimation::Chi2Band nees_band_95;  // nees_band_95(3, runs)
  double nis_mean = 0.0;              // mean over all updates (2 dof, gated: 1.91 when consistent)
  int lines_total = 0;                // true lines of the floor
  int lines_unobserved_max = 0;       // per run, the largest count
  int lines_missed_max = 0;
  int spurious_total = 0;                                                     // summed over runs
  std::uint64_t updates = 0, new_landmarks = 0, ambiguous = 0, rejected = 0;  // summed over runs
};

// Runs one point over seeds first_seed .. first_seed + runs - 1 (texture
// camera); `filter` carries the options of `coopnav slam` (turn noise, init σ).
SweepRow run_sweep_point(const SweepPoint& p, int runs, std::uint32_t first_seed = 1,
                         const FilterSpec* filter = nullptr);

}  // namespace coopnav::sim
