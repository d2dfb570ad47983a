// coopnav/firmware/plant/quadrature_encoder.hpp — a quadrature encoder on the
// wheel with x4 decoding into a 16-bit counter, with optional count noise.
//
// count = floor(θ · cpr / 2π) + n, n ~ round(N(0, σ²)) drawn per reading
// (edge jitter; it does not accumulate), returned modulo 2^16. Memory: ~5 KiB
// (the PRNG state), no heap after construction. read() O(1), noexcept.
#pragma once

#include <cstdint>
#include <random>

namespace coopnav::firmware::plant {

struct QuadratureEncoderParams {
  double counts_per_rev = 2048.0;  // x4 counts per wheel revolution
  double noise_counts = 0.0;       // σ of the reading noise, counts
  std::uint32_t seed = 1;
};

class QuadratureEncoder {
 public:
  explicit QuadratureEncoder(const QuadratureEncoderParams& params = {}) noexcept;

  // The 16-bit counter for the wheel at angle_rad.
  std::uint16_t read(double angle_rad) noexcept;
  // Noise-free absolute count.
  std::int64_t true_counts(double angle_rad) const noexcept;

 private:
  QuadratureEncoderParams params_;
  std::mt19937 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
};

}  // namespace coopnav::firmware::plant
