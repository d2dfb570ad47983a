// coopnav/live/mission_feed.hpp — a mission's channels (mission_channels.hpp)
// to an MCAP recording (`--record FILE.mcap`, telemetry::McapWriter) and to
// the live view (`--foxglove`, LiveServer), encoded once on a thread of their
// own: one encoding for both.
//
// Threads. push(), push_timing(), push_map() and log() are called on the
// runner's thread (the one that drains the loop's telemetry, never the loop
// thread): the first three copy into fixed rings and return (no wait, no
// allocation); the two CameraTaps are handed to the frame exchanges and run
// on the producers' threads (a capture thread, the simulator's world): every
// Options::camera_period_ns at most they copy the frame into a slot of their
// own if the feed has taken the last one (else it is skipped, counted). The
// feed thread wakes every 20 ms: it encodes each cycle's messages, writes
// them all to the recording and hands the live server every cycle at most
// Options::live_period_ns apart (the reduced rate), /map every
// map_period_ns, /loop/timing once a second of the run's clock, and the
// camera frames with the detections drawn in (the same detectors as the
// loop's, run again here on the tapped frame) as JPEG. A full ring drops and
// counts; the recording and the server never make the caller wait.
//
// A write that fails (a full disk) ends the recording: one line on stderr and
// an error on /log (to the live view; into the file too if it still takes
// it); the mission and the live view go on.
//
// Memory: the rings (about 0.6 MB), two camera slots of the cameras' size,
// allocated at construction; the writer's chunk buffers and the tracks (at
// most kMaxTrackPoints each) on the feed thread. log() takes a mutex and
// allocates: start-up, the end and rare events only. The constructor throws
// std::runtime_error naming the file it cannot write.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "coopnav/estimation/line_model.hpp"
#include "coopnav/live/live_server.hpp"
#include "coopnav/live/mission_channels.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/pose/pan_tilt_mount.hpp"
#include "coopnav/rt/frame_exchange.hpp"
#include "coopnav/shared/spsc_ring.hpp"
#include "coopnav/telemetry/mcap_writer.hpp"

namespace coopnav::live {

// Copies a frame now and then for the feed (the producer's side of one slot).
class CameraTap final : public rt::FrameTap {
 public:
  CameraTap(int rows, int cols, int cv_type, std::int64_t period_ns);
  void offer(const rt::CameraFrame& frame) noexcept override;

  // The feed thread: the frame waiting, if any (valid until release()).
  const cv::Mat* take(std::int64_t& stamp_ns) noexcept;
  void release() noexcept;
  std::uint64_t frames_taken() const noexcept { return copied_.load(std::memory_order_relaxed); }
  std::uint64_t frames_skipped() const noexcept { return skipped_.load(std::memory_order_relaxed); }

 private:
  cv::Mat slot_;
  std::int64_t stamp_ns_ = 0;
  std::int64_t period_ns_;
  std::int64_t last_ns_ = INT64_MIN;  // producer's
  std::atomic<int> state_{0};         // 0 empty, 1 full (the feed's until release)
  std::atomic<std::uint64_t> copied_{0}, skipped_{0};
};

struct FeedOptions {
  std::string record_path;  // "": no recording
  std::size_t chunk_bytes = 1 << 20;
  LiveServer* server = nullptr;   // not owned; null: no live view
  bool truth = false;             // the simulator: /truth/* and the true tracks
  pose::PanTiltMount pan_tilt{};  // for /tf's robot→pan_tilt
  double period_ms = 20.0;        // the loop's, for /loop/timing
  // The scene: the mission's ideal path (leg ends), the true floor lines (simulator).
  std::vector<Pose2D> ideal_path;
  std::vector<estimation::Line2D> true_lines;
  // The cameras (frames of these sizes are tapped); width 0: no such channel.
  int floor_width_px = 0, floor_height_px = 0;
  int marker_width_px = 0, marker_height_px = 0;
  // The floor lines' detector as the loop has it (floor_observer_config()).
  loop::FloorObserverConfig floor_detector{};
  std::int64_t camera_period_ns = 100'000'000;  // <= 10 Hz
  std::int64_t live_period_ns = 40'000'000;     // pose, /tf, /state to the live view: 25 Hz
  std::int64_t map_period_ns = 1'000'000'000;   // /map
  int jpeg_quality = 75;
};

struct FeedReport {
  std::uint64_t snapshots = 0;          // cycles encoded
  std::uint64_t snapshots_dropped = 0;  // ring full
  std::uint64_t messages = 0;           // recorded
  std::uint64_t bytes = 0;              // of the recording
  std::uint32_t chunks = 0;
  std::uint64_t images = 0;          // camera frames encoded
  std::uint64_t images_skipped = 0;  // tapped frames the feed was not ready for
  std::string error;                 // why the recording stopped early; empty when it did not
};

// The topics a feed with these options has, in Topic order (truth only with
// `truth`, a camera only with its size), and the live server's channel list
// for them (give it to the LiveServer the options then point to).
std::vector<Topic> feed_topics(const FeedOptions& options);
std::vector<ServerChannel> server_channels(const FeedOptions& options);

// The ideal path's corner points (pose_at_leg_start of every leg, and the end)
// of a configuration's mission; empty when it does not build.
std::vector<Pose2D> ideal_path_of(const loop::HostConfig& config);

class MissionFeed {
 public:
  static constexpr std::size_t kCapacity = 4096;
  static constexpr std::size_t kMaxTrackPoints = 4000;

