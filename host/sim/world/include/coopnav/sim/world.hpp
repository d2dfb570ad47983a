// coopnav/sim/world.hpp — the world simulator: ground truth, the real board
// firmware on its physics, both cameras and the IRTrans server, in one process
// and lock-step simulated time.
//
// What it owns:
//  - the floor lines (scenario), box obstacles, the humanoid (HumanoidModel)
//    with the rhombus marker on its back, the wheeled robot's true pose
//    (TrueDiffDrive: true radii/baseline, slip);
//  - the wheel boards (nodes 1 left, 2 right) and the pan-tilt board (node 3):
//    the real firmware cores, each on its own node of an in-process CAN bus
//    (kStepped delivery), each against its plant. The wheel rotation the
//    motor plants produce from the cores' PWM is what moves the true robot;
//    the servo plants' angles are what points the marker camera;
//  - the host's CAN node on the same bus (host_bus_node()): WheelVelocityCmd
//    and PanTiltCmd frames sent there drive the boards, odometry, status and
//    heartbeats come back there;
//  - an IRTrans server on 127.0.0.1 (irtrans_port()): the host's real IR
//    client connects to it; every command is handed to the humanoid at the
//    simulated time the world receives it.
//
// One tick (1 ms, kBoardTickS) of step():
//   1. bus clock := t; deliver the frames in flight (sent by the host since
//      the last delivery, or by the boards in the previous tick);
//   2. answer the IRTrans clients (poll without waiting): commands take effect
//      in the humanoid from t (plus its latency);
//   3. tick the boards (L, R, pan-tilt), each core then its plant;
//   4. move the true robot by the wheels' rotation in this tick; step the humanoid;
//   5. t += 1 ms.
// At the end of step() the bus clock is set to the new t and the last tick's
// frames are delivered, so the host reads everything up to now.
//
// Determinism: the same WorldScenario, seed and host inputs (CAN frames sent
// between steps, IR commands made to arrive with serve_ir_until() or
// wait_ir_commands() between steps) give bit-identical truth, CAN frames and
// images. An IR command that arrives while a step runs is handed over at the
// tick its bytes are read: deterministic only when the host waits for it.
//
// Scenario use: floor, camera_floor, odometry (true geometry = nominal times
// (1 + error), slip), robot.start, robot.step_m (slip reference) and the world
// sections (world_spec.hpp). robot.path is not used (the host drives the
// robot over CAN) and the scenario's `seed` is not either: the constructor's
// seed drives every random stream (slip, foot slip, encoder noise, pixel noise).
//
// IR client: IrLink::start() waits for the server's reply to its first `stop`,
// so in one lock-step thread start it while the world serves
// (wait_ir_commands(1, ...) on this thread, start() on another). In lock-step
// the client runs stepped (IrLinkConfig::stepped): between steps the driver
// calls IrLink::service_at(t) and serves with serve_ir_until(service_done).
//
// Cameras: render_floor() (gray, the scenario's floor camera on the robot)
// and render_marker() (BGR, the marker camera on the pan-tilt head) draw the
// whole scene (floor, obstacles, humanoid and marker) at the current
// simulated time with one CameraFrameRenderer each (camera_frame_renderer.hpp:
// sub-sample rays cached at construction, the floor by vectorised OpenCV
// array operations, the box faces and the humanoid only over the samples
// they can cover). Both cameras see everything in their view (the floor
// camera also a box face or the humanoid's back standing in it). The images
// equal the reference ray caster's (sim::render
// over the same scene, render_reference()) up to rare edge sub-samples and
// one gray level of rounding (test_world_render). Pixel noise is
// cv::RNG normal noise seeded from the world seed and the frame's index, so a
// frame is reproducible byte for byte.
// Cost: O(samples) per frame, see camera_frame_renderer.hpp; the measured
// times per frame are bench_sim_render's (README, "Benchmarks").
//
// NOT real-time code. Memory: the bus (~80 KiB) and boards inline; the box
// and humanoid patches and both cameras' ray caches and work buffers on the
// heap at construction (~5 MiB per 160x120 camera at supersample 2).
// step(): O(ticks), allocation free (a poll() system call per tick).
// render_floor/render_marker(): O(samples * visible floor lines + samples
// covered by patches), no allocation of their own once `out` has its size.
// Construction throws std::runtime_error (IRTrans port in use) or
// std::invalid_argument (a board configuration refused). Single-threaded:
// call everything from one thread (the host's IR client may run on its own
// thread; it only talks TCP).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/estimation/pose2d.hpp"
#include "coopnav/ir/irtrans_server.hpp"
#include "coopnav/sim/camera_frame_renderer.hpp"
#include "coopnav/sim/flat_patch.hpp"
#include "coopnav/sim/humanoid_model.hpp"
#include "coopnav/sim/marker_renderer.hpp"
#include "coopnav/sim/scene_renderer.hpp"
#include "coopnav/sim/sim_boards.hpp"
#include "coopnav/sim/world_robot.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace coopnav::sim {

struct SimWorldOptions {
  // Template for both wheel boards (node ids and encoder resolution are set
  // by the world: 1 / 2, the scenario's odometry.ticks_per_rev).
  SimWheelParams wheel{};
  SimPanTiltParams pan_tilt{};
  bool irtrans = true;             // run the IRTrans server
  std::uint16_t irtrans_port = 0;  // 0: any free port
  HumanoidLook humanoid_look{};
  RhombusMarkerLook marker_look{};
};

enum class SimCamera { kFloor, kMarker };

class SimWorld {
 public:
  static constexpr std::uint64_t kTickNs = 1'000'000;

