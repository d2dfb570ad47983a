// The mission's channel messages and schemas; see mission_channels.hpp.
#include "coopnav/live/mission_channels.hpp"

#include <Eigen/Geometry>

#include "coopnav/ir/ir_codes.hpp"
#include "coopnav/navigation/mission_sequencer.hpp"
#include "coopnav/telemetry/json_writer.hpp"

namespace coopnav::live {

namespace {

#define COOPNAV_TIME \
  R"({"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}}})"
#define COOPNAV_VECTOR3 \
  R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}})"
#define COOPNAV_QUATERNION \
  R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}})"

constexpr std::string_view kPoseInFrame =
    R"({"title":"foxglove.PoseInFrame","description":"A timestamped pose in a named reference frame","type":"object",)"
    R"("properties":{"timestamp":)" COOPNAV_TIME R"(,"frame_id":{"type":"string"},)"
    R"("pose":{"type":"object","properties":{"position":)" COOPNAV_VECTOR3 R"(,"orientation":)" COOPNAV_QUATERNION
    R"(}}}})";

constexpr std::string_view kFrameTransforms =
    R"({"title":"foxglove.FrameTransforms","description":"Transforms between reference frames","type":"object",)"
    R"("properties":{"transforms":{"type":"array","items":{"type":"object","properties":{"timestamp":)" COOPNAV_TIME
    R"(,"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},"translation":)" COOPNAV_VECTOR3
    R"(,"rotation":)" COOPNAV_QUATERNION R"(}}}}})";

constexpr std::string_view kLog =
    R"({"title":"foxglove.Log","description":"A log message","type":"object","properties":{"timestamp":)" COOPNAV_TIME
    R"(,"level":{"type":"integer","enum":[0,1,2,3,4,5]},"message":{"type":"string"},"name":{"type":"string"},)"
    R"("file":{"type":"string"},"line":{"type":"integer","minimum":0}}})";

constexpr std::string_view kState =
    R"({"title":"coopnav.State","description":"The host loop's state after one cycle, docs/telemetry.md","type":"object",)"
    R"("properties":{"timestamp":)" COOPNAV_TIME R"(,"cycle":{"type":"integer","minimum":0},)"
    R"("phase":{"type":"string"},"follower":{"type":"string","enum":["following","repositioning","blocked"]},)"
    R"("ir_command":{"type":"string"},"ir_connected":{"type":"boolean"},"marker_seen_recently":{"type":"boolean"},)"
    R"("landmarks":{"type":"integer","minimum":0},"floor_lines":{"type":"integer","minimum":0},)"
    R"("wheel_cmd_rad_s":{"type":"object","properties":{"left":{"type":"number"},"right":{"type":"number"}}},)"
    R"("outcome":{"type":"string","enum":["running","completed","aborted"]},"abort_reason":{"type":"string"}},)"
    R"("required":["timestamp","cycle","phase","follower","ir_command","outcome"]})";

#undef COOPNAV_TIME
#undef COOPNAV_VECTOR3
#undef COOPNAV_QUATERNION

