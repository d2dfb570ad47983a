// A babbling node at the bus's capacity, in the world simulator (lock-step,
// the in-process bus): about 8000 frames/s (what 1 Mbit/s carries in 8-byte
// frames) of high-priority frames that fail the protocol's checks (an id the
// DBC does not have, 0x003; the left wheel's odometry id with 2 bytes instead
// of 8), sent as a burst of 160 before every 20 ms cycle. The host counts and
// drops every one it receives (none is lost to a full queue) and acts on none:
// its odometry stays as true as without the babbler and the mission meets its
// goals; its cycle's CPU time (printed, release: 401 against 393 us) stays
// far inside the period. The run is not the
// same cycle for cycle: the 0x003 frames are in the system range the boards'
// acceptance filters pass (EMERGENCY_STOP is there), so each board drains
// them (16 a tick) and its commands wait behind them for up to 5 ms, as they
// would behind a real babbler (on a real bus, worse: it wins every arbitration). The kernel-level counterpart at the
// rate the emulated VM reaches is hil_run's ABabblingNodeIsCountedAndIgnored (tests/hil/test_run_hil.cpp).
#include <CppUTest/TestHarness.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/sim/world.hpp"
#include "mission_test_support.hpp"
#include "strict_json.hpp"

namespace sim = coopnav::sim;
namespace mt = coopnav::sim::mission_test;
using coopnav::CanFrame;

namespace {

constexpr int kFramesPerCycle = 160;  // 8000 frames/s at the 20 ms period

sim::MissionRun run_short_mission(bool babble, std::uint64_t& sent) {
  sim::MissionRunOptions o;
  o.seed = 3;
  coopnav::can::InProcessNode* babbler = nullptr;
  if (babble) {
    o.on_cycle = [&](sim::SimWorld& world, double) {
      if (babbler == nullptr) babbler = world.bus().add_node();
      if (babbler == nullptr) return;
      for (int i = 0; i < kFramesPerCycle; ++i) {
        CanFrame f{};
        if (i % 2 == 0) {
          f.id = 0x003;  // no such message; wins arbitration over every real one
          f.dlc = 8;
        } else {
          f.id = coopnav::proto::WheelOdometry::kIds[0];  // the left wheel's odometry id, wrong length
          f.dlc = 2;
        }
        for (int b = 0; b < f.dlc; ++b) f.data[b] = static_cast<std::uint8_t>(0xA5 ^ (i + b));
        if (babbler->send(f, 0) == coopnav::CanStatus::kOk) ++sent;
      }
    };
  }
  return sim::run_mission(mt::short_straight(0.5), mt::sim_config(), o);
}

}  // namespace

TEST_GROUP(BusFlood){};

TEST(BusFlood, ABabblerAtBusCapacityIsCountedAndIgnored) {
  std::uint64_t none = 0, sent = 0;
  const sim::MissionRun quiet = run_short_mission(false, none);
  const sim::MissionRun flooded = run_short_mission(true, sent);
  CHECK(flooded.summary.mission_completed);
  CHECK(sent > 50'000);

  // Acted on none: the estimate stays with the truth as closely as without the
  // babbler (a babbled odometry frame taken would throw it off by metres), and
  // the mission meets its goals.
  auto worst_estimate_error = [](const sim::MissionRun& r) {
    double worst = 0.0;
    for (const auto& s : r.samples) {
      worst =
          std::max(worst, std::hypot(s.robot_estimate.x_m - s.robot_true.x_m, s.robot_estimate.y_m - s.robot_true.y_m));
    }
    return worst;
  };
  const double e_quiet = worst_estimate_error(quiet), e_flood = worst_estimate_error(flooded);
  CHECK(e_flood < e_quiet + 0.01);
  CHECK(flooded.summary.humanoid_final_position_error_m < 0.10);
  CHECK(flooded.summary.humanoid_max_lateral_deviation_m < 0.10);

  // Counted: every babbled frame the host received was rejected; none was lost to a full queue.
  const coopnav::test::JsonValue q = coopnav::test::parse_json(quiet.summary_json);
  const coopnav::test::JsonValue f = coopnav::test::parse_json(flooded.summary_json);
  const double rejected = f.at("boards").at("frames_rejected").number - q.at("boards").at("frames_rejected").number;
  // (The last burst may still wait in the host's queue when the run ends.)
  CHECK(rejected <= static_cast<double>(sent) && rejected >= static_cast<double>(sent - kFramesPerCycle));
  DOUBLES_EQUAL(0.0, f.at("boards").at("drain_limit_hits").number, 0.0);

  // The cycle's CPU time with the flood, against the same run without it:
  // printed as a figure (docs/reliability.md), not asserted (a timing, and the
  // sanitizer build's is several times the release build's).
  const double p99_quiet = quiet.report.timing.exec_cpu_p99_us, p99_flood = flooded.report.timing.exec_cpu_p99_us;
  UNSIGNED_LONGS_EQUAL(0, flooded.report.timing.overruns);
  std::printf(
      "\nbabbler: %llu frames (8000/s), every one the host received rejected; robot estimate error max %.4f m "
      "(without %.4f m); %zu cycles (without %zu); loop CPU p99 %.0f us (without %.0f us, x%.2f)\n",
      static_cast<unsigned long long>(sent), e_flood, e_quiet, flooded.samples.size(), quiet.samples.size(), p99_flood,
      p99_quiet, p99_flood / p99_quiet);
}
