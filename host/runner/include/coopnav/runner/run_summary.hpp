// coopnav/runner/run_summary.hpp — summary.json, the one end-of-run record
// that `coopnav run` and `coopnav sim` both write (docs/telemetry.md lists
// every key), and the run's report on stdout.
//
// Keys: command, config, outcome, mission_completed, abort_reason,
// duration_s, robot_final_estimate {x_m, y_m, yaw_deg}, landmarks,
// trajectory_rows, robot_rotation_total_deg, robot_distance_m,
// robot_reversing_distance_m, manoeuvre_time_s, humanoid_wait_time_s (the
// true robot's with `truth`, else the estimate's: path_figures.hpp), loop {period_ms, cycles, overruns, missed_cycles,
// wall_cycles_over_period, exec_p50_us, exec_p99_us, exec_p999_us,
// exec_max_us, exec_mean_us, exec_cpu_p50_us, exec_cpu_p99_us,
// exec_cpu_max_us, wakeup_p99_us, wakeup_max_us, rt (null in lock-step)},
// counters {the loop's LoopCounters}, marker_pose {solved, degenerate,
// flipped_chosen, close, decided_by_previous, single_minimum}, cameras {floor, marker: frames_published,
// frames_overwritten, read_failures, convert_errors, last_error}, boards
// {frames_received, frames_rejected, odometry_frames, send_failures,
// drain_limit_hits: the loop's CAN side, BoardLinkCounters}, can
// {tx_frames, rx_frames, tx_dropped, rx_dropped, error_frames,
// bus_off_events, restarts, reopens}, ir
// {commands_sent, commands_refused, send_failures, reconnects,
// requests_dropped, stalled}. The simulator adds its truth (`truth` given):
// scenario, seed, humanoid_max_lateral_deviation_m,
// humanoid_final_position_error_m, humanoid_final_heading_error_deg,
// humanoid_open_loop_drift_hint_m, humanoid_pose_error_{samples,
// raw_median_m, raw_max_m, filtered_median_m, filtered_max_m, the same in
// _deg, raw_relative_median_m, ... filtered_relative_max_m}, marker_lost_max_s, marker_lost_total_s,
// the SLAM map's keys (telemetry/slam_map_figures.hpp: max_rho_error_m,
// max_alpha_error_deg, lines_total, lines_unobserved, lines_missed,
// spurious_landmarks, nees_mean, nees_band_95 (null in `sim`: no NEES is
// computed there), association {...}), robot_min_obstacle_clearance_m
// (null without obstacles). A non-finite number is written as
// null, so the file is always valid JSON.
//
// Not real-time code: allocates, does file I/O (replace_file_contents: the
// file is whole or absent). Throws std::runtime_error naming the path.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

#include "coopnav/camera/capture_thread.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/runner/mission_runner.hpp"
#include "coopnav/telemetry/mission_record.hpp"

namespace coopnav::runner {

struct CameraReport {
  camera::CaptureStats capture;          // the simulator: frames rendered, no failures
  std::uint64_t frames_overwritten = 0;  // FrameExchange: published before the loop took the last one
};

struct SummaryInputs {
  std::string command;  // "run" or "sim"
  std::string config;   // the host configuration file
  const RunReport& report;
  const loop::HostLoop& host;
  CameraReport floor, marker;
  std::uint64_t trajectory_rows = 0;
  const telemetry::MissionSummary* truth = nullptr;  // the simulator's
};

std::string summary_json(const SummaryInputs& in);
void write_summary(const std::string& path, const SummaryInputs& in);

// "robot path (of): rotation ... deg in all, ... m driven ..." to `out`;
// `of` names whose pose it is ("true", "estimate").
void print_path_figures(const telemetry::PathFigures& path, const char* of, std::FILE* out);

// "mission completed after 12.3 s" / "mission ABORTED after ...: reason", the
// loop line (period, cycles, overruns) and the execution time, to `out`.
void print_run_report(const RunReport& report, std::FILE* out);

}  // namespace coopnav::runner
