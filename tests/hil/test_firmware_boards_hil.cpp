// HIL: the real board firmware (coopnav-board, POSIX port) on vcan — wheel
// boards (two at once) and the pan-tilt board as separate processes, a host-side client that
// commands them and reads their telemetry with kernel timestamps, candump
// recording each session.
#include <CppUTest/TestHarness.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "coopnav/protocol.hpp"
#include "firmware_session.hpp"

using coopnav::CanFrame;
using coopnav::hil::firmware::pan_tilt_command;
using coopnav::hil::firmware::Received;
using coopnav::hil::firmware::Session;
using coopnav::hil::firmware::velocity_command;
namespace proto = coopnav::proto;

namespace {

constexpr double kCommandPeriodS = 0.02;  // the host sends commands at 50 Hz
constexpr double kControlPeriodMs = 1.0;
constexpr double kTimeoutMs = 100.0;

proto::WheelOdometry odometry_of(const Received& r) {
  proto::WheelOdometry odometry;
  std::uint8_t node = 0;
  CHECK(decode(r.frame, odometry, node) == proto::DecodeStatus::kOk);
  return odometry;
}

proto::PanTiltStatus pan_tilt_of(const Received& r) {
  proto::PanTiltStatus status;
  CHECK(decode(r.frame, status) == proto::DecodeStatus::kOk);
  return status;
}

// The mean measured velocity over the last `tail` frames of the longest run
// of consecutive (by sequence number) RUNNING odometry frames; `run_length`
// receives that run's length. Judged in board time: a run of 100 frames is
// 1 s of the board's own ticks, whatever the OS did to the processes.
double settled_velocity(const std::vector<Received>& frames, std::size_t tail, std::size_t& run_length) {
  std::size_t best_end = 0;
  std::size_t best_length = 0;
  std::size_t length = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const proto::WheelOdometry odometry = odometry_of(frames[i]);
    const bool running = odometry.state == proto::BoardState::kRunning;
    const bool contiguous =
        i > 0 && static_cast<std::uint8_t>(odometry_of(frames[i - 1]).sequence + 1) == odometry.sequence;
    length = running ? (contiguous && length > 0 ? length + 1 : 1) : 0;
    if (length >= best_length) {
      best_length = length;
      best_end = i;
    }
  }
  run_length = best_length;
  if (best_length < tail) return 0.0;
  double sum = 0.0;
  for (std::size_t i = best_end + 1 - tail; i <= best_end; ++i) {
    sum += static_cast<double>(odometry_of(frames[i]).measured_velocity_rad_s);
  }
  return sum / static_cast<double>(tail);
}

// Sequence counter of an odometry or pan-tilt status frame (decoded by the codec).
std::uint8_t sequence_of(const Received& r) {
  if (r.frame.id == proto::PanTiltStatus::kId) return pan_tilt_of(r).sequence;
  return odometry_of(r).sequence;
}

// Frames per second over a window, from the first to the last timestamp.
double rate_hz(const std::vector<Received>& frames) {
  if (frames.size() < 2) return 0.0;
  return static_cast<double>(frames.size() - 1) / (frames.back().t_s - frames.front().t_s);
}

void check_rate(const char* what, const std::vector<Received>& frames, double cycle_ms, std::uint64_t missed) {
  const double expected = 1000.0 / cycle_ms;
  const double measured = rate_hz(frames);
  std::printf("%s: %.2f Hz (DBC %.1f Hz)\n", what, measured, expected);
  CHECK_TEXT(std::fabs(measured - expected) <= 0.1 * expected,
             (std::string(what) + " rate outside ±10 % of the DBC cycle time; the boards skipped " +
              std::to_string(missed) + " deadlines (0 on a platform that gives them real time)")
                 .c_str());
}

void start_two_wheels(Session& session) {
  session.start_board({"--type", "wheel", "--node", "1", "--on-timeout", "brake"});
  session.start_board({"--type", "wheel", "--node", "2", "--on-timeout", "brake"});
  session.wait_for_boards(2);
}

// Set-up failures of the session (exceptions) become test failures.
template <typename Body>
void guarded(Body body) {
  try {
    body();
  } catch (const std::exception& error) {
    FAIL(error.what());
  }
}

}  // namespace

TEST_GROUP(FirmwareHil){};

