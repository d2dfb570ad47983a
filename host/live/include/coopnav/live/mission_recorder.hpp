// coopnav/live/mission_recorder.hpp — `--record FILE.mcap`: a mission's
// channels (mission_channels.hpp) written to an MCAP file
// (telemetry::McapWriter) on a thread of its own.
//
// Threads. push() and log() are called on the runner's thread (the one that
// drains the loop's telemetry, never the loop thread): push() copies the
// snapshot into a fixed ring and returns; the recorder thread takes it from
// there, encodes the JSON messages and writes them. When the ring is full
// (the disk or the recorder thread cannot keep up) the snapshot is dropped
// and counted; the caller never waits for the disk. A write that fails (a
// full disk) ends the recording: one line on stderr, a /log error message
// attempted, the file closed with what it holds; the mission goes on.
//
// Memory: the ring holds kCapacity snapshots (about 0.5 MB), allocated at
// construction; the writer's chunk buffers (mcap_writer.hpp) on its thread.
// push(): O(1), no allocation, no lock (one SPSC ring). log(): takes a mutex
// and allocates: start-up, the end and rare events only.
// The constructor throws std::runtime_error naming the file it cannot write.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "coopnav/live/mission_channels.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "coopnav/pose/pan_tilt_mount.hpp"
#include "coopnav/shared/spsc_ring.hpp"
#include "coopnav/telemetry/mcap_writer.hpp"

namespace coopnav::live {

struct RecorderOptions {
  std::string path;
  bool truth = false;             // the simulator: /truth/* channels too
  pose::PanTiltMount pan_tilt{};  // for /tf's robot→pan_tilt
  std::size_t chunk_bytes = 1 << 20;
};

struct RecorderReport {
  std::uint64_t snapshots = 0;          // recorded
  std::uint64_t snapshots_dropped = 0;  // ring full
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint32_t chunks = 0;
  std::string error;  // why the recording stopped early; empty when it did not
};

class MissionRecorder {
 public:
  static constexpr std::size_t kCapacity = 4096;

  explicit MissionRecorder(const RecorderOptions& options);
  MissionRecorder(const MissionRecorder&) = delete;
  MissionRecorder& operator=(const MissionRecorder&) = delete;
  ~MissionRecorder();  // finish()

  // The runner's thread. `truth` (simulator) may be null.
  bool push(const loop::CycleSnapshot& s, const Pose2D* true_robot, const Pose2D* true_humanoid) noexcept;
  void log(std::int64_t t_ns, LogLevel level, const std::string& message);

  // Records what is queued, closes the file (summary and footer), joins the
  // thread. Idempotent.
  RecorderReport finish();

 private:
  struct Item {
    loop::CycleSnapshot s;
    Pose2D true_robot, true_humanoid;
    bool has_truth;
  };
  struct Note {
    std::int64_t t_ns;
    LogLevel level;
    std::string message;
  };
  void run();
  void record(const Item& item);
  void write_note(const Note& n);

  RecorderOptions options_;
  telemetry::McapWriter writer_;
  std::uint16_t robot_pose_ = 0, humanoid_pose_ = 0, tf_ = 0, state_ = 0, log_ = 0;
  std::uint16_t true_robot_ = 0, true_humanoid_ = 0;
  std::unique_ptr<SpscRing<Item, kCapacity>> ring_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;  // notes_, and the wake-up of the recorder thread
  std::condition_variable wake_;
  std::vector<Note> notes_;
  RecorderReport report_;
  bool failed_reported_ = false;
  bool finished_ = false;
  std::thread thread_;
};

}  // namespace coopnav::live
