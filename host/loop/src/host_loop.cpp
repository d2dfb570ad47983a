#include "coopnav/loop/host_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coopnav/common/angles.hpp"
#include "coopnav/vision/floor_lines.hpp"

namespace coopnav::loop {

namespace {

constexpr double kSearchPanAmplitudeRad = 0.6;  // the head sweeps ±34° while no marker was ever seen
constexpr double kSearchPanPeriodS = 8.0;
constexpr double kPanTiltLimitRad = 1.5;  // inside the DBC's ±π/2

}  // namespace

estimation::EkfSlamConfig ekf_slam_config(const HostConfig& c) {
  estimation::EkfSlamConfig s;
  s.geometry = {c.robot.wheel_radius_m, c.robot.wheel_radius_m, c.robot.baseline_m};
  s.odometry_noise = {c.slam.odometry_noise_gain, c.slam.odometry_noise_gain};
  s.initial_pose = c.robot.start;  // the thesis assumes the start pose known (§4.1)
  const double sxy = c.robot.start_sigma_xy_m, syaw = c.robot.start_sigma_yaw_rad;
  s.initial_pose_covariance = Eigen::Vector3d(sxy * sxy, sxy * sxy, syaw * syaw).asDiagonal();
  s.odometry_param_sigma = {c.slam.calibration_sigma_radius, c.slam.calibration_sigma_radius,
                            c.slam.calibration_sigma_baseline};
  s.association_rho_window_m = c.slam.association_rho_m;
  s.association_alpha_window_rad = c.slam.association_alpha_rad;
  s.max_landmarks = c.slam.max_landmarks;
  return s;
}

FloorObserverConfig floor_observer_config(const HostConfig& c) {
  FloorObserverConfig f;
  const FloorCameraSection& cam = c.camera_floor;
  f.width_px = cam.intrinsics.width_px;
  f.height_px = cam.intrinsics.height_px;
  f.threshold = cam.threshold;
  f.local_threshold = cam.local_threshold;
  f.hough_votes = cam.hough_votes;
  f.lens = cam.intrinsics;  // the homography below maps undistorted pixels
  f.decimation = floor_decimation(f.width_px);
  if (cam.has_homography) {
    f.H_floor_image = cam.H_floor_image;
  } else {
    Eigen::Matrix3d H_image_floor;
    if (vision::floor_homography_from_pose(cam.intrinsics, cam.T_robot_camera, H_image_floor, f.H_floor_image) !=
        vision::FloorHomographyStatus::kOk) {
      throw std::invalid_argument("camera_floor.mount: this camera pose does not image the floor");
    }
  }
  f.noise = {cam.sigma_image_px, cam.sigma_rho_m, cam.sigma_alpha_rad};
  return f;
}

pose::HumanoidPoseSetup humanoid_pose_setup(const HostConfig& c) {
  pose::HumanoidPoseSetup s;
  s.camera = c.camera_marker.intrinsics;
  s.pan_tilt = c.camera_marker.pan_tilt;
  s.T_pan_tilt_camera = pose::T_pan_tilt_camera_forward(c.camera_marker.p_pan_tilt_camera_m);
  s.marker_mount = c.camera_marker.marker_mount;
  s.marker = c.camera_marker.marker;
  s.vertex_sigma_px = c.camera_marker.vertex_sigma_px;
  s.solver = pose::MarkerSolver::kTwoBranch;
  return s;
}

namespace {

navigation::PolarControllerParams position_params(const HostConfig& c) {
  navigation::PolarControllerParams p = c.navigation.position;
  p.wheel_radius_m = c.robot.wheel_radius_m;
  p.wheel_base_m = c.robot.baseline_m;
  p.max_wheel_rad_s = std::min(p.max_wheel_rad_s, c.robot.max_wheel_rad_s);
  return p;
}

double seconds(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-9; }

}  // namespace

const char* to_string(AbortReason reason) noexcept {
  switch (reason) {
    case AbortReason::kNone: return "none";
    case AbortReason::kWheelBoardSilent:
      return "a wheel board sent no heartbeat within can.heartbeat_timeout_ms: emergency stop";
    case AbortReason::kMarkerNeverFound:
      return "the humanoid's marker was not found within mission.marker_search_timeout_ms";
    case AbortReason::kIrServerLost: return "the IRTrans server was unreachable for ir.server_lost_abort_ms";
    case AbortReason::kMissionTimeout: return "the mission did not end within mission.timeout_s";
    case AbortReason::kBadMission: return "the mission path could not be built";
    case AbortReason::kOperatorStop: return "stopped by the operator (Ctrl-C, SIGTERM or the live view's STOP)";
    case AbortReason::kNoReachablePose:
      return "no collision-free pose that sees the marker could be reached within mission.reposition_timeout_ms "
             "(the robot held still, the humanoid stood)";
  }
  return "unknown";
}

HostLoop::HostLoop(const HostConfig& config, LoopIo io)
    : config_(config),
      io_(io),
      boards_(io.can, config.robot.ticks_per_rev),
      slam_(std::make_unique<estimation::EkfSlam>(ekf_slam_config(config))),
      floor_(std::make_unique<FloorObserver>(floor_observer_config(config))),
      odometry_(ekf_slam_config(config).geometry),
      detector_(std::make_unique<vision::RhombusDetector>()),
      telemetry_(std::make_unique<TelemetryRing>()),
      maps_(std::make_unique<MapRing>()),
      humanoid_(humanoid_pose_setup(config), config.navigation.humanoid_filter, config.ir.tracking_lost_stop_ns),
      navigator_(config.navigation.humanoid),
      follower_(config.navigation.follower),
      position_(position_params(config)) {
  if (config.mission.legs.empty() ||
      !path_.build(config.mission.humanoid_start, config.mission.legs.data(), config.mission.legs.size())) {
    throw std::invalid_argument("mission.legs: the mission path could not be built (1.." +
                                std::to_string(navigation::kMaxLegs) + " legs, straights > 0, turns non-zero)");
  }
  if (!(config.navigation.sequencer.leg_done_m > config.navigation.humanoid.walk_done_m)) {
    // Else the humanoid could stop for good inside walk_done of a leg's end but outside leg_done.
    throw std::invalid_argument("navigation.sequencer.leg_done_m must be greater than navigation.humanoid.walk_done_m");
  }
  sequencer_ = std::make_unique<navigation::MissionSequencer>(path_, config.navigation.sequencer);
  for (const navigation::Box& b : config.navigation.obstacles) {
    if (!follower_.add_obstacle(b)) {
      throw std::invalid_argument("navigation.obstacles: more than " + std::to_string(navigation::kMaxObstacles) +
                                  " obstacles");
    }
  }
  if (config.loop.period_ns <= 0) throw std::invalid_argument("loop.period_ms: must be > 0");
  heartbeat_every_cycles_ = static_cast<std::uint64_t>(
      std::max<std::int64_t>(1, std::int64_t{proto::HostHeartbeat::kCycleTimeMs} * 1'000'000 / config.loop.period_ns));
}

void HostLoop::observe_marker(const rt::CameraFrame& frame, std::int64_t now_ns) noexcept {
  ++counters_.marker_frames;
  vision::RhombusDetection d;
  if (detector_->detect(frame.image, d) != vision::RhombusStatus::kFound) return;
  ++counters_.marker_found;
  const std::uint64_t alternatives = humanoid_.counters().pose_alternative;
  switch (humanoid_.observe(d.vertices_px, slam_->pose(), slam_->pose_covariance(), boards_.pan_rad(),
                            boards_.tilt_rad(), now_ns)) {
    case MarkerObservation::kNoPose: ++counters_.pose_failures; return;  // the filter coasts
    case MarkerObservation::kRejected: ++counters_.pose_rejected; break;
    case MarkerObservation::kTaken: break;
  }
  counters_.pose_alternative += humanoid_.counters().pose_alternative - alternatives;
  humanoid_fresh_ = true;
}

double HostLoop::tilt_towards_marker(double distance_m) const noexcept {
  const double eye_z = humanoid_.setup().pan_tilt.pivot_robot_m.z() + config_.camera_marker.p_pan_tilt_camera_m.z();
  const double drop = eye_z - config_.camera_marker.marker_mount.centre_height_m;
  return std::clamp(std::atan2(drop, std::max(0.1, distance_m)), -kPanTiltLimitRad, kPanTiltLimitRad);
}

void HostLoop::command_humanoid(ir::HumanoidCommand command) noexcept {
  if (command != last_command_) {
    ++counters_.ir_command_changes;
    last_command_ = command;
  }
  if (!io_.ir.request(command)) ++counters_.ir_requests_dropped;
}

void HostLoop::end(MissionOutcome outcome, AbortReason reason, std::int64_t now_ns) noexcept {
  if (outcome_ != MissionOutcome::kRunning) return;
  outcome_ = outcome;
  abort_ = reason;
  end_ns_ = now_ns;
}

void HostLoop::navigate(std::int64_t now_ns, double dt_s, bool ir_up) noexcept {
  const std::int64_t since_start = now_ns - start_ns_;
  const coopnav::Pose2D R = slam_->pose();
  left_cmd_ = right_cmd_ = 0.0;
  if (!humanoid_.known()) {
    // Searching: stand still, sweep the head; give up after the timeout.
    pan_cmd_rad_ = kSearchPanAmplitudeRad * std::sin(2.0 * kPi * seconds(since_start) / kSearchPanPeriodS);
    tilt_cmd_rad_ = tilt_towards_marker(config_.navigation.follower.distance_m);
    command_humanoid(navigator_.stop().command);
    position_.stop();
    if (since_start > config_.mission.marker_search_timeout_ns)
      end(MissionOutcome::kAborted, AbortReason::kMarkerNeverFound, now_ns);
    return;
  }
  const bool tracking = humanoid_.tracking(now_ns);
  const coopnav::Pose2D H = humanoid_.pose();  // filtered
  const bool robot_ready = follower_.mode() == navigation::FollowerMode::kFollowing && tracking;
  // An IR link that is down means the humanoid obeys nothing: the mission
  // waits (the sequencer is not advanced), the humanoid is treated as stopped.
  navigation::MissionDirective directive;
  directive.humanoid = navigation::HumanoidAction::kStop;
  if (ir_up && tracking) {
    directive = sequencer_->update(dt_s, H, robot_ready);
    if (directive.reposition_robot) {
      follower_.begin_curve_reposition(R, H, directive.next_step_yaw_rad, directive.final_yaw_rad);
    }
  }
  navigation::FollowerOutput fo =
      follower_.update(R, H, directive.humanoid == navigation::HumanoidAction::kFollowReference);
  // A plan that should see the marker from where the robot is, and does not:
  // the motion ends at once (it resumes from following when the marker is back).
  if (fo.mode == navigation::FollowerMode::kRepositioning && fo.marker_expected && !tracking) {
    follower_.cancel();
    fo.mode = navigation::FollowerMode::kFollowing;
  }
  follower_mode_ = fo.mode;
  pan_cmd_rad_ = std::clamp(fo.pan_rad, -kPanTiltLimitRad, kPanTiltLimitRad);
  tilt_cmd_rad_ = tilt_towards_marker(std::hypot(H.x_m - R.x_m, H.y_m - R.y_m));

  navigation::NavigatorDecision decision;
  if (!ir_up || !tracking || fo.stop_humanoid || directive.humanoid == navigation::HumanoidAction::kStop) {
    decision = navigator_.stop();
  } else if (directive.humanoid == navigation::HumanoidAction::kTurnTo) {
    decision = navigator_.turn_to(H, directive.target_yaw_rad);
  } else {
    decision = navigator_.update(H, directive.reference);
  }
  command_humanoid(decision.command);

  // Following needs a fresh humanoid pose; the plan does not (the humanoid
  // stands still and the robot drives on its own SLAM pose, and may lose the
  // marker from view on the way). Blocked: the robot holds still.
  if (fo.mode == navigation::FollowerMode::kBlocked) {
    if (blocked_since_ns_ < 0) blocked_since_ns_ = now_ns;
    position_.stop();
    if (now_ns - blocked_since_ns_ > config_.mission.reposition_timeout_ns)
      end(MissionOutcome::kAborted, AbortReason::kNoReachablePose, now_ns);
  } else {
    blocked_since_ns_ = -1;
    if (tracking || fo.mode == navigation::FollowerMode::kRepositioning) {
      if (fo.new_segment) position_.reset();
      const navigation::WheelCommand w = position_.update(R, fo.robot_target, dt_s);
      left_cmd_ = w.left_rad_s;
      right_cmd_ = w.right_rad_s;
    } else {
      position_.stop();  // never drive on a stale humanoid pose
    }
  }
  if (sequencer_->done()) end(MissionOutcome::kCompleted, AbortReason::kNone, now_ns);
}

rt::CycleResult HostLoop::cycle(std::uint64_t index, std::int64_t now_ns) noexcept {
  if (!started_) {
    started_ = true;
    start_ns_ = now_ns;
  }
  ++counters_.cycles;
  const double dt_s = seconds(config_.loop.period_ns);
  humanoid_fresh_ = false;
  floor_lines_ = 0;

  boards_.drain(now_ns);  // 1.
  const estimation::WheelIncrement u = boards_.take_increment();
  slam_->predict(u);  // 2. Eq. 3.8–3.10
  odometry_.add(now_ns, u);
  if (const rt::CameraFrame* f = io_.floor_frames.acquire()) {  // 3., from where the robot was at the exposure
    ++counters_.floor_frames;
    coopnav::Pose2D motion;
    if (odometry_.motion_since(f->stamp_ns, motion)) {
      floor_lines_ = floor_->observe(f->image, *slam_, motion).lines_used;
    } else {
      ++counters_.floor_frames_too_old;
    }
  }
  // 4. The humanoid's filter moves under the command in force, then takes the marker's pose.
  humanoid_.predict(last_command_, dt_s);
  if (const rt::CameraFrame* m = io_.marker_frames.acquire()) observe_marker(*m, now_ns);

  // Safety before navigation.
  const std::int64_t hb_timeout = config_.can.heartbeat_timeout_ns;
  if (outcome_ == MissionOutcome::kRunning && (boards_.silent(kWheelLeftNode, now_ns, start_ns_, hb_timeout) ||
                                               boards_.silent(kWheelRightNode, now_ns, start_ns_, hb_timeout))) {
    end(MissionOutcome::kAborted, AbortReason::kWheelBoardSilent, now_ns);
    if (boards_.send_emergency_stop(proto::StopReason::kBoardSilent)) ++counters_.estops_sent;
  }
  const bool ir_up = io_.ir.connected();  // read once per cycle
  if (ir_up) {
    ir_lost_since_ns_ = -1;
  } else if (ir_lost_since_ns_ < 0) {
    ir_lost_since_ns_ = now_ns;
  }
  if (outcome_ == MissionOutcome::kRunning && ir_lost_since_ns_ >= 0 &&
      now_ns - ir_lost_since_ns_ > config_.ir.server_lost_abort_ns) {
    end(MissionOutcome::kAborted, AbortReason::kIrServerLost, now_ns);
  }
  if (outcome_ == MissionOutcome::kRunning && now_ns - start_ns_ > config_.mission.timeout_ns) {
    end(MissionOutcome::kAborted, AbortReason::kMissionTimeout, now_ns);
  }
  if (outcome_ == MissionOutcome::kRunning && stop_requested_.load(std::memory_order_relaxed)) {
    end(MissionOutcome::kAborted, AbortReason::kOperatorStop, now_ns);
  }

  if (outcome_ == MissionOutcome::kRunning) {
    navigate(now_ns, dt_s, ir_up);  // 5.
  }
  if (outcome_ != MissionOutcome::kRunning) {
    left_cmd_ = right_cmd_ = 0.0;
    position_.stop();
    command_humanoid(navigator_.stop().command);
  }

  // 6. Send.
  boards_.send_wheels(left_cmd_, right_cmd_);
  boards_.send_pan_tilt(pan_cmd_rad_, tilt_cmd_rad_);
  if (index % heartbeat_every_cycles_ == 0) {
    boards_.send_host_heartbeat(outcome_ == MissionOutcome::kRunning ? proto::HostState::kRunning
                                                                     : proto::HostState::kStopping);
  }
  CycleSnapshot s;
  s.t_ns = now_ns;
  s.cycle = index;
  s.robot = slam_->pose();
  s.humanoid = humanoid_.raw();
  s.humanoid_valid = humanoid_fresh_;
  s.humanoid_filtered = humanoid_.pose();
  s.humanoid_filtered_valid = humanoid_.filter().initialised();
  s.marker_seen_recently = humanoid_.tracking(now_ns);
  s.pan_rad = boards_.pan_rad();
  s.tilt_rad = boards_.tilt_rad();
  s.command = last_command_;
  s.follower = follower_mode_;
  s.phase = sequencer_->phase();
  s.outcome = outcome_;
  s.abort = abort_;
  s.ir_connected = ir_up;
  s.landmarks = slam_->landmark_count();
  s.floor_lines = floor_lines_;
  s.left_cmd_rad_s = left_cmd_;
  s.right_cmd_rad_s = right_cmd_;
  if (!telemetry_->push(s)) ++counters_.telemetry_dropped;
  if (index % kMapSnapshotEveryCycles == 0) {
    MapSnapshot& m = map_scratch_;
    m.t_ns = now_ns;
    m.count = slam_->landmark_count();
    for (int i = 0; i < m.count; ++i) {
      m.lines[static_cast<std::size_t>(i)] = slam_->landmark(i);
      const Eigen::Matrix2d c = slam_->landmark_covariance(i);
      m.covariance[static_cast<std::size_t>(i)] = {c(0, 0), c(0, 1), c(1, 1)};
    }
    maps_->push(m);  // full: the live view missed one (it keeps the last)
  }

  if (outcome_ != MissionOutcome::kRunning && now_ns - end_ns_ >= kStopCyclesAfterEnd * config_.loop.period_ns) {
    return rt::CycleResult::kStop;
  }
  return rt::CycleResult::kContinue;
}

}  // namespace coopnav::loop