  SimWorld(const WorldScenario& scenario, std::uint32_t seed, const SimWorldOptions& options = {});
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  // Advances by round(dt_s / 1 ms) ticks (dt_s >= 0; negative or NaN: none).
  void step(double dt_s) noexcept;
  void step_ticks(std::uint64_t ticks) noexcept;
  std::uint64_t time_ns() const noexcept { return time_ns_; }
  double time_s() const noexcept { return static_cast<double>(time_ns_) * 1e-9; }
  std::uint64_t ticks() const noexcept { return time_ns_ / kTickNs; }

  // The host's CAN port on the world's bus (lives as long as the world).
  CanPort& host_bus_node() noexcept { return *host_node_; }
  can::InProcessBus& bus() noexcept { return *bus_; }

  // Images at the current time. render_floor: CV_8UC1 of the floor camera;
  // render_marker: CV_8UC3 BGR of the marker camera. `out` keeps its buffer
  // when already of the right size and type.
  void render_floor(cv::Mat& gray);
  void render_marker(cv::Mat& bgr);
  std::uint64_t frames_rendered() const noexcept { return frames_; }
  // The reference for render_floor() / render_marker(): the same scene as
  // scene planes through sim::render (one ray per sub-sample against every
  // plane, std::function shades), WITHOUT pixel noise and without counting a
  // frame. ~0.6-0.9 s per 160x120 frame under ASan: for tests and benchmarks.
  void render_reference(SimCamera camera, cv::Mat& out) const;
  Scene reference_scene() const;

  // Ground truth.
  const coopnav::Pose2D& T_world_robot() const noexcept { return robot_.pose(); }
  const coopnav::Pose2D& T_world_humanoid() const noexcept { return humanoid_.pose(); }
  double pan_rad() const noexcept { return head_override_ ? head_pan_rad_ : pan_tilt_->pan_rad(); }
  double tilt_rad() const noexcept { return head_override_ ? head_tilt_rad_ : pan_tilt_->tilt_rad(); }
  // The head at these angles from now on, whatever the simulated pan-tilt
  // board does: for a world whose pan-tilt board is a real one on the bus
  // (the twin's --boards none follows its PAN_TILT_STATUS).
  void set_head_angles(double pan_rad, double tilt_rad) noexcept {
    head_override_ = true;
    head_pan_rad_ = pan_rad;
    head_tilt_rad_ = tilt_rad;
  }
  Eigen::Isometry3d T_world_floor_camera() const noexcept;
  Eigen::Isometry3d T_world_marker_camera() const noexcept;
  Eigen::Isometry3d T_world_marker() const noexcept;
  const CameraIntrinsics& floor_camera_intrinsics() const noexcept { return k_floor_; }
  const CameraIntrinsics& marker_camera_intrinsics() const noexcept { return k_marker_; }
  const Eigen::Isometry3d& T_robot_floor_camera() const noexcept { return T_robot_floor_camera_; }
  const TrueDiffDrive& robot() const noexcept { return robot_; }
  const HumanoidModel& humanoid() const noexcept { return humanoid_; }
  const WorldScenario& scenario() const noexcept { return scenario_; }

  // The boards (fault injection: set_powered(false) silences one).
  SimWheelBoard& wheel_left() noexcept { return *wheel_left_; }
  SimWheelBoard& wheel_right() noexcept { return *wheel_right_; }
  SimPanTiltBoard& pan_tilt() noexcept { return *pan_tilt_; }

  // IRTrans. irtrans_port() is 0 when the server is off.
  std::uint16_t irtrans_port() const noexcept;
  std::uint64_t ir_commands_received() const noexcept;
  // IR clients connected now (0 when the server is off).
  int ir_clients() const noexcept;
  // Serves the IR clients (simulated time does not advance) until the server
  // has accepted at least `count` commands in total, or timeout_ms of wall
  // time passed; true when reached. The lock-step host calls it with its IR
  // client's sent-counter before the next step.
  bool wait_ir_commands(std::uint64_t count, int timeout_ms);
  // Serves the IR clients (simulated time does not advance) until done()
  // returns true or timeout_ms of wall time passed; true when done.
  bool serve_ir_until(const std::function<bool()>& done, int timeout_ms);
  // Fault injection: the IRTrans server goes away (connections closed and
  // refused) or comes back on the same port. False if it could not listen again.
  bool set_irtrans_available(bool available) noexcept;

 private:
  void tick() noexcept;
  void build_static_scene();
  void pose_humanoid_patches() noexcept;
  std::uint32_t frame_seed() noexcept;

  WorldScenario scenario_;
  std::uint32_t seed_;
  bool head_override_ = false;
  double head_pan_rad_ = 0.0, head_tilt_rad_ = 0.0;
  SimWorldOptions options_;
  std::unique_ptr<can::InProcessBus> bus_;
  CanPort* host_node_ = nullptr;
  std::optional<SimWheelBoard> wheel_left_;
  std::optional<SimWheelBoard> wheel_right_;
  std::optional<SimPanTiltBoard> pan_tilt_;
  TrueDiffDrive robot_;
  HumanoidModel humanoid_;
  std::unique_ptr<ir::IrTransServer> irtrans_;
  ir::IrTransServer::CommandHandler on_ir_command_;
  double last_angle_left_rad_ = 0.0;
  double last_angle_right_rad_ = 0.0;
  std::uint64_t time_ns_ = 0;
  std::uint64_t frames_ = 0;
  CameraIntrinsics k_floor_;
  CameraIntrinsics k_marker_;
  Eigen::Isometry3d T_robot_floor_camera_;
  CameraFrameRenderer floor_camera_;
  CameraFrameRenderer marker_camera_;
  std::vector<FlatPatch> patches_;  // the boxes' faces, then the humanoid's back and marker card
  std::size_t humanoid_patch_index_ = 0;
};

}  // namespace coopnav::sim
