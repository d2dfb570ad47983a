// coopnav/live/mission_channels.hpp — a mission's channels as the robotics
// tools read them (Foxglove, Lichtblick, the `mcap` tools): JSON messages
// with JSON-Schema schemas, one channel per topic.
//
//   /robot/pose       foxglove.PoseInFrame      the EKF estimate, frame "world"
//   /humanoid/pose    foxglove.PoseInFrame      the marker pose of the cycles that had one
//   /tf               foxglove.FrameTransforms  world→robot, robot→pan_tilt (pan, tilt), world→humanoid
//   /state            coopnav.State             phase, follower mode, IR command and link, counts, outcome
//   /log              foxglove.Log              start, end, abort reason, recorder warnings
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

#include "coopnav/common/pose2d.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/pose/pan_tilt_mount.hpp"

namespace coopnav::live {

enum class Schema : std::uint8_t { kPoseInFrame, kFrameTransforms, kState, kLog };
inline constexpr int kSchemaCount = 4;

// The schema's name (e.g. "foxglove.PoseInFrame") and its JSON Schema text.
std::string_view schema_name(Schema s) noexcept;
std::string_view schema_text(Schema s) noexcept;

// foxglove.Log levels.
enum class LogLevel : std::uint8_t { kDebug = 1, kInfo = 2, kWarning = 3, kError = 4, kFatal = 5 };

std::string pose_in_frame_json(std::int64_t t_ns, std::string_view frame_id, const Pose2D& pose);
// world→robot, robot→pan_tilt (the head at the snapshot's pan and tilt about
// the mount's pivot, pose::T_robot_pan_tilt), world→humanoid.
std::string frame_transforms_json(const loop::CycleSnapshot& s, const pose::PanTiltMount& mount);
std::string state_json(const loop::CycleSnapshot& s);
std::string log_json(std::int64_t t_ns, LogLevel level, std::string_view message);

}  // namespace coopnav::live
