// The feed thread: one encoding for the recording and the live view; see mission_feed.hpp.
#include "coopnav/live/mission_feed.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/vision/hough.hpp"
#include "coopnav/vision/rhombus_detector.hpp"
#include "coopnav/vision/threshold.hpp"

namespace coopnav::live {

// ---------------------------------------------------------------- CameraTap

CameraTap::CameraTap(int rows, int cols, int cv_type, std::int64_t period_ns) : period_ns_(period_ns) {
  slot_.create(rows, cols, cv_type);
}

void CameraTap::offer(const rt::CameraFrame& frame) noexcept {
  if (last_ns_ != INT64_MIN && frame.stamp_ns - last_ns_ < period_ns_) return;
  if (state_.load(std::memory_order_acquire) != 0 || frame.image.size() != slot_.size() ||
      frame.image.type() != slot_.type()) {
    skipped_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  last_ns_ = frame.stamp_ns;
  frame.image.copyTo(slot_);  // same size and type: no allocation
  stamp_ns_ = frame.stamp_ns;
  copied_.fetch_add(1, std::memory_order_relaxed);
  state_.store(1, std::memory_order_release);
}

const cv::Mat* CameraTap::take(std::int64_t& stamp_ns) noexcept {
  if (state_.load(std::memory_order_acquire) != 1) return nullptr;
  stamp_ns = stamp_ns_;
  return &slot_;
}

void CameraTap::release() noexcept { state_.store(0, std::memory_order_release); }

// ---------------------------------------------------------------- overlays

// The detections drawn into the tapped frames: the loop's detectors run again
// here (threshold + Hough on the floor frame as it comes, the rhombus detector
// on the marker frame).
struct MissionFeed::Overlay {
  std::optional<vision::HoughDetector> hough;
  vision::ThresholdConfig threshold;
  cv::Mat binary, floor_bgr, marker_bgr;
  vision::RhombusDetector rhombus;
  vision::HoughLines lines{};
  std::vector<std::uint8_t> jpeg;
  std::vector<int> params;
};

namespace {

void draw_hough_line(cv::Mat& img, double rho, double theta, const cv::Scalar& c) {
  const double a = std::cos(theta), b = std::sin(theta);
  const double x0 = a * rho, y0 = b * rho, L = 4.0 * (img.cols + img.rows);
  cv::Point p1(cvRound(x0 - L * b), cvRound(y0 + L * a)), p2(cvRound(x0 + L * b), cvRound(y0 - L * a));
  if (cv::clipLine(img.size(), p1, p2)) cv::line(img, p1, p2, c, 1, cv::LINE_AA);
}

void append_track(std::vector<Pose2D>& track, const Pose2D& p, std::size_t max_points) {
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m)) return;
  if (!track.empty() && std::hypot(p.x_m - track.back().x_m, p.y_m - track.back().y_m) < 0.02) return;
  if (track.size() >= max_points) {
    // Keep every other point: the track stays within bounds, coarser.
    std::size_t k = 0;
    for (std::size_t i = 0; i < track.size(); i += 2) track[k++] = track[i];
    track.resize(k);
  }
  track.push_back(p);
}

double percentile_us(std::vector<std::int64_t>& v, double q) {
  if (v.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(
      std::min<double>(static_cast<double>(v.size() - 1), std::ceil(q * static_cast<double>(v.size())) - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]) * 1e-3;
}

}  // namespace

// ---------------------------------------------------------------- MissionFeed

MissionFeed::MissionFeed(const FeedOptions& options)
    : options_(options),
      ring_(std::make_unique<SpscRing<Item, kCapacity>>()),
      timings_(std::make_unique<SpscRing<Timing, 1024>>()),
      maps_(std::make_unique<SpscRing<loop::MapSnapshot, 4>>()),
      map_(std::make_unique<loop::MapSnapshot>()),
      overlay_(std::make_unique<Overlay>()) {
  for (int& i : server_index_) i = -1;
  for (int& i : channel_) i = -1;
  const std::vector<Topic> topics = feed_topics(options);
  for (std::size_t k = 0; k < topics.size(); ++k) server_index_[static_cast<int>(topics[k])] = static_cast<int>(k);
  if (!options.record_path.empty()) {
    telemetry::McapWriter::Options w;
    w.chunk_bytes = options.chunk_bytes;
    w.library = "coopnav";
    writer_.emplace(options.record_path, w);
    std::uint16_t schema[kSchemaCount];
    for (int i = 0; i < kSchemaCount; ++i) {
      const auto s = static_cast<Schema>(i);
      schema[i] = writer_->add_schema(schema_name(s), "jsonschema", schema_text(s));
    }
    for (const Topic topic : topics) {
      const TopicSpec t = topic_spec(topic);
      channel_[static_cast<int>(topic)] = writer_->add_channel(schema[static_cast<int>(t.schema)], t.topic, "json");
    }
    if (!writer_->ok()) throw std::runtime_error(writer_->error());
  }
  if (options.floor_width_px > 0) {
    floor_tap_ =
        std::make_unique<CameraTap>(options.floor_height_px, options.floor_width_px, CV_8UC1, options.camera_period_ns);
    loop::FloorObserverConfig f = options.floor_detector;
    f.width_px = options.floor_width_px;
    f.height_px = options.floor_height_px;
    f.decimation = 1;
    overlay_->hough.emplace(loop::floor_hough_config(f));
    overlay_->threshold.threshold = f.threshold;
    overlay_->binary.create(f.height_px, f.width_px, CV_8UC1);
  }
  if (options.marker_width_px > 0) {
    marker_tap_ = std::make_unique<CameraTap>(options.marker_height_px, options.marker_width_px, CV_8UC3,
                                              options.camera_period_ns);
  }
  overlay_->params = {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality};
  wall_window_.reserve(256);
  cpu_window_.reserve(256);
  thread_ = std::thread([this] { run(); });
}

MissionFeed::~MissionFeed() { finish(); }

bool MissionFeed::push(const loop::CycleSnapshot& s, const Pose2D* true_robot, const Pose2D* true_humanoid) noexcept {
  Item item{s, {}, {}, false};
  if (true_robot != nullptr && true_humanoid != nullptr) {
    item.true_robot = *true_robot;
    item.true_humanoid = *true_humanoid;
    item.has_truth = true;
  }
  return ring_->push(item);
}

void MissionFeed::push_timing(std::uint64_t cycle, std::int64_t t_ns, std::int64_t wall_ns,
                              std::int64_t cpu_ns) noexcept {
  timings_->push({cycle, t_ns, wall_ns, cpu_ns});
}

void MissionFeed::push_map(const loop::MapSnapshot& map) noexcept { maps_->push(map); }

void MissionFeed::record_summary(std::int64_t t_ns, const std::string& summary_json) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    summary_ = {t_ns, LogLevel::kInfo, summary_json};
    has_summary_ = true;
  }
  wake_.notify_one();
}

