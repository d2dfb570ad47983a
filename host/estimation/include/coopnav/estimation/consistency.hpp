// coopnav/estimation/consistency.hpp — the χ² band a mean NEES is judged
// against (filter consistency, docs/slam.md "Honest summaries").
//
// For R independent runs of a filter whose error e_t is Gaussian with the
// filter's covariance P_t, the NEES ε_t = e_tᵀ P_t⁻¹ e_t is χ²(d). The
// Monte-Carlo mean over the R runs, ε̄ = (1/R) Σ_r ε_t,r, is χ²(d·R)/R, so its
// two-sided 95 % band is
//     [ χ²_{d·R}(0.025) / R ,  χ²_{d·R}(0.975) / R ].
// The time average of ε̄ is judged against the same band (the steps of one run
// are strongly correlated, so they are not counted as independent samples).
//
// The quantiles use the Wilson–Hilferty cube-root approximation
//     χ²_k(p) ≈ k (1 − 2/(9k) + z_p √(2/(9k)))³,  z_0.975 = 1.959964,
// within 0.1 % of the exact quantile for k ≥ 30 (χ²₃₀/10: 1.678 / 4.698, exact
// 1.679 / 4.698); coarser for a single run (k = 3: 0.181 / 9.324, exact
// 0.216 / 9.348).
//
// Pure functions, O(1), no allocation: real-time safe.
#pragma once

namespace coopnav::estimation {

struct Chi2Band {
  double low = 0.0;
  double high = 0.0;
  bool contains(double v) const noexcept { return v >= low && v <= high; }
};

// Quantile of χ²(k) for the standard-normal quantile z (Wilson–Hilferty), k ≥ 1.
double chi2_quantile_wilson_hilferty(int k, double z) noexcept;

// The 95 % band of the mean NEES of `runs` independent runs with `dof` degrees of freedom.
Chi2Band nees_band_95(int dof, int runs) noexcept;

}  // namespace coopnav::estimation
