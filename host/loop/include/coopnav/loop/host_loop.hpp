// coopnav/loop/host_loop.hpp — one cycle of the host's real-time loop
// (docs/mission.md, "One cycle"); PeriodicLoop (host/rt) calls
// cycle() once per period on absolute deadlines.
//
//  1. drain CAN: wheel odometry, pan-tilt status, heartbeats (BoardLink);
//  2. EKF predict with the encoder increments (Eq. 3.8–3.10, 3.15–3.17);
//  3. a fresh floor frame: FloorObserver → EKF updates (Eq. 3.25–3.27, §3.4.2);
//  4. the humanoid's pose filter predicts under the IR command in force
//     (navigation/humanoid_filter.hpp); a fresh marker frame: rhombus vertices
//     (Tables 4.1, 4.2) → the two-branch planar pose seeded by Kamata's P4P
//     (Eq. 2.34–2.74, 4.1–4.2; pose/planar_pose.hpp: both minima refined, the
//     close choices decided by the filter's pose) → the humanoid's floor pose
//     and its covariance through the robot's SLAM pose and covariance and the
//     pan-tilt angles (pose/humanoid_pose.hpp) → the filter's gated update.
//     Navigation uses the filtered pose; the raw one goes to telemetry;
//  5. navigation: the mission sequencer (§4.5, the moving reference P_F), the
//     humanoid's heuristic states (§4.6, Fig. 4.6) → an IR command, the
//     follower (§4.7, Fig. 4.8) → the robot's reference and the pan angle, the
//     polar PI (§1.4.1) → wheel velocities;
//  6. send: wheel velocities and pan-tilt angles on CAN (and the host
//     heartbeat at the DBC's HOST_HEARTBEAT cycle time), the IR command into the IR
//     thread's ring, a CycleSnapshot into the telemetry ring.
//
// Safety: a wheel board without a heartbeat for
// can.heartbeat_timeout → EMERGENCY_STOP on the bus, humanoid stop, abort; a
// marker never seen within mission.marker_search_timeout → abort (the robot
// stands still and the head sweeps while it searches); marker unseen for
// ir.tracking_lost_stop → humanoid stop and the robot stands (unless it is on
// its way to P_D, which needs no marker — unless the marker was in view
// from where the robot is: then the plan ends at once, wheels zero that
// cycle); no collision-free pose that sees the marker reachable (the
// follower blocked) → the robot holds still, the humanoid stands, abort
// after mission.reposition_timeout; IR server
// unreachable → the humanoid is treated as stopped (it keeps its last command,
// so nothing is steered while it is away), abort after ir.server_lost_abort.
// After the end (completed or aborted) every cycle commands zero wheel
// velocity and `stop`; cycle() returns kStop kStopCyclesAfterEnd cycles
// later so the last commands reach the boards and the IR thread.
//
// Memory: everything at construction — the EKF (~82 KB), the Hough
// accumulator, the rhombus detector's buffers (~100 KiB), the telemetry ring
// (kTelemetryCapacity snapshots, ~100 B each), all on the heap once. cycle()
// does not allocate, block or throw (TheLoopThreadDoesNotAllocateAfterWarmUp
// in tests/host/sim/test_mission_runs.cpp proves it for ≥ 1,000 cycles after
// warm-up with a counting malloc/new hook); its cost is bounded by the two
// frames' pipelines (see tests/bench/bench_host_loop.cpp).
//
// Threads: cycle() on the loop thread only; the frame exchanges' producers,
// the IR thread and the telemetry consumer are other threads.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>

#include "coopnav/estimation/ekf_slam.hpp"
#include "coopnav/loop/board_link.hpp"
#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/loop/host_config.hpp"
#include "coopnav/loop/humanoid_tracker.hpp"
#include "coopnav/loop/ir_channel.hpp"
#include "coopnav/loop/odometry_history.hpp"
#include "coopnav/navigation/follower.hpp"
#include "coopnav/navigation/humanoid_navigator.hpp"
#include "coopnav/navigation/mission_path.hpp"
#include "coopnav/navigation/mission_sequencer.hpp"
#include "coopnav/navigation/polar_controller.hpp"
#include "coopnav/pose/humanoid_pose.hpp"
#include "coopnav/rt/frame_exchange.hpp"
#include "coopnav/rt/periodic_loop.hpp"
#include "coopnav/shared/can_port.hpp"
#include "coopnav/shared/spsc_ring.hpp"
#include "coopnav/vision/rhombus_detector.hpp"