  explicit MissionFeed(const FeedOptions& options);
  MissionFeed(const MissionFeed&) = delete;
  MissionFeed& operator=(const MissionFeed&) = delete;
  ~MissionFeed();  // finish()

  bool recording() const noexcept { return writer_.has_value(); }
  // For FrameExchange::set_tap (null when that camera has no channel).
  CameraTap* floor_tap() noexcept { return floor_tap_.get(); }
  CameraTap* marker_tap() noexcept { return marker_tap_.get(); }

  // The runner's thread. `true_*` (simulator) may be null.
  bool push(const loop::CycleSnapshot& s, const Pose2D* true_robot, const Pose2D* true_humanoid) noexcept;
  void push_timing(std::uint64_t cycle, std::int64_t t_ns, std::int64_t wall_ns, std::int64_t cpu_ns) noexcept;
  void push_map(const loop::MapSnapshot& map) noexcept;
  void log(std::int64_t t_ns, LogLevel level, const std::string& message);
  // The run's summary.json text, recorded as /run/summary when the feed finishes.
  void record_summary(std::int64_t t_ns, const std::string& summary_json);

  // Encodes what is queued, closes the recording (summary and footer), joins
  // the thread. Idempotent.
  FeedReport finish();

 private:
  struct Item {
    loop::CycleSnapshot s;
    Pose2D true_robot, true_humanoid;
    bool has_truth;
  };
  struct Timing {
    std::uint64_t cycle;
    std::int64_t t_ns, wall_ns, cpu_ns;
  };
  struct Note {
    std::int64_t t_ns;
    LogLevel level;
    std::string message;
  };
  struct Overlay;

  void run();
  void emit(Topic t, std::int64_t t_ns, const std::string& payload, bool live);
  void encode(const Item& item);
  void emit_map(std::int64_t t_ns);
  void emit_timing();
  void emit_camera(CameraTap& tap, Topic topic);
  void check_writer();

  FeedOptions options_;
  std::optional<telemetry::McapWriter> writer_;
  int channel_[kTopicCount] = {};       // the recording's channel id, -1 none
  int server_index_[kTopicCount] = {};  // the channel's index at the server, -1 none
  std::unique_ptr<SpscRing<Item, kCapacity>> ring_;
  std::unique_ptr<SpscRing<Timing, 1024>> timings_;
  std::unique_ptr<SpscRing<loop::MapSnapshot, 4>> maps_;
  std::unique_ptr<loop::MapSnapshot> map_;  // the last one (feed thread)
  bool have_map_ = false;
  std::unique_ptr<CameraTap> floor_tap_, marker_tap_;
  std::unique_ptr<Overlay> overlay_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;  // notes_, and the wake-up of the feed thread
  std::condition_variable wake_;
  std::vector<Note> notes_;
  Note summary_{};
  bool has_summary_ = false;
  // Feed thread.
  std::vector<Pose2D> robot_track_, humanoid_track_, true_robot_track_, true_humanoid_track_;
  std::vector<std::int64_t> wall_window_, cpu_window_;
  std::int64_t last_live_ns_ = INT64_MIN, last_map_ns_ = INT64_MIN, last_t_ns_ = 0, window_start_ns_ = INT64_MIN;
  std::uint64_t window_over_ = 0;
  loop::MissionOutcome last_outcome_ = loop::MissionOutcome::kRunning;
  FeedReport report_;
  bool failed_reported_ = false;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace coopnav::live
