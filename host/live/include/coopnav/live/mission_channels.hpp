// coopnav/live/mission_channels.hpp — a mission's channels as the robotics
// tools read them (Foxglove, Lichtblick, the `mcap` tools): JSON messages
// with JSON-Schema schemas, one channel per topic.
//
//   /robot/pose       foxglove.PoseInFrame      the EKF estimate, frame "world"
//   /humanoid/pose    foxglove.PoseInFrame      the marker pose of the cycles that had one
//   /tf               foxglove.FrameTransforms  world→robot, robot→pan_tilt (pan, tilt), world→humanoid
//   /state            coopnav.State             phase, follower mode, IR command and link, counts, outcome
//   /log              foxglove.Log              start, end, abort reason, recorder and server warnings
//   /map              foxglove.SceneUpdate      landmark lines (± 2 sigma of rho), the ideal path, the
//                                               robots' tracks; in the simulator the true lines and tracks
//   /loop/timing      coopnav.LoopTiming        the loop's execution times over the last second
//   /camera/floor, /camera/marker  foxglove.CompressedImage  JPEG with the detections drawn in (<= 10 Hz)
//   /truth/robot/pose, /truth/humanoid/pose     (simulator) the true poses, foxglove.PoseInFrame
//
// The foxglove.* schemas are written here from the field lists of the
// foxglove message definitions (docs/telemetry.md); @foxglove/schemas'
// own JSON schemas validate every message in tests/interop/test_record_interop.cpp.
// Times are nanoseconds of the run's clock (lock-step: simulated time).
//
// NOT real-time code: builds std::strings. O(size of the message).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "coopnav/estimation/line_model.hpp"

#include "coopnav/common/pose2d.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/pose/pan_tilt_mount.hpp"

namespace coopnav::live {

enum class Schema : std::uint8_t {
  kPoseInFrame,
  kFrameTransforms,
  kState,
  kLog,
  kSceneUpdate,
  kCompressedImage,
  kLoopTiming,
  kRunSummary
};
inline constexpr int kSchemaCount = 8;

// Every channel of a mission, in this order (the recording's channel ids and
// the live server's are their index + 1 among those present).
enum class Topic : std::uint8_t {
  kRobotPose,
  kHumanoidPose,
  kTf,
  kState,
  kLog,
  kMap,
  kLoopTiming,
  kCameraFloor,
  kCameraMarker,
  kTruthRobotPose,  // simulator only
  kTruthHumanoidPose,
  kRunSummary,  // the recording only: summary.json, once at the end (coopnav replay)
};
inline constexpr int kTopicCount = 12;
struct TopicSpec {
  std::string_view topic;
  Schema schema;
  bool truth_only;
};
TopicSpec topic_spec(Topic t) noexcept;

// The schema's name (e.g. "foxglove.PoseInFrame") and its JSON Schema text.
std::string_view schema_name(Schema s) noexcept;
std::string_view schema_text(Schema s) noexcept;

// foxglove.Log levels.
enum class LogLevel : std::uint8_t { kDebug = 1, kInfo = 2, kWarning = 3, kError = 4, kFatal = 5 };

std::string pose_in_frame_json(std::int64_t t_ns, std::string_view frame_id, const Pose2D& pose);
// world→robot, robot→pan_tilt (the head at the snapshot's pan and tilt about
// the mount's pivot, pose::T_robot_pan_tilt), world→humanoid.
std::string frame_transforms_json(const loop::CycleSnapshot& s, const pose::PanTiltMount& mount);
// With the snapshot's values exactly (t_ns, robot, humanoid, humanoid_valid,
// pan_rad, tilt_rad) and, in the simulator, the truth: `coopnav replay`
// rebuilds trajectory.csv from /state alone.
std::string state_json(const loop::CycleSnapshot& s, const Pose2D* true_robot = nullptr,
                       const Pose2D* true_humanoid = nullptr);
std::string log_json(std::int64_t t_ns, LogLevel level, std::string_view message);

// foxglove.CompressedImage: `data` the JPEG's bytes (base64 in the JSON).
std::string compressed_image_json(std::int64_t t_ns, std::string_view frame_id, const std::uint8_t* data,
                                  std::size_t size);

// What /map draws (frame "world"): the SLAM landmarks with their uncertainty,
// the ideal path, the tracks; the truth in the simulator.
struct MapView {
  std::int64_t t_ns = 0;
  const loop::MapSnapshot* map = nullptr;  // null: no landmarks yet
  const std::vector<Pose2D>* ideal_path = nullptr;
  const std::vector<estimation::Line2D>* true_lines = nullptr;  // simulator
  const std::vector<Pose2D>* robot_track = nullptr;
  const std::vector<Pose2D>* humanoid_track = nullptr;
  const std::vector<Pose2D>* true_robot_track = nullptr;     // simulator
  const std::vector<Pose2D>* true_humanoid_track = nullptr;  // simulator
  // Lines are drawn inside this box (world frame, m).
  double x_min = -1, x_max = 6, y_min = -3, y_max = 3;
};
std::string scene_update_json(const MapView& view);

// coopnav.LoopTiming: the cycles of a window (about a second) of the run's clock.
struct LoopTimingWindow {
  std::int64_t t_ns = 0;  // the last cycle's deadline
  std::uint64_t cycles = 0;
  double period_ms = 0.0;
  double wall_p50_us = 0.0, wall_p99_us = 0.0, wall_max_us = 0.0;
  double cpu_p50_us = 0.0, cpu_p99_us = 0.0, cpu_max_us = 0.0;
  std::uint64_t over_period = 0;  // cycles whose wall execution exceeded the period
  // The live view and the recording since the start.
  std::uint64_t live_clients = 0, live_messages_sent = 0, live_messages_dropped = 0, live_clients_dropped = 0;
  std::uint64_t feed_cycles_dropped = 0;
};
std::string loop_timing_json(const LoopTimingWindow& w);

}  // namespace coopnav::live