void MissionFeed::log(std::int64_t t_ns, LogLevel level, const std::string& message) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    notes_.push_back({t_ns, level, message});
  }
  wake_.notify_one();
}

void MissionFeed::emit(Topic t, std::int64_t t_ns, const std::string& payload, bool live) {
  const auto i = static_cast<int>(t);
  const auto time = static_cast<std::uint64_t>(t_ns < 0 ? 0 : t_ns);
  if (writer_ && writer_->ok() && channel_[i] >= 0) {
    writer_->write(static_cast<std::uint16_t>(channel_[i]), time, payload);
  }
  if (live && options_.server != nullptr && server_index_[i] >= 0)
    options_.server->publish(static_cast<std::size_t>(server_index_[i]), time, payload);
}

void MissionFeed::encode(const Item& item) {
  const loop::CycleSnapshot& s = item.s;
  last_t_ns_ = s.t_ns;
  const bool live =
      options_.server != nullptr &&
      (last_live_ns_ == INT64_MIN || s.t_ns - last_live_ns_ >= options_.live_period_ns || s.outcome != last_outcome_);
  if (live) last_live_ns_ = s.t_ns;
  last_outcome_ = s.outcome;
  if (writer_ || live) {
    emit(Topic::kRobotPose, s.t_ns, pose_in_frame_json(s.t_ns, "world", s.robot), live);
    if (s.humanoid_valid) emit(Topic::kHumanoidPose, s.t_ns, pose_in_frame_json(s.t_ns, "world", s.humanoid), live);
    emit(Topic::kTf, s.t_ns, frame_transforms_json(s, options_.pan_tilt), live);
    emit(Topic::kState, s.t_ns, item.has_truth ? state_json(s, &item.true_robot, &item.true_humanoid) : state_json(s),
         live);
    if (item.has_truth && options_.truth) {
      emit(Topic::kTruthRobotPose, s.t_ns, pose_in_frame_json(s.t_ns, "world", item.true_robot), live);
      emit(Topic::kTruthHumanoidPose, s.t_ns, pose_in_frame_json(s.t_ns, "world", item.true_humanoid), live);
    }
  }
  append_track(robot_track_, s.robot, kMaxTrackPoints);
  if (s.humanoid_valid) append_track(humanoid_track_, s.humanoid, kMaxTrackPoints);
  if (item.has_truth) {
    append_track(true_robot_track_, item.true_robot, kMaxTrackPoints);
    append_track(true_humanoid_track_, item.true_humanoid, kMaxTrackPoints);
  }
  ++report_.snapshots;
  if (last_map_ns_ == INT64_MIN || s.t_ns - last_map_ns_ >= options_.map_period_ns ||
      (s.outcome != loop::MissionOutcome::kRunning && s.t_ns - last_map_ns_ >= options_.map_period_ns / 4)) {
    last_map_ns_ = s.t_ns;
    emit_map(s.t_ns);
  }
}

