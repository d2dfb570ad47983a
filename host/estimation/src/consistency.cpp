#include "coopnav/estimation/consistency.hpp"

#include <algorithm>
#include <cmath>

namespace coopnav::estimation {

double chi2_quantile_wilson_hilferty(int k, double z) noexcept {
  const double kk = static_cast<double>(std::max(1, k));
  const double a = 2.0 / (9.0 * kk);
  const double c = std::max(0.0, 1.0 - a + z * std::sqrt(a));
  return kk * c * c * c;
}

Chi2Band nees_band_95(int dof, int runs) noexcept {
  constexpr double kZ975 = 1.959964;
  const int r = std::max(1, runs);
  const int k = std::max(1, dof) * r;
  return {chi2_quantile_wilson_hilferty(k, -kZ975) / r, chi2_quantile_wilson_hilferty(k, kZ975) / r};
}

}  // namespace coopnav::estimation
