// coopnav/telemetry/slam_map_figures.hpp — the SLAM map's figures against the
// simulator's true floor lines, as both `coopnav slam` and `coopnav sim`
// write them into summary.json (docs/slam.md "Honest summaries", docs/telemetry.md):
//
//   max_rho_error_m, max_alpha_error_deg   over the true lines found in the map
//                                          (null when none was)
//   lines_total, lines_unobserved          lines never in the camera's view
//   lines_missed                           in view at some step, not in the map
//   spurious_landmarks                     landmarks 0.05 m / 3° from every true line
//   nees_mean, nees_band_95 [low, high]    time-averaged robot-pose NEES and its
//                                          χ² band (estimation/consistency.hpp);
//                                          null where no NEES was computed
//   association {updates, updates_unique, new, ambiguous, rejected, rejected_state_full,
//                rejected_duplicate, rejected_invalid, rejected_unconstrained}
//                                          EkfSlam's counters
//
// Plain data and a writer: not real-time code (the writer allocates).
#pragma once

#include <cstdint>
#include <limits>

#include "coopnav/telemetry/json_writer.hpp"

namespace coopnav::telemetry {

struct SlamMapFigures {
  double max_rho_error_m = std::numeric_limits<double>::quiet_NaN();
  double max_alpha_error_deg = std::numeric_limits<double>::quiet_NaN();
  int lines_total = 0;
  int lines_unobserved = 0;
  int lines_missed = 0;
  int landmarks = 0;
  int spurious_landmarks = 0;
  double nees_mean = std::numeric_limits<double>::quiet_NaN();
  double nees_band_low = std::numeric_limits<double>::quiet_NaN();
  double nees_band_high = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t updates = 0;
  std::uint64_t updates_unique = 0;  // of updates: one landmark in the window, the looser gate
  std::uint64_t new_landmarks = 0;
  std::uint64_t ambiguous = 0;
  std::uint64_t rejected_state_full = 0;
  std::uint64_t rejected_duplicate = 0;
  std::uint64_t rejected_invalid = 0;
  std::uint64_t rejected_unconstrained = 0;
  std::uint64_t rejected() const noexcept {
    return rejected_state_full + rejected_duplicate + rejected_invalid + rejected_unconstrained;
  }
};

// Writes the keys above into the object `j` is in (NaN → null).
void write_slam_map_keys(JsonWriter& j, const SlamMapFigures& f);

}  // namespace coopnav::telemetry