void MissionFeed::emit_map(std::int64_t t_ns) {
  MapView v;
  v.t_ns = t_ns;
  v.map = have_map_ ? map_.get() : nullptr;
  v.ideal_path = &options_.ideal_path;
  v.robot_track = &robot_track_;
  v.humanoid_track = &humanoid_track_;
  if (options_.truth) {
    v.true_lines = &options_.true_lines;
    v.true_robot_track = &true_robot_track_;
    v.true_humanoid_track = &true_humanoid_track_;
  }
  // The box: the ideal path and the tracks, 1.5 m around.
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool any = false;
  for (const std::vector<Pose2D>* t :
       {&options_.ideal_path, &robot_track_, &true_robot_track_, &true_humanoid_track_}) {
    for (const Pose2D& p : *t) {
      if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || std::abs(p.x_m) > 1e3 || std::abs(p.y_m) > 1e3) continue;
      x0 = any ? std::min(x0, p.x_m) : p.x_m;
      x1 = any ? std::max(x1, p.x_m) : p.x_m;
      y0 = any ? std::min(y0, p.y_m) : p.y_m;
      y1 = any ? std::max(y1, p.y_m) : p.y_m;
      any = true;
    }
  }
  v.x_min = x0 - 1.5;
  v.x_max = x1 + 1.5;
  v.y_min = y0 - 1.5;
  v.y_max = y1 + 1.5;
  const bool live = options_.server != nullptr && server_index_[static_cast<int>(Topic::kMap)] >= 0 &&
                    options_.server->subscribed(static_cast<std::size_t>(server_index_[static_cast<int>(Topic::kMap)]));
  if (!writer_ && !live) return;
  emit(Topic::kMap, t_ns, scene_update_json(v), live);
}