namespace coopnav::loop {

inline constexpr std::size_t kTelemetryCapacity = 4096;
inline constexpr int kStopCyclesAfterEnd = 10;

enum class MissionOutcome : std::uint8_t { kRunning, kCompleted, kAborted };

enum class AbortReason : std::uint8_t {
  kNone,
  kWheelBoardSilent,  // no heartbeat from a wheel board for can.heartbeat_timeout
  kMarkerNeverFound,  // no marker within mission.marker_search_timeout of the start
  kIrServerLost,      // IRTrans unreachable for ir.server_lost_abort
  kMissionTimeout,    // mission.timeout passed
  kBadMission,        // the mission path could not be built (checked at construction)
  kOperatorStop,      // request_stop() (coopnav run: SIGINT/SIGTERM)
  kNoReachablePose,   // the follower was blocked for mission.reposition_timeout (follower.hpp)
};
const char* to_string(AbortReason reason) noexcept;

// What HostLoop builds its parts from (start-up; the benchmarks use the same).
// floor_observer_config throws std::invalid_argument when the floor camera's
// mount does not image the floor.
estimation::EkfSlamConfig ekf_slam_config(const HostConfig& config);
FloorObserverConfig floor_observer_config(const HostConfig& config);
pose::HumanoidPoseSetup humanoid_pose_setup(const HostConfig& config);

// One cycle's state for telemetry (plain data; a ring slot).
struct CycleSnapshot {
  std::int64_t t_ns = 0;
  std::uint64_t cycle = 0;
  coopnav::Pose2D robot;                 // EKF estimate
  coopnav::Pose2D humanoid;              // last marker pose (raw, unfiltered)
  bool humanoid_valid = false;           // a marker pose arrived this cycle
  coopnav::Pose2D humanoid_filtered;     // the pose filter's estimate (what navigation used)
  bool humanoid_filtered_valid = false;  // the filter is initialised
  bool marker_seen_recently = false;     // within ir.tracking_lost_stop
  double pan_rad = 0.0, tilt_rad = 0.0;  // as the board reports them
  ir::HumanoidCommand command = ir::HumanoidCommand::kStop;
  navigation::FollowerMode follower = navigation::FollowerMode::kFollowing;
  navigation::MissionPhase phase = navigation::MissionPhase::kStraight;
  MissionOutcome outcome = MissionOutcome::kRunning;
  AbortReason abort = AbortReason::kNone;
  bool ir_connected = false;
  int landmarks = 0;
  int floor_lines = 0;  // lines used from this cycle's floor frame (0 if none)
  double left_cmd_rad_s = 0.0, right_cmd_rad_s = 0.0;
};

// The SLAM map for the live view (host/live's /map), every
// kMapSnapshotEveryCycles cycles (plain data; a ring slot, about 2 KB).
inline constexpr std::uint64_t kMapSnapshotEveryCycles = 25;
struct MapSnapshot {
  std::int64_t t_ns = 0;
  int count = 0;
  std::array<estimation::Line2D, estimation::kMaxLandmarks> lines{};
  // Each landmark's covariance: var(rho) [m^2], cov(rho, alpha), var(alpha) [rad^2].
  std::array<std::array<double, 3>, estimation::kMaxLandmarks> covariance{};
};

struct LoopCounters {
  std::uint64_t cycles = 0;
  std::uint64_t floor_frames = 0;
  std::uint64_t floor_frames_too_old = 0;  // exposed before the odometry history: no floor update
  std::uint64_t marker_frames = 0;
  std::uint64_t marker_found = 0;
  std::uint64_t pose_failures = 0;       // no marker pose from the vertices (degenerate: see marker_pose())
  std::uint64_t pose_rejected = 0;       // a marker pose (and its other minimum) outside the filter's gate
  std::uint64_t pose_alternative = 0;    // the marker's other minimum passed the gate instead
  std::uint64_t ir_command_changes = 0;  // distinct consecutive commands handed to the IR link
  std::uint64_t ir_requests_dropped = 0;
  std::uint64_t telemetry_dropped = 0;
  std::uint64_t estops_sent = 0;
};

struct LoopIo {
  CanPort& can;
  rt::FrameExchange& floor_frames;   // CV_8UC1, the floor camera's size
  rt::FrameExchange& marker_frames;  // CV_8UC3, the marker camera's size
  IrChannel& ir;
};

class HostLoop {
 public:
  using TelemetryRing = SpscRing<CycleSnapshot, kTelemetryCapacity>;
  using MapRing = SpscRing<MapSnapshot, 4>;

