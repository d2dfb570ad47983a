// Central-difference Jacobians for the analytic-vs-numeric tests (Sophus style).
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace coopnav::estimation::test {

// f: R^N -> R^M given as a callable Eigen::Matrix<double, N, 1> -> Eigen::Matrix<double, M, 1>.
// Output differences are wrapped to (-pi, pi] (harmless for lengths far below 2 pi m).
template <int M, int N, typename F>
Eigen::Matrix<double, M, N> numeric_jacobian(F f, const Eigen::Matrix<double, N, 1>& x0, double step = 1e-6) {
  Eigen::Matrix<double, M, N> J;
  for (int c = 0; c < N; ++c) {
    Eigen::Matrix<double, N, 1> xp = x0, xm = x0;
    xp(c) += step;
    xm(c) -= step;
    Eigen::Matrix<double, M, 1> d = f(xp) - f(xm);
    for (int r = 0; r < M; ++r) d(r) = std::remainder(d(r), 2.0 * 3.14159265358979323846);
    J.col(c) = d / (2.0 * step);
  }
  return J;
}

}  // namespace coopnav::estimation::test