void MissionFeed::emit_timing() {
  LoopTimingWindow w;
  w.t_ns = last_t_ns_;
  w.cycles = wall_window_.size();
  w.period_ms = options_.period_ms;
  w.wall_p50_us = percentile_us(wall_window_, 0.50);
  w.wall_p99_us = percentile_us(wall_window_, 0.99);
  w.wall_max_us = wall_window_.empty()
                      ? 0.0
                      : static_cast<double>(*std::max_element(wall_window_.begin(), wall_window_.end())) * 1e-3;
  w.cpu_p50_us = percentile_us(cpu_window_, 0.50);
  w.cpu_p99_us = percentile_us(cpu_window_, 0.99);
  w.cpu_max_us =
      cpu_window_.empty() ? 0.0 : static_cast<double>(*std::max_element(cpu_window_.begin(), cpu_window_.end())) * 1e-3;
  w.over_period = window_over_;
  if (options_.server != nullptr) {
    const LiveServerStats st = options_.server->stats();
    w.live_clients = st.clients_connected;
    w.live_messages_sent = st.messages_sent;
    w.live_messages_dropped = st.messages_dropped;
    w.live_clients_dropped = st.clients_dropped;
  }
  w.feed_cycles_dropped = ring_->dropped();
  emit(Topic::kLoopTiming, w.t_ns, loop_timing_json(w), true);
  wall_window_.clear();
  cpu_window_.clear();
  window_over_ = 0;
}

void MissionFeed::emit_camera(CameraTap& tap, Topic topic) {
  std::int64_t stamp = 0;
  const cv::Mat* frame = tap.take(stamp);
  if (frame == nullptr) return;
  const bool live = options_.server != nullptr && server_index_[static_cast<int>(topic)] >= 0 &&
                    options_.server->subscribed(static_cast<std::size_t>(server_index_[static_cast<int>(topic)]));
  if (!writer_ && !live) {
    tap.release();
    return;
  }
  Overlay& o = *overlay_;
  cv::Mat* out = nullptr;
  std::string_view frame_id;
  if (topic == Topic::kCameraFloor) {
    cv::cvtColor(*frame, o.floor_bgr, cv::COLOR_GRAY2BGR);
    if (o.hough && vision::binarize(*frame, o.threshold, o.binary) == vision::ThresholdStatus::kOk &&
        o.hough->detect(o.binary, o.lines) == vision::HoughStatus::kOk) {
      for (const vision::HoughLine& l : o.lines.lines)
        draw_hough_line(o.floor_bgr, l.rho_px, l.theta_rad, cv::Scalar(0, 215, 255));
    }
    out = &o.floor_bgr;
    frame_id = "floor_camera";
  } else {
    frame->copyTo(o.marker_bgr);
    vision::RhombusDetection d;
    if (o.rhombus.detect(o.marker_bgr, d) == vision::RhombusStatus::kFound) {
      std::vector<cv::Point> poly;
      for (const Eigen::Vector2d& v : d.vertices_px) poly.emplace_back(cvRound(v.x()), cvRound(v.y()));
      cv::polylines(o.marker_bgr, poly, true, cv::Scalar(0, 220, 0), 1, cv::LINE_AA);
      for (const cv::Point& p : poly) cv::circle(o.marker_bgr, p, 3, cv::Scalar(0, 0, 255), -1, cv::LINE_AA);
    }
    out = &o.marker_bgr;
    frame_id = "marker_camera";
  }
  tap.release();
  o.jpeg.clear();
  if (!cv::imencode(".jpg", *out, o.jpeg, o.params)) return;
  ++report_.images;
  emit(topic, stamp, compressed_image_json(stamp, frame_id, o.jpeg.data(), o.jpeg.size()), live);
}

