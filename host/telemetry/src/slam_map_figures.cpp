#include "coopnav/telemetry/slam_map_figures.hpp"

#include <cmath>

namespace coopnav::telemetry {
namespace {

long long integer(std::uint64_t v) {
  constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<long long>::max());
  return static_cast<long long>(v > kMax ? kMax : v);
}

}  // namespace

void write_slam_map_keys(JsonWriter& j, const SlamMapFigures& f) {
  j.key("max_rho_error_m").value(f.max_rho_error_m);
  j.key("max_alpha_error_deg").value(f.max_alpha_error_deg);
  j.key("lines_total").value(f.lines_total);
  j.key("lines_unobserved").value(f.lines_unobserved);
  j.key("lines_missed").value(f.lines_missed);
  j.key("spurious_landmarks").value(f.spurious_landmarks);
  j.key("nees_mean").value(f.nees_mean);
  j.key("nees_band_95");
  if (std::isfinite(f.nees_band_low) && std::isfinite(f.nees_band_high)) {
    j.begin_array().value(f.nees_band_low).value(f.nees_band_high).end_array();
  } else {
    j.null();
  }
  j.key("association").begin_object();
  j.key("updates").value(integer(f.updates));
  j.key("updates_unique").value(integer(f.updates_unique));
  j.key("new").value(integer(f.new_landmarks));
  j.key("ambiguous").value(integer(f.ambiguous));
  j.key("rejected").value(integer(f.rejected()));
  j.key("rejected_state_full").value(integer(f.rejected_state_full));
  j.key("rejected_duplicate").value(integer(f.rejected_duplicate));
  j.key("rejected_invalid").value(integer(f.rejected_invalid));
  j.key("rejected_unconstrained").value(integer(f.rejected_unconstrained));
  j.end_object();
}

}  // namespace coopnav::telemetry