void time(telemetry::JsonWriter& j, std::string_view key, std::int64_t t_ns) {
  const std::int64_t t = t_ns < 0 ? 0 : t_ns;
  j.key(key).begin_object();
  j.key("sec").value(static_cast<long long>(t / 1'000'000'000));
  j.key("nsec").value(static_cast<long long>(t % 1'000'000'000));
  j.end_object();
}

void vector3(telemetry::JsonWriter& j, std::string_view key, double x, double y, double z) {
  j.key(key).begin_object().key("x").value(x).key("y").value(y).key("z").value(z).end_object();
}

void quaternion(telemetry::JsonWriter& j, std::string_view key, const Eigen::Quaterniond& q) {
  j.key(key).begin_object().key("x").value(q.x()).key("y").value(q.y()).key("z").value(q.z());
  j.key("w").value(q.w()).end_object();
}

Eigen::Quaterniond yaw_quaternion(double yaw_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()));
}

void transform(telemetry::JsonWriter& j, std::int64_t t_ns, std::string_view parent, std::string_view child,
               const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  j.begin_object();
  time(j, "timestamp", t_ns);
  j.key("parent_frame_id").value(parent).key("child_frame_id").value(child);
  vector3(j, "translation", p.x(), p.y(), p.z());
  quaternion(j, "rotation", q);
  j.end_object();
}

const char* follower_name(navigation::FollowerMode m) noexcept {
  switch (m) {
    case navigation::FollowerMode::kFollowing: return "following";
    case navigation::FollowerMode::kRepositioning: return "repositioning";
    case navigation::FollowerMode::kBlocked: return "blocked";
  }
  return "following";
}

const char* outcome_name(loop::MissionOutcome o) noexcept {
  switch (o) {
    case loop::MissionOutcome::kRunning: return "running";
    case loop::MissionOutcome::kCompleted: return "completed";
    case loop::MissionOutcome::kAborted: return "aborted";
  }
  return "running";
}

}  // namespace

std::string_view schema_name(Schema s) noexcept {
  switch (s) {
    case Schema::kPoseInFrame: return "foxglove.PoseInFrame";
    case Schema::kFrameTransforms: return "foxglove.FrameTransforms";
    case Schema::kState: return "coopnav.State";
    case Schema::kLog: return "foxglove.Log";
  }
  return "";
}

std::string_view schema_text(Schema s) noexcept {
  switch (s) {
    case Schema::kPoseInFrame: return kPoseInFrame;
    case Schema::kFrameTransforms: return kFrameTransforms;
    case Schema::kState: return kState;
    case Schema::kLog: return kLog;
  }
  return "";
}

std::string pose_in_frame_json(std::int64_t t_ns, std::string_view frame_id, const Pose2D& pose) {
  telemetry::JsonWriter j;
  j.begin_object();
  time(j, "timestamp", t_ns);
  j.key("frame_id").value(frame_id);
  j.key("pose").begin_object();
  vector3(j, "position", pose.x_m, pose.y_m, 0.0);
  quaternion(j, "orientation", yaw_quaternion(pose.yaw_rad));
  j.end_object().end_object();
  return j.str();
}

std::string frame_transforms_json(const loop::CycleSnapshot& s, const pose::PanTiltMount& mount) {
  telemetry::JsonWriter j;
  j.begin_object().key("transforms").begin_array();
  transform(j, s.t_ns, "world", "robot", Eigen::Vector3d(s.robot.x_m, s.robot.y_m, 0.0),
            yaw_quaternion(s.robot.yaw_rad));
  const Eigen::Isometry3d head = pose::T_robot_pan_tilt(mount, s.pan_rad, s.tilt_rad);
  transform(j, s.t_ns, "robot", "pan_tilt", head.translation(), Eigen::Quaterniond(head.linear()));
  transform(j, s.t_ns, "world", "humanoid", Eigen::Vector3d(s.humanoid.x_m, s.humanoid.y_m, 0.0),
            yaw_quaternion(s.humanoid.yaw_rad));
  j.end_array().end_object();
  return j.str();
}

std::string state_json(const loop::CycleSnapshot& s) {
  telemetry::JsonWriter j;
  j.begin_object();
  time(j, "timestamp", s.t_ns);
  j.key("cycle").value(static_cast<long long>(s.cycle));
  j.key("phase").value(navigation::phase_name(s.phase));
  j.key("follower").value(follower_name(s.follower));
  j.key("ir_command").value(ir::info(s.command).name);
  j.key("ir_connected").value(s.ir_connected);
  j.key("marker_seen_recently").value(s.marker_seen_recently);
  j.key("landmarks").value(s.landmarks);
  j.key("floor_lines").value(s.floor_lines);
  j.key("wheel_cmd_rad_s").begin_object().key("left").value(s.left_cmd_rad_s).key("right").value(s.right_cmd_rad_s);
  j.end_object();
  j.key("outcome").value(outcome_name(s.outcome));
  j.key("abort_reason").value(s.abort == loop::AbortReason::kNone ? "" : loop::to_string(s.abort));
  j.end_object();
  return j.str();
}

std::string log_json(std::int64_t t_ns, LogLevel level, std::string_view message) {
  telemetry::JsonWriter j;
  j.begin_object();
  time(j, "timestamp", t_ns);
  j.key("level").value(static_cast<int>(level));
  j.key("message").value(message).key("name").value("coopnav").key("file").value("").key("line").value(0);
  j.end_object();
  return j.str();
}

}  // namespace coopnav::live