void MissionFeed::check_writer() {
  if (!writer_ || writer_->ok() || failed_reported_) return;
  failed_reported_ = true;
  const std::string line = "recording stopped: " + writer_->error() + " (the mission goes on)";
  std::fprintf(stderr, "coopnav: %s\n", line.c_str());
  emit(Topic::kLog, last_t_ns_, log_json(last_t_ns_, LogLevel::kError, line), true);
}

void MissionFeed::run() {
  Item item{};
  Timing timing{};
  std::vector<Note> notes;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait_for(lock, std::chrono::milliseconds(20),
                     [this] { return stop_.load() || !notes_.empty() || ring_->size() >= kCapacity / 4; });
      notes.swap(notes_);
    }
    const bool stopping = stop_.load();
    while (maps_->pop(*map_)) have_map_ = true;
    while (timings_->pop(timing)) {
      if (window_start_ns_ == INT64_MIN) window_start_ns_ = timing.t_ns;
      wall_window_.push_back(timing.wall_ns);
      cpu_window_.push_back(timing.cpu_ns);
      if (static_cast<double>(timing.wall_ns) > options_.period_ms * 1e6) ++window_over_;
      if (timing.t_ns - window_start_ns_ >= 1'000'000'000) {
        last_t_ns_ = std::max(last_t_ns_, timing.t_ns);
        emit_timing();
        window_start_ns_ = timing.t_ns;
      }
    }
    while (ring_->pop(item)) encode(item);
    for (const Note& n : notes) emit(Topic::kLog, n.t_ns, log_json(n.t_ns, n.level, n.message), true);
    notes.clear();
    if (floor_tap_) emit_camera(*floor_tap_, Topic::kCameraFloor);
    if (marker_tap_) emit_camera(*marker_tap_, Topic::kCameraMarker);
    check_writer();
    if (stopping) break;
  }
}

FeedReport MissionFeed::finish() {
  if (finished_) return report_;
  finished_ = true;
  stop_.store(true);
  wake_.notify_one();
  if (thread_.joinable()) thread_.join();
  if (has_summary_) emit(Topic::kRunSummary, summary_.t_ns, summary_.message, false);
  report_.snapshots_dropped = ring_->dropped();
  if (floor_tap_) report_.images_skipped += floor_tap_->frames_skipped();
  if (marker_tap_) report_.images_skipped += marker_tap_->frames_skipped();
  if (writer_) {
    writer_->finish();
    report_.messages = writer_->messages();
    report_.bytes = writer_->bytes_written();
    report_.chunks = writer_->chunks();
    report_.error = writer_->error();
  }
  return report_;
}

std::vector<Topic> feed_topics(const FeedOptions& options) {
  std::vector<Topic> topics;
  for (int i = 0; i < kTopicCount; ++i) {
    const auto topic = static_cast<Topic>(i);
    if (topic_spec(topic).truth_only && !options.truth) continue;
    if (topic == Topic::kCameraFloor && options.floor_width_px <= 0) continue;
    if (topic == Topic::kCameraMarker && options.marker_width_px <= 0) continue;
    if (topic == Topic::kRunSummary && options.record_path.empty()) continue;
    topics.push_back(topic);
  }
  return topics;
}

std::vector<ServerChannel> server_channels(const FeedOptions& options) {
  std::vector<ServerChannel> channels;
  for (const Topic topic : feed_topics(options)) {
    const TopicSpec t = topic_spec(topic);
    channels.push_back({std::string(t.topic), std::string(schema_name(t.schema)), std::string(schema_text(t.schema))});
  }
  return channels;
}

std::vector<Pose2D> ideal_path_of(const loop::HostConfig& config) {
  navigation::MissionPath path;
  std::vector<Pose2D> out;
  if (config.mission.legs.empty() ||
      !path.build(config.mission.humanoid_start, config.mission.legs.data(), config.mission.legs.size()))
    return out;
  for (std::size_t i = 0; i <= path.leg_count(); ++i) out.push_back(path.pose_at_leg_start(i));
  return out;
}

}  // namespace coopnav::live
