// coopnav/rt/latency_histogram.hpp — fixed-size histogram of durations for
// min / mean / percentiles / max without storing samples.
//
// Buckets: 1 µs wide up to 1 ms, then 10 µs wide up to 100 ms, then one
// overflow bucket (exact max is kept separately). Percentiles are reported as
// the upper edge of the bucket that contains them, so they are exact to the
// bucket width (1 µs below 1 ms).
//
// Memory: ~82 KiB inline (kBuckets uint64 counters), no heap. add() is
// constant time and real-time safe; percentile() is O(kBuckets) and meant for
// reporting, outside the cycle.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace coopnav::rt {

class LatencyHistogram {
 public:
  static constexpr std::int64_t kFineWidthNs = 1'000;          // 1 µs
  static constexpr std::int64_t kFineLimitNs = 1'000'000;      // 1 ms
  static constexpr std::int64_t kCoarseWidthNs = 10'000;       // 10 µs
  static constexpr std::int64_t kCoarseLimitNs = 100'000'000;  // 100 ms
  static constexpr std::size_t kFineBuckets = kFineLimitNs / kFineWidthNs;
  static constexpr std::size_t kCoarseBuckets = (kCoarseLimitNs - kFineLimitNs) / kCoarseWidthNs;
  static constexpr std::size_t kBuckets = kFineBuckets + kCoarseBuckets + 1;  // + overflow

  void add(std::int64_t duration_ns) noexcept {
    if (duration_ns < 0) duration_ns = 0;
    ++counts_[bucket_of(duration_ns)];
    ++count_;
    sum_ns_ += static_cast<double>(duration_ns);
    if (duration_ns < min_ns_) min_ns_ = duration_ns;
    if (duration_ns > max_ns_) max_ns_ = duration_ns;
  }

  std::uint64_t count() const noexcept { return count_; }
  std::int64_t min_ns() const noexcept { return count_ ? min_ns_ : 0; }
  std::int64_t max_ns() const noexcept { return max_ns_; }
  double mean_ns() const noexcept { return count_ ? sum_ns_ / static_cast<double>(count_) : 0.0; }

  // Smallest bucket upper edge at or below which at least fraction q of the
  // samples lie (q in [0, 1]); never above max_ns(). 0 when empty.
  std::int64_t percentile_ns(double q) const noexcept {
    if (count_ == 0) return 0;
    const double target = q * static_cast<double>(count_);
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) {
      seen += counts_[b];
      if (static_cast<double>(seen) >= target && seen > 0) {
        const std::int64_t edge = upper_edge_of(b);
        return edge < max_ns_ ? edge : max_ns_;
      }
    }
    return max_ns_;
  }

  void reset() noexcept { *this = LatencyHistogram{}; }

 private:
  static constexpr std::size_t bucket_of(std::int64_t ns) noexcept {
    if (ns < kFineLimitNs) return static_cast<std::size_t>(ns / kFineWidthNs);
    if (ns < kCoarseLimitNs) return kFineBuckets + static_cast<std::size_t>((ns - kFineLimitNs) / kCoarseWidthNs);
    return kBuckets - 1;
  }
  static constexpr std::int64_t upper_edge_of(std::size_t b) noexcept {
    if (b < kFineBuckets) return static_cast<std::int64_t>(b + 1) * kFineWidthNs;
    if (b < kFineBuckets + kCoarseBuckets)
      return kFineLimitNs + static_cast<std::int64_t>(b - kFineBuckets + 1) * kCoarseWidthNs;
    return std::numeric_limits<std::int64_t>::max();
  }

  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t count_ = 0;
  double sum_ns_ = 0.0;
  std::int64_t min_ns_ = std::numeric_limits<std::int64_t>::max();
  std::int64_t max_ns_ = 0;
};

}  // namespace coopnav::rt
