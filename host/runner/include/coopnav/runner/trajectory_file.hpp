// coopnav/runner/trajectory_file.hpp — trajectory.csv, the one per-cycle
// record of a mission that `coopnav run` and `coopnav sim` both write
// (docs/telemetry.md describes every column once).
//
// Columns: kTrajectoryColumns, then, when the writer was opened with truth
// (the simulator), kTruthColumns. Yaw and head angles in degrees, wrapped to
// (-180, 180]; wheel commands in rad/s; the humanoid's estimate columns are
// "nan" in a cycle without a marker pose (humanoid_est_valid 0). Numbers are
// written in the shortest form that reads back to the same double
// (std::to_chars), so two runs' files are equal exactly when every written
// value is equal to the last bit.
//
// Nothing lost on a crash: rows go to PATH.part and reach the disk in whole
// rows, at least once a second (flush_due) and when 64 KiB are buffered;
// close() renames PATH.part to PATH. After a SIGKILL, PATH.part holds the
// header and whole rows only, and parses.
//
// Threads: one (the runner's telemetry drain, never the loop thread). Not
// real-time code: add() formats into a buffer reserved at construction (no
// allocation while the buffer holds less than its reserve), write(2) when it
// flushes. Throws std::runtime_error naming the file when a write fails.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "coopnav/common/pose2d.hpp"
#include "coopnav/loop/host_loop.hpp"

namespace coopnav::runner {

inline constexpr std::array<std::string_view, 24> kTrajectoryColumns = {
    "t_s",
    "cycle",
    "outcome",  // loop::MissionOutcome: 0 running, 1 completed, 2 aborted
    "mission_phase",
    "follower_mode",
    "robot_est_x_m",
    "robot_est_y_m",
    "robot_est_yaw_deg",
    "humanoid_est_valid",
    "humanoid_est_x_m",
    "humanoid_est_y_m",
    "humanoid_est_yaw_deg",
    "marker_seen_recently",
    "pan_deg",
    "tilt_deg",
    "humanoid_command",
    "ir_connected",
    "landmarks",
    "floor_lines",
    "left_cmd_rad_s",
    "right_cmd_rad_s",
    "humanoid_filt_x_m",  // the humanoid pose filter's estimate (what navigation uses); nan before its first pose
    "humanoid_filt_y_m",
    "humanoid_filt_yaw_deg",
};

inline constexpr std::array<std::string_view, 7> kTruthColumns = {
    "robot_true_x_m",    "robot_true_y_m",    "robot_true_yaw_deg",
    "humanoid_true_x_m", "humanoid_true_y_m", "humanoid_true_yaw_deg",
    "robot_est_error_m",  // |robot estimate - robot true| (position)
};

// The ground truth of one cycle (the simulator's), next to the loop's snapshot.
struct CycleTruth {
  coopnav::Pose2D robot;
  coopnav::Pose2D humanoid;
};

// One row of the file (no newline) appended to `out`: the snapshot's columns,
// then the truth's when `truth` is not null.
void append_trajectory_row(std::string& out, const loop::CycleSnapshot& s, const CycleTruth* truth);
// The header row (no newline).
std::string trajectory_header(bool with_truth);

class TrajectoryFile {
 public:
  // Creates PATH.part (replacing an earlier one) and writes the header.
  TrajectoryFile(std::string path, bool with_truth);
  ~TrajectoryFile();  // without close(): the rows so far stay in PATH.part
  TrajectoryFile(const TrajectoryFile&) = delete;
  TrajectoryFile& operator=(const TrajectoryFile&) = delete;

  // truth must be given exactly when the file was opened with truth.
  void add(const loop::CycleSnapshot& s, const CycleTruth* truth = nullptr);
  // Writes the buffered rows when a second has passed since the last write
  // (now_ns on any monotonic clock) or the buffer is full.
  void flush_due(std::int64_t now_ns);
  // Writes what is buffered, syncs, renames PATH.part to PATH.
  void close();

  std::uint64_t rows() const noexcept { return rows_; }
  const std::string& path() const noexcept { return path_; }

 private:
  void write_buffer();

  std::string path_;
  std::string part_path_;
  bool with_truth_;
  int fd_ = -1;
  std::string buffer_;
  std::uint64_t rows_ = 0;
  std::int64_t last_write_ns_ = -1;
};

}  // namespace coopnav::runner
