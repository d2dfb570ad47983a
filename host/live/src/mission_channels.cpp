// The mission's channel messages and schemas; see mission_channels.hpp.
#include "coopnav/live/mission_channels.hpp"

#include <algorithm>
#include <cmath>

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

// The cycle's values exactly (shortest round-trip decimals): `coopnav replay` rebuilds trajectory.csv from them.
#define COOPNAV_POSE2D \
  R"({"type":"object","properties":{"x_m":{"type":"number"},"y_m":{"type":"number"},"yaw_rad":{"type":"number"}}})"
constexpr std::string_view kState =
    R"({"title":"coopnav.State","description":"The host loop's state after one cycle, docs/telemetry.md","type":"object",)"
    R"("properties":{"timestamp":)" COOPNAV_TIME R"(,"cycle":{"type":"integer","minimum":0},)"
    R"("phase":{"type":"string"},"follower":{"type":"string","enum":["following","repositioning","blocked"]},)"
    R"("ir_command":{"type":"string"},"ir_connected":{"type":"boolean"},"marker_seen_recently":{"type":"boolean"},)"
    R"("landmarks":{"type":"integer","minimum":0},"floor_lines":{"type":"integer","minimum":0},)"
    R"("wheel_cmd_rad_s":{"type":"object","properties":{"left":{"type":"number"},"right":{"type":"number"}}},)"
    R"("outcome":{"type":"string","enum":["running","completed","aborted"]},"abort_reason":{"type":"string"},)"
    R"("t_ns":{"type":"integer"},"robot":)" COOPNAV_POSE2D R"(,"humanoid":)" COOPNAV_POSE2D
    R"(,"humanoid_valid":{"type":"boolean"},"humanoid_filtered":)" COOPNAV_POSE2D
    R"(,"humanoid_filtered_valid":{"type":"boolean"},"pan_rad":{"type":"number"},"tilt_rad":{"type":"number"},)"
    R"("truth":{"type":"object","properties":{"robot":)" COOPNAV_POSE2D R"(,"humanoid":)" COOPNAV_POSE2D R"(}}},)"
    R"("required":["timestamp","cycle","phase","follower","ir_command","outcome"]})";

#define COOPNAV_COLOR \
  R"({"type":"object","properties":{"r":{"type":"number"},"g":{"type":"number"},"b":{"type":"number"},"a":{"type":"number"}},"required":["r","g","b","a"]})"
#define COOPNAV_POINT3 \
  R"({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}},"required":["x","y","z"]})"

constexpr std::string_view kSceneUpdate =
    R"({"title":"foxglove.SceneUpdate","description":"An update to the entities displayed in a 3D scene","type":"object",)"
    R"("properties":{"deletions":{"type":"array","items":{"type":"object","properties":{"timestamp":)" COOPNAV_TIME
    R"(,"type":{"type":"integer","enum":[0,1]},"id":{"type":"string"}},"required":["timestamp","type","id"]}},)"
    R"("entities":{"type":"array","items":{"type":"object","properties":{"timestamp":)" COOPNAV_TIME
    R"(,"frame_id":{"type":"string"},"id":{"type":"string"},)"
    R"("lifetime":{"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer","minimum":0,"maximum":999999999}}},)"
    R"("frame_locked":{"type":"boolean"},"metadata":{"type":"array","items":{"type":"object","properties":)"
    R"({"key":{"type":"string"},"value":{"type":"string"}},"required":["key","value"]}},)"
    R"("arrows":{"type":"array"},"cubes":{"type":"array"},"spheres":{"type":"array"},"cylinders":{"type":"array"},)"
    R"("lines":{"type":"array","items":{"type":"object","properties":{"type":{"type":"integer","enum":[0,1,2]},)"
    R"("pose":{"type":"object","properties":{"position":)" COOPNAV_VECTOR3 R"(,"orientation":)" COOPNAV_QUATERNION
    R"(}},"thickness":{"type":"number"},"scale_invariant":{"type":"boolean"},"points":{"type":"array","items":)" COOPNAV_POINT3
    R"(},"color":)" COOPNAV_COLOR R"(,"colors":{"type":"array","items":)" COOPNAV_COLOR
    R"(},"indices":{"type":"array","items":{"type":"integer","minimum":0}}},)"
    R"("required":["type","pose","thickness","scale_invariant","points","color","colors","indices"]}},)"
    R"("triangles":{"type":"array"},"texts":{"type":"array"},"models":{"type":"array"}},)"
    R"("required":["timestamp","frame_id","id","lifetime","frame_locked","metadata","arrows","cubes","spheres",)"
    R"("cylinders","lines","triangles","texts","models"]}}},"required":["deletions","entities"]})";