TEST(FirmwareHil, WheelVelocitiesConvergeAndStopWithinTheWatchdogBound) {
  guarded([] {
    Session session("firmware_wheels");
    start_two_wheels(session);
    // Command until each wheel has reported 1.5 s of its own ticks in RUNNING
    // without interruption (150 consecutive odometry frames), so convergence
    // is judged in board time even when a loaded machine delays the processes
    // or the client's command stream (cap: 10 s).
    std::uint8_t counter = 0;
    const double commands_from = session.now_s();
    auto running_frames = [&](int wheel) {
      std::size_t run = 0;
      settled_velocity(session.frames_of(proto::WheelOdometry::kIds[wheel], commands_from), 1, run);
      return run;
    };
    while (session.now_s() - commands_from < 10.0 && (running_frames(0) < 150 || running_frames(1) < 150)) {
      session.run(0.5, kCommandPeriodS, [&](double) {
        session.send(velocity_command(proto::kNodeWheelL, 5.0F, counter));
        session.send(velocity_command(proto::kNodeWheelR, -3.0F, counter));
        ++counter;
      });
    }
    // The host's last command: the last command frame seen on the bus.
    const auto left_commands = session.frames_of(proto::WheelVelocityCmd::kIds[0]);
    const auto right_commands = session.frames_of(proto::WheelVelocityCmd::kIds[1]);
    CHECK(!left_commands.empty() && !right_commands.empty());
    const double end_of_commands = session.now_s();
    session.run(0.6, 1.0, [](double) {});
    const double lateness_us = session.stop_boards();

    // Converged: after at least 1 s of uninterrupted RUNNING (board time), the
    // mean measured velocity of the last 0.3 s is within 3 % of the command.
    std::size_t left_run = 0;
    std::size_t right_run = 0;
    const double v_left = settled_velocity(
        session.frames_of(proto::WheelOdometry::kIds[0], commands_from, end_of_commands), 30, left_run);
    const double v_right = settled_velocity(
        session.frames_of(proto::WheelOdometry::kIds[1], commands_from, end_of_commands), 30, right_run);
    std::printf(
        "measured velocity: left %.3f rad/s (cmd 5), right %.3f rad/s (cmd -3) after %zu and %zu ms of "
        "uninterrupted RUNNING\n",
        v_left, v_right, left_run * 10, right_run * 10);
    CHECK(left_run >= 100 && right_run >= 100);
    DOUBLES_EQUAL(5.0, v_left, 0.15);
    DOUBLES_EQUAL(-3.0, v_right, 0.09);

    // Stop latency: from the last command to the odometry frame reporting
    // TIMEOUT (sent in the tick the watchdog expires) with zero duty. Bound:
    // timeout + one control period + the worst wake-up lateness the boards
    // measured (the OS scheduling delay of that tick, not the firmware's).
    const double bound_ms = kTimeoutMs + kControlPeriodMs + lateness_us / 1000.0;
    for (int wheel = 0; wheel < 2; ++wheel) {
      const double last_command = (wheel == 0 ? left_commands : right_commands).back().t_s;
      double stop_ms = -1.0;
      double zero_speed_s = -1.0;
      for (const Received& r : session.frames_of(proto::WheelOdometry::kIds[wheel], last_command)) {
        const proto::WheelOdometry odometry = odometry_of(r);
        if (stop_ms < 0 && odometry.state == proto::BoardState::kTimeout) {
          stop_ms = (r.t_s - last_command) * 1000.0;
          DOUBLES_EQUAL(0.0, static_cast<double>(odometry.pwm_duty), 1e-9);
        }
        if (stop_ms >= 0 && zero_speed_s < 0 && std::fabs(odometry.measured_velocity_rad_s) < 0.05F) {
          zero_speed_s = r.t_s - last_command;
        }
      }
      std::printf(
          "wheel %d: watchdog stop latency %.2f ms (bound %.2f ms = %g + %g + lateness %.2f), "
          "wheel at rest %.3f s after the last command\n",
          wheel + 1, stop_ms, bound_ms, kTimeoutMs, kControlPeriodMs, lateness_us / 1000.0, zero_speed_s);
      // Early by at most the same: a late tick that processed the command
      // still expires on the absolute deadline grid.
      CHECK(stop_ms >= kTimeoutMs - kControlPeriodMs - lateness_us / 1000.0);
      CHECK(stop_ms <= bound_ms);
      CHECK(zero_speed_s > 0.0);
    }
  });
}