  // Start-up: allocates everything. Throws std::invalid_argument with a
  // message naming the configuration key for what cannot work (a mission that
  // does not build, a floor camera that does not image the floor).
  HostLoop(const HostConfig& config, LoopIo io);
  HostLoop(const HostLoop&) = delete;
  HostLoop& operator=(const HostLoop&) = delete;

  // One cycle at time now_ns (the cycle's deadline). Real-time safe.
  rt::CycleResult cycle(std::uint64_t index, std::int64_t now_ns) noexcept;

  // Any thread (a signal handler too: one lock-free atomic store): the next
  // cycle ends a running mission as aborted with AbortReason::kOperatorStop;
  // the stop cycles follow as after any end. Real-time safe.
  void request_stop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }

  MissionOutcome outcome() const noexcept { return outcome_; }
  AbortReason abort_reason() const noexcept { return abort_; }
  const LoopCounters& counters() const noexcept { return counters_; }
  const estimation::EkfSlam& slam() const noexcept { return *slam_; }
  const BoardLink& boards() const noexcept { return boards_; }
  const navigation::MissionPath& path() const noexcept { return path_; }
  // The two-branch solver's outcomes (by status, the branch chosen, close choices).
  const pose::PlanarPoseCounters& marker_pose() const noexcept { return humanoid_.marker_pose(); }
  const HumanoidTracker& humanoid() const noexcept { return humanoid_; }
  // The telemetry consumer pops here (one other thread).
  TelemetryRing& telemetry() noexcept { return *telemetry_; }
  // The map every kMapSnapshotEveryCycles cycles; a full ring drops (one other thread pops).
  MapRing& map_snapshots() noexcept { return *maps_; }
  // The number of IR commands the link is to have sent (the initial `stop` at
  // start-up plus every change): lock-step simulation waits for it.
  std::uint64_t ir_commands_expected() const noexcept { return 1 + counters_.ir_command_changes; }

 private:
  void observe_marker(const rt::CameraFrame& frame, std::int64_t now_ns) noexcept;
  void navigate(std::int64_t now_ns, double dt_s, bool ir_up) noexcept;
  void end(MissionOutcome outcome, AbortReason reason, std::int64_t now_ns) noexcept;
  void command_humanoid(ir::HumanoidCommand command) noexcept;
  double tilt_towards_marker(double distance_m) const noexcept;

  HostConfig config_;
  LoopIo io_;
  BoardLink boards_;
  std::unique_ptr<estimation::EkfSlam> slam_;
  std::unique_ptr<FloorObserver> floor_;
  OdometryHistory odometry_;  // floor frames are used from their exposure's pose
  std::unique_ptr<vision::RhombusDetector> detector_;
  std::unique_ptr<TelemetryRing> telemetry_;
  std::unique_ptr<MapRing> maps_;
  MapSnapshot map_scratch_{};
  navigation::MissionPath path_;
  std::unique_ptr<navigation::MissionSequencer> sequencer_;
  HumanoidTracker humanoid_;  // the marker pose and its filter (fixed size)
  navigation::HumanoidNavigator navigator_;
  navigation::Follower follower_;
  navigation::PolarController position_;

  bool started_ = false;
  std::int64_t start_ns_ = 0;
  std::int64_t end_ns_ = 0;
  MissionOutcome outcome_ = MissionOutcome::kRunning;
  AbortReason abort_ = AbortReason::kNone;
  bool humanoid_fresh_ = false;  // a marker pose arrived this cycle
  std::int64_t ir_lost_since_ns_ = -1;
  std::int64_t blocked_since_ns_ = -1;
  // The IR link sends `stop` when it starts: that is the command in force.
  ir::HumanoidCommand last_command_ = ir::HumanoidCommand::kStop;
  double pan_cmd_rad_ = 0.0, tilt_cmd_rad_ = 0.0;
  double left_cmd_ = 0.0, right_cmd_ = 0.0;
  int floor_lines_ = 0;
  navigation::FollowerMode follower_mode_ = navigation::FollowerMode::kFollowing;
  LoopCounters counters_;
  std::uint64_t heartbeat_every_cycles_ = 1;  // HOST_HEARTBEAT's GenMsgCycleTime / period
  std::atomic<bool> stop_requested_{false};
  static_assert(std::atomic<bool>::is_always_lock_free);
};

}  // namespace coopnav::loop
