// Quadrature encoder model; see quadrature_encoder.hpp.
#include "coopnav/firmware/plant/quadrature_encoder.hpp"

#include <cmath>
#include <numbers>

namespace coopnav::firmware::plant {

QuadratureEncoder::QuadratureEncoder(const QuadratureEncoderParams& params) noexcept
    : params_(params), rng_(params.seed) {}

std::int64_t QuadratureEncoder::true_counts(double angle_rad) const noexcept {
  return static_cast<std::int64_t>(std::floor(angle_rad * params_.counts_per_rev / (2.0 * std::numbers::pi)));
}

std::uint16_t QuadratureEncoder::read(double angle_rad) noexcept {
  std::int64_t counts = true_counts(angle_rad);
  if (params_.noise_counts > 0.0) counts += std::llround(noise_(rng_) * params_.noise_counts);
  return static_cast<std::uint16_t>(static_cast<std::uint64_t>(counts) & 0xFFFFu);
}

}  // namespace coopnav::firmware::plant