TEST(FirmwareHil, TelemetryRatesMatchTheDbcCycleTimes) {
  // One board per session (the emulated VM cannot give three sanitizer-built
  // boards, the client and candump real time at once on two CPUs).
  guarded([] {
    struct Board {
      const char* name;
      std::vector<std::string> args;
      std::uint32_t telemetry_id;
      double telemetry_cycle_ms;
      std::uint32_t heartbeat_id;
    };
    const Board boards[] = {
        {"firmware_rates_wheel_l",
         {"--type", "wheel", "--node", "1"},
         proto::WheelOdometry::kIds[0],
         proto::WheelOdometry::kCycleTimeMs,
         proto::Heartbeat::kIds[0]},
        {"firmware_rates_wheel_r",
         {"--type", "wheel", "--node", "2"},
         proto::WheelOdometry::kIds[1],
         proto::WheelOdometry::kCycleTimeMs,
         proto::Heartbeat::kIds[1]},
        {"firmware_rates_pan_tilt",
         {"--type", "pan_tilt"},
         proto::PanTiltStatus::kId,
         proto::PanTiltStatus::kCycleTimeMs,
         proto::Heartbeat::kIds[2]},
    };
    for (const Board& board : boards) {
      Session session(board.name);
      session.start_board(board.args);
      session.wait_for_boards(2);
      const double from = session.now_s();
      session.run(3.0, 1.0, [](double) {});
      const double to = session.now_s();
      session.stop_boards();
      const auto telemetry = session.frames_of(board.telemetry_id, from, to);
      check_rate(board.name, telemetry, board.telemetry_cycle_ms, session.missed_deadlines());
      check_rate((std::string(board.name) + " heartbeat").c_str(), session.frames_of(board.heartbeat_id, from, to),
                 proto::Heartbeat::kCycleTimeMs, session.missed_deadlines());
      // Frames lost between board and client (sequence gaps in the last byte): at most 1 %.
      std::size_t lost = 0;
      for (std::size_t k = 1; k < telemetry.size(); ++k) {
        lost += static_cast<std::uint8_t>(sequence_of(telemetry[k]) - sequence_of(telemetry[k - 1]) - 1);
      }
      std::printf("%s: %zu frames, %zu lost (sequence gaps)\n", board.name, telemetry.size(), lost);
      CHECK(lost * 100 <= telemetry.size());
    }
  });
}

TEST(FirmwareHil, PanTiltReachesCommandedAnglesAtTheSlewLimit) {
  guarded([] {
    Session session("firmware_pan_tilt");
    session.start_board({"--type", "pan_tilt", "--slew", "2", "--servo-speed", "5"});
    session.wait_for_boards(1);
    const double start = session.now_s();
    auto reached = [&] {
      const auto frames = session.frames_of(proto::PanTiltStatus::kId, start);
      if (frames.empty()) return false;
      const proto::PanTiltStatus s = pan_tilt_of(frames.back());
      return std::fabs(s.pan_current_rad - 0.8F) < 0.002F && std::fabs(s.tilt_current_rad + 0.4F) < 0.002F;
    };
    // Command until the board reports both angles reached (0.4 s at 2 rad/s; cap 5 s), then 0.2 s more.
    while (session.now_s() - start < 5.0 && !reached()) {
      session.run(0.25, kCommandPeriodS, [&](double) { session.send(pan_tilt_command(0.8F, -0.4F)); });
    }
    session.run(0.2, kCommandPeriodS, [&](double) { session.send(pan_tilt_command(0.8F, -0.4F)); });
    session.stop_boards();
    const auto status = session.frames_of(proto::PanTiltStatus::kId, start);
    // Slew, in board time: periodic status frames are 20 ticks apart, so the
    // sequence number is the board's clock (the kernel timestamps measure the
    // OS as much as the firmware). Least-squares slope of the reported pan
    // angle while it travels 0.1..0.7 rad.
    double n = 0, st = 0, sa = 0, stt = 0, sta = 0;
    double reached_s = -1.0;
    std::int64_t board_ticks = 0;
    for (std::size_t k = 0; k < status.size(); ++k) {
      const proto::PanTiltStatus s = pan_tilt_of(status[k]);
      if (k > 0) board_ticks += static_cast<std::uint8_t>(s.sequence - pan_tilt_of(status[k - 1]).sequence) * 20;
      const auto pan = static_cast<double>(s.pan_current_rad);
      const double t = static_cast<double>(board_ticks) * 1e-3;
      if (pan > 0.1 && pan < 0.7) {
        n += 1;
        st += t;
        sa += pan;
        stt += t * t;
        sta += t * pan;
      }
      if (reached_s < 0 && std::fabs(s.pan_current_rad - 0.8F) < 0.002F &&
          std::fabs(s.tilt_current_rad + 0.4F) < 0.002F) {
        reached_s = t;
      }
    }
    CHECK(n >= 5);
    const double slew = (n * sta - st * sa) / (n * stt - st * st);
    std::printf(
        "pan slew %.3f rad/s in board time (limit 2, %g status frames), commanded angles reached %.3f s "
        "(board time) after the first status\n",
        slew, n, reached_s);
    DOUBLES_EQUAL(2.0, slew, 0.2);
    CHECK(reached_s > 0.0);
    const proto::PanTiltStatus last = pan_tilt_of(status.back());
    DOUBLES_EQUAL(0.8, static_cast<double>(last.pan_commanded_rad), 0.001);
    DOUBLES_EQUAL(0.8, static_cast<double>(last.pan_current_rad), 0.001);
    DOUBLES_EQUAL(-0.4, static_cast<double>(last.tilt_current_rad), 0.001);
    CHECK(last.state == proto::BoardState::kRunning);
  });
}