constexpr std::string_view kCompressedImage =
    R"({"title":"foxglove.CompressedImage","description":"A compressed image","type":"object","properties":{"timestamp":)" COOPNAV_TIME
    R"(,"frame_id":{"type":"string"},"data":{"type":"string","contentEncoding":"base64"},"format":{"type":"string"}},)"
    R"("required":["timestamp","frame_id","data","format"]})";

#define COOPNAV_PERCENTILES \
  R"({"type":"object","properties":{"p50":{"type":"number"},"p99":{"type":"number"},"max":{"type":"number"}},"required":["p50","p99","max"]})"
constexpr std::string_view kLoopTiming =
    R"({"title":"coopnav.LoopTiming","description":"The host loop's execution times over about a second of cycles, docs/live.md","type":"object",)"
    R"("properties":{"timestamp":)" COOPNAV_TIME
    R"(,"cycles":{"type":"integer","minimum":0},"period_ms":{"type":"number"},)"
    R"("exec_wall_us":)" COOPNAV_PERCENTILES R"(,"exec_cpu_us":)" COOPNAV_PERCENTILES
    R"(,"over_period":{"type":"integer","minimum":0},)"
    R"("live":{"type":"object","properties":{"clients":{"type":"integer","minimum":0},"messages_sent":{"type":"integer","minimum":0},)"
    R"("messages_dropped":{"type":"integer","minimum":0},"clients_dropped":{"type":"integer","minimum":0}}},)"
    R"("feed_cycles_dropped":{"type":"integer","minimum":0}},)"
    R"("required":["timestamp","cycles","period_ms","exec_wall_us","exec_cpu_us","over_period"]})";

constexpr std::string_view kRunSummary =
    R"({"title":"coopnav.RunSummary","description":"The run's summary.json (docs/telemetry.md), recorded once at the end","type":"object",)"
    R"("properties":{"command":{"type":"string"},"outcome":{"type":"string"}},"required":["command","outcome"]})";

#undef COOPNAV_PERCENTILES
#undef COOPNAV_COLOR
#undef COOPNAV_POINT3
#undef COOPNAV_POSE2D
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
    case Schema::kSceneUpdate: return "foxglove.SceneUpdate";
    case Schema::kCompressedImage: return "foxglove.CompressedImage";
    case Schema::kLoopTiming: return "coopnav.LoopTiming";
    case Schema::kRunSummary: return "coopnav.RunSummary";
  }
  return "";
}

std::string_view schema_text(Schema s) noexcept {
  switch (s) {
    case Schema::kPoseInFrame: return kPoseInFrame;
    case Schema::kFrameTransforms: return kFrameTransforms;
    case Schema::kState: return kState;
    case Schema::kLog: return kLog;
    case Schema::kSceneUpdate: return kSceneUpdate;
    case Schema::kCompressedImage: return kCompressedImage;
    case Schema::kLoopTiming: return kLoopTiming;
    case Schema::kRunSummary: return kRunSummary;
  }
  return "";
}

