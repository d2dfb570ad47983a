// The MCAP recorder thread; see mission_recorder.hpp.
#include "coopnav/live/mission_recorder.hpp"

#include <chrono>
#include <cstdio>

namespace coopnav::live {

namespace {

telemetry::McapWriter::Options writer_options(const RecorderOptions& o) {
  telemetry::McapWriter::Options w;
  w.chunk_bytes = o.chunk_bytes;
  w.library = "coopnav";
  return w;
}

}  // namespace

MissionRecorder::MissionRecorder(const RecorderOptions& options)
    : options_(options),
      writer_(options.path, writer_options(options)),
      ring_(std::make_unique<SpscRing<Item, kCapacity>>()) {
  std::uint16_t schema[kSchemaCount];
  for (int i = 0; i < kSchemaCount; ++i) {
    const auto s = static_cast<Schema>(i);
    schema[i] = writer_.add_schema(schema_name(s), "jsonschema", schema_text(s));
  }
  const auto id = [&](Schema s) { return schema[static_cast<int>(s)]; };
  robot_pose_ = writer_.add_channel(id(Schema::kPoseInFrame), "/robot/pose", "json");
  humanoid_pose_ = writer_.add_channel(id(Schema::kPoseInFrame), "/humanoid/pose", "json");
  tf_ = writer_.add_channel(id(Schema::kFrameTransforms), "/tf", "json");
  state_ = writer_.add_channel(id(Schema::kState), "/state", "json");
  log_ = writer_.add_channel(id(Schema::kLog), "/log", "json");
  if (options.truth) {
    true_robot_ = writer_.add_channel(id(Schema::kPoseInFrame), "/truth/robot/pose", "json");
    true_humanoid_ = writer_.add_channel(id(Schema::kPoseInFrame), "/truth/humanoid/pose", "json");
  }
  if (!writer_.ok()) throw std::runtime_error(writer_.error());
  thread_ = std::thread([this] { run(); });
}

MissionRecorder::~MissionRecorder() { finish(); }

bool MissionRecorder::push(const loop::CycleSnapshot& s, const Pose2D* true_robot,
                           const Pose2D* true_humanoid) noexcept {
  Item item{s, {}, {}, false};
  if (true_robot != nullptr && true_humanoid != nullptr) {
    item.true_robot = *true_robot;
    item.true_humanoid = *true_humanoid;
    item.has_truth = true;
  }
  return ring_->push(item);
}

void MissionRecorder::log(std::int64_t t_ns, LogLevel level, const std::string& message) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    notes_.push_back({t_ns, level, message});
  }
  wake_.notify_one();
}

void MissionRecorder::write_note(const Note& n) {
  writer_.write(log_, static_cast<std::uint64_t>(n.t_ns < 0 ? 0 : n.t_ns), log_json(n.t_ns, n.level, n.message));
}

void MissionRecorder::record(const Item& item) {
  const loop::CycleSnapshot& s = item.s;
  const auto t = static_cast<std::uint64_t>(s.t_ns < 0 ? 0 : s.t_ns);
  writer_.write(robot_pose_, t, pose_in_frame_json(s.t_ns, "world", s.robot));
  if (s.humanoid_valid) writer_.write(humanoid_pose_, t, pose_in_frame_json(s.t_ns, "world", s.humanoid));
  writer_.write(tf_, t, frame_transforms_json(s, options_.pan_tilt));
  writer_.write(state_, t, state_json(s));
  if (item.has_truth && options_.truth) {
    writer_.write(true_robot_, t, pose_in_frame_json(s.t_ns, "world", item.true_robot));
    writer_.write(true_humanoid_, t, pose_in_frame_json(s.t_ns, "world", item.true_humanoid));
  }
  ++report_.snapshots;
}

void MissionRecorder::run() {
  Item item{};
  std::vector<Note> notes;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(20),
                     [this] { return stop_.load() || !notes_.empty() || ring_->size() >= kCapacity / 4; });
      notes.swap(notes_);
    }
    const bool stopping = stop_.load();
    while (ring_->pop(item)) {
      if (writer_.ok()) record(item);
    }
    for (const Note& n : notes) {
      if (writer_.ok()) write_note(n);
    }
    notes.clear();
    if (!writer_.ok() && !failed_reported_) {
      failed_reported_ = true;
      std::fprintf(stderr, "coopnav: recording stopped: %s (the mission goes on)\n", writer_.error().c_str());
    }
    if (stopping) break;
  }
}

RecorderReport MissionRecorder::finish() {
  if (finished_) return report_;
  finished_ = true;
  stop_.store(true);
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  writer_.finish();
  report_.snapshots_dropped = ring_->dropped();
  report_.messages = writer_.messages();
  report_.bytes = writer_.bytes_written();
  report_.chunks = writer_.chunks();
  report_.error = writer_.error();
  return report_;
}

}  // namespace coopnav::live