TEST(FirmwareHil, WheelBoardKeepsRunningWhenFloodedWithBadFrames) {
  guarded([] {
    Session session("firmware_flood");
    session.start_board({"--type", "wheel", "--node", "1"});
    session.wait_for_boards(1);
    std::vector<CanFrame> junk;
    CanFrame wrong_dlc = velocity_command(proto::kNodeWheelL, 20.0F, 0);
    wrong_dlc.dlc = 2;
    CanFrame out_of_range = velocity_command(proto::kNodeWheelL, 1.0F, 0);
    out_of_range.data[1] = 0x80;  // -32.768 rad/s: outside [-30, 30]
    CanFrame unknown;
    unknown.id = 0x105;
    unknown.dlc = 8;
    junk = {wrong_dlc, out_of_range, unknown};
    std::uint8_t counter = 0;
    auto command = [&](double) { session.send(velocity_command(proto::kNodeWheelL, 4.0F, counter++)); };
    session.run(1.0, kCommandPeriodS, command);
    const double flood_from = session.now_s();
    const std::size_t flooded = session.flood(1.5, 1000, 8.0, junk, kCommandPeriodS, command);
    const double flood_to = session.now_s();
    session.stop_boards();
    const auto odometry = session.frames_of(proto::WheelOdometry::kIds[0], flood_from, flood_to);
    std::size_t junk_sent = 0;
    for (const Received& r : session.frames()) {
      for (const CanFrame& j : junk)
        junk_sent += (r.frame.id == j.id && r.frame.dlc == j.dlc && r.frame.data[1] == j.data[1]) ? 1 : 0;
    }
    std::printf("flood: %zu bad frames sent, %zu seen on the bus in %.2f s\n", flooded, junk_sent,
                flood_to - flood_from);
    CHECK(flooded >= 1000);  // well beyond what saturates the heartbeat's BadFrames (255)
    check_rate("WHEEL_L_ODOM during the flood", odometry, proto::WheelOdometry::kCycleTimeMs,
               session.missed_deadlines());
    // Never a fault or an emergency stop from junk (a TIMEOUT frame can only
    // mean the client's own command stream stalled in the emulated VM).
    for (const Received& r : odometry) {
      const proto::BoardState state = odometry_of(r).state;
      CHECK(state == proto::BoardState::kRunning || state == proto::BoardState::kTimeout);
    }
    // Still in control: after 0.5 s of uninterrupted RUNNING during the flood,
    // the speed holds the command.
    std::size_t run = 0;
    const double v = settled_velocity(odometry, 30, run);
    std::printf("during the flood: %.3f rad/s (cmd 4) after %zu ms of uninterrupted RUNNING\n", v, run * 10);
    CHECK(run >= 50);
    DOUBLES_EQUAL(4.0, v, 0.12);
    // The heartbeat counts the rejected frames (saturating at 255).
    const auto heartbeats = session.frames_of(proto::Heartbeat::kIds[0], flood_from, flood_to);
    CHECK(!heartbeats.empty());
    proto::Heartbeat heartbeat;
    std::uint8_t node = 0;
    CHECK(decode(heartbeats.back().frame, heartbeat, node) == proto::DecodeStatus::kOk);
    UNSIGNED_LONGS_EQUAL(255, heartbeat.bad_frames);
  });
}