TopicSpec topic_spec(Topic t) noexcept {
  switch (t) {
    case Topic::kRobotPose: return {"/robot/pose", Schema::kPoseInFrame, false};
    case Topic::kHumanoidPose: return {"/humanoid/pose", Schema::kPoseInFrame, false};
    case Topic::kTf: return {"/tf", Schema::kFrameTransforms, false};
    case Topic::kState: return {"/state", Schema::kState, false};
    case Topic::kLog: return {"/log", Schema::kLog, false};
    case Topic::kMap: return {"/map", Schema::kSceneUpdate, false};
    case Topic::kLoopTiming: return {"/loop/timing", Schema::kLoopTiming, false};
    case Topic::kCameraFloor: return {"/camera/floor", Schema::kCompressedImage, false};
    case Topic::kCameraMarker: return {"/camera/marker", Schema::kCompressedImage, false};
    case Topic::kTruthRobotPose: return {"/truth/robot/pose", Schema::kPoseInFrame, true};
    case Topic::kTruthHumanoidPose: return {"/truth/humanoid/pose", Schema::kPoseInFrame, true};
    case Topic::kRunSummary: return {"/run/summary", Schema::kRunSummary, false};
  }
  return {"", Schema::kLog, false};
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

namespace {
void pose2d(telemetry::JsonWriter& j, std::string_view key, const Pose2D& p) {
  j.key(key).begin_object().key("x_m").value(p.x_m).key("y_m").value(p.y_m).key("yaw_rad").value(p.yaw_rad);
  j.end_object();
}
}  // namespace

std::string state_json(const loop::CycleSnapshot& s, const Pose2D* true_robot, const Pose2D* true_humanoid) {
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
  j.key("t_ns").value(static_cast<long long>(s.t_ns));
  pose2d(j, "robot", s.robot);
  pose2d(j, "humanoid", s.humanoid);
  j.key("humanoid_valid").value(s.humanoid_valid);
  pose2d(j, "humanoid_filtered", s.humanoid_filtered);
  j.key("humanoid_filtered_valid").value(s.humanoid_filtered_valid);
  j.key("pan_rad").value(s.pan_rad).key("tilt_rad").value(s.tilt_rad);
  if (true_robot != nullptr && true_humanoid != nullptr) {
    j.key("truth").begin_object();
    pose2d(j, "robot", *true_robot);
    pose2d(j, "humanoid", *true_humanoid);
    j.end_object();
  }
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

namespace coopnav::live {

namespace {

std::string base64(const std::uint8_t* d, std::size_t n) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < n; i += 3) {
    const std::uint32_t v = (std::uint32_t{d[i]} << 16) | (std::uint32_t{d[i + 1]} << 8) | d[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i < n) {
    const std::uint32_t v = (std::uint32_t{d[i]} << 16) | (i + 1 < n ? std::uint32_t{d[i + 1]} << 8 : 0u);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += i + 1 < n ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

struct Rgba {
  double r, g, b, a;
};

void color(telemetry::JsonWriter& j, std::string_view key, const Rgba& c) {
  j.key(key).begin_object().key("r").value(c.r).key("g").value(c.g).key("b").value(c.b).key("a").value(c.a);
  j.end_object();
}

void point(telemetry::JsonWriter& j, double x, double y) {
  j.begin_object().key("x").value(x).key("y").value(y).key("z").value(0.0).end_object();
}

// A LinePrimitive: type 0 strip, 2 list; `points` as (x, y) pairs.
template <typename Points>
void line_primitive(telemetry::JsonWriter& j, int type, double thickness_px, const Rgba& c, const Points& emit) {
  j.begin_object().key("type").value(type);
  j.key("pose").begin_object();
  vector3(j, "position", 0.0, 0.0, 0.0);
  quaternion(j, "orientation", Eigen::Quaterniond::Identity());
  j.end_object();
  j.key("thickness").value(thickness_px).key("scale_invariant").value(true);
  j.key("points").begin_array();
  emit();
  j.end_array();
  color(j, "color", c);
  j.key("colors").begin_array().end_array().key("indices").begin_array().end_array();
  j.end_object();
}

// The part of the line x cos(a) + y sin(a) = rho inside the box (Liang-Barsky on a long segment).
bool clip_line(const estimation::Line2D& l, const MapView& v, double& x0, double& y0, double& x1, double& y1) {
  const double c = std::cos(l.alpha_rad), s = std::sin(l.alpha_rad);
  const double px = l.rho_m * c, py = l.rho_m * s, dx = -s, dy = c;
  double t0 = -1e4, t1 = 1e4;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {px - v.x_min, v.x_max - px, py - v.y_min, v.y_max - py};
  for (int k = 0; k < 4; ++k) {
    if (std::abs(p[k]) < 1e-12) {
      if (q[k] < 0) return false;
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0)
      t0 = std::max(t0, r);
    else
      t1 = std::min(t1, r);
  }
  if (t0 > t1) return false;
  x0 = px + t0 * dx;
  y0 = py + t0 * dy;
  x1 = px + t1 * dx;
  y1 = py + t1 * dy;
  return true;
}

void begin_entity(telemetry::JsonWriter& j, std::int64_t t_ns, std::string_view id) {
  j.begin_object();
  time(j, "timestamp", t_ns);
  j.key("frame_id").value("world").key("id").value(id);
  j.key("lifetime").begin_object().key("sec").value(0).key("nsec").value(0).end_object();
  j.key("frame_locked").value(false).key("metadata").begin_array().end_array();
  for (const char* k : {"arrows", "cubes", "spheres", "cylinders"}) j.key(k).begin_array().end_array();
  j.key("lines").begin_array();
}

void end_entity(telemetry::JsonWriter& j) {
  j.end_array();
  for (const char* k : {"triangles", "texts", "models"}) j.key(k).begin_array().end_array();
  j.end_object();
}

void track_entity(telemetry::JsonWriter& j, std::int64_t t_ns, std::string_view id, const std::vector<Pose2D>* track,
                  const Rgba& c, double thickness) {
  begin_entity(j, t_ns, id);
  if (track != nullptr && track->size() >= 2) {
    line_primitive(j, 0, thickness, c, [&] {
      for (const Pose2D& p : *track) {
        if (std::isfinite(p.x_m) && std::isfinite(p.y_m)) point(j, p.x_m, p.y_m);
      }
    });
  }
  end_entity(j);
}

}  // namespace

std::string compressed_image_json(std::int64_t t_ns, std::string_view frame_id, const std::uint8_t* data,
                                  std::size_t size) {
  telemetry::JsonWriter j;
  j.begin_object();
  time(j, "timestamp", t_ns);
  j.key("frame_id").value(frame_id).key("data").value(base64(data, size)).key("format").value("jpeg");
  j.end_object();
  return j.str();
}

std::string scene_update_json(const MapView& v) {
  telemetry::JsonWriter j;
  j.begin_object().key("deletions").begin_array().end_array().key("entities").begin_array();
  // Landmarks: each line, and its rho +- 2 sigma fainter.
  begin_entity(j, v.t_ns, "landmarks");
  if (v.map != nullptr && v.map->count > 0) {
    const int n = std::min(v.map->count, estimation::kMaxLandmarks);
    line_primitive(j, 2, 3.0, {0.85, 0.1, 0.1, 1.0}, [&] {
      for (int i = 0; i < n; ++i) {
        double x0, y0, x1, y1;
        if (clip_line(v.map->lines[static_cast<std::size_t>(i)], v, x0, y0, x1, y1)) {
          point(j, x0, y0);
          point(j, x1, y1);
        }
      }
    });
    line_primitive(j, 2, 1.0, {0.85, 0.1, 0.1, 0.45}, [&] {
      for (int i = 0; i < n; ++i) {
        const estimation::Line2D& l = v.map->lines[static_cast<std::size_t>(i)];
        const double var = v.map->covariance[static_cast<std::size_t>(i)][0];
        const double sigma = std::isfinite(var) && var > 0 ? std::sqrt(var) : 0.0;
        for (const double sign : {-2.0, 2.0}) {
          double x0, y0, x1, y1;
          if (clip_line({l.rho_m + sign * sigma, l.alpha_rad}, v, x0, y0, x1, y1)) {
            point(j, x0, y0);
            point(j, x1, y1);
          }
        }
      }
    });
  }
  end_entity(j);
  if (v.true_lines != nullptr) {
    begin_entity(j, v.t_ns, "true_lines");
    line_primitive(j, 2, 1.5, {0.55, 0.45, 0.3, 0.6}, [&] {
      for (const estimation::Line2D& l : *v.true_lines) {
        double x0, y0, x1, y1;
        if (clip_line(l, v, x0, y0, x1, y1)) {
          point(j, x0, y0);
          point(j, x1, y1);
        }
      }
    });
    end_entity(j);
  }
  track_entity(j, v.t_ns, "ideal_path", v.ideal_path, {0.1, 0.7, 0.2, 1.0}, 3.0);
  track_entity(j, v.t_ns, "robot_track", v.robot_track, {0.9, 0.15, 0.15, 1.0}, 2.0);
  track_entity(j, v.t_ns, "humanoid_track", v.humanoid_track, {0.15, 0.3, 0.95, 1.0}, 2.0);
  if (v.true_robot_track != nullptr)
    track_entity(j, v.t_ns, "true_robot_track", v.true_robot_track, {0.6, 0.1, 0.1, 0.5}, 5.0);
  if (v.true_humanoid_track != nullptr)
    track_entity(j, v.t_ns, "true_humanoid_track", v.true_humanoid_track, {0.1, 0.2, 0.6, 0.5}, 5.0);
  j.end_array().end_object();
  return j.str();
}

std::string loop_timing_json(const LoopTimingWindow& w) {
  telemetry::JsonWriter j;
  j.begin_object();
  time(j, "timestamp", w.t_ns);
  j.key("cycles").value(static_cast<long long>(w.cycles)).key("period_ms").value(w.period_ms);
  j.key("exec_wall_us").begin_object().key("p50").value(w.wall_p50_us).key("p99").value(w.wall_p99_us);
  j.key("max").value(w.wall_max_us).end_object();
  j.key("exec_cpu_us").begin_object().key("p50").value(w.cpu_p50_us).key("p99").value(w.cpu_p99_us);
  j.key("max").value(w.cpu_max_us).end_object();
  j.key("over_period").value(static_cast<long long>(w.over_period));
  j.key("live").begin_object().key("clients").value(static_cast<long long>(w.live_clients));
  j.key("messages_sent").value(static_cast<long long>(w.live_messages_sent));
  j.key("messages_dropped").value(static_cast<long long>(w.live_messages_dropped));
  j.key("clients_dropped").value(static_cast<long long>(w.live_clients_dropped)).end_object();
  j.key("feed_cycles_dropped").value(static_cast<long long>(w.feed_cycles_dropped));
  j.end_object();
  return j.str();
}

}  // namespace coopnav::live
