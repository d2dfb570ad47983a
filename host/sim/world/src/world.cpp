// The world simulator; see world.hpp.
#include "coopnav/sim/world.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <thread>

#include "coopnav/sim/camera_rig.hpp"
#include "coopnav/sim/floor_camera.hpp"
#include "coopnav/sim/floor_renderer.hpp"

namespace coopnav::sim {
namespace {

// SplitMix64: independent, reproducible sub-seeds from the world seed.
std::uint64_t mix(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

enum class Stream : std::uint64_t { kSlip = 1, kHumanoid = 2, kEncoderLeft = 3, kEncoderRight = 4, kFrames = 5 };

std::uint64_t sub_seed(std::uint32_t seed, Stream stream) noexcept {
  return mix((static_cast<std::uint64_t>(seed) << 8) ^ static_cast<std::uint64_t>(stream));
}

std::uint32_t low32(std::uint64_t x) noexcept { return static_cast<std::uint32_t>(x & 0xFFFFFFFFull); }

SimWheelParams wheel_params(const SimWorldOptions& options, const OdometrySpec& odometry, std::uint8_t node,
                            std::uint32_t encoder_seed) {
  SimWheelParams p = options.wheel;
  p.config.node_id = node;
  p.config.counts_per_rev = static_cast<float>(odometry.ticks_per_rev);
  p.encoder.counts_per_rev = static_cast<double>(odometry.ticks_per_rev);
  p.encoder.seed = encoder_seed;
  return p;
}

// Four sides (80 % of the top's gray, so edges show) and the top of a box.
void add_box(std::vector<FlatPatch>& patches, const BoxObstacle& box) {
  Eigen::Isometry3d T_world_box = Eigen::Isometry3d::Identity();
  T_world_box.linear() = Eigen::AngleAxisd(box.yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_box.translation() = Eigen::Vector3d(box.x_m, box.y_m, 0.0);
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const double hl = box.length_m / 2, hw = box.width_m / 2, h = box.height_m;
  const float side_gray = static_cast<float>(0.8 * box.gray);
  struct Face {
    Eigen::Vector3d origin, axis_x, axis_y;
    PlaneBounds bounds;
    float gray;
  };
  const Face faces[] = {
      {hl * x, y, z, PlaneBounds::rectangle(-hw, hw, 0.0, h), side_gray},
      {-hl * x, -y, z, PlaneBounds::rectangle(-hw, hw, 0.0, h), side_gray},
      {hw * y, -x, z, PlaneBounds::rectangle(-hl, hl, 0.0, h), side_gray},
      {-hw * y, x, z, PlaneBounds::rectangle(-hl, hl, 0.0, h), side_gray},
      {h * z, x, y, PlaneBounds::rectangle(-hl, hl, -hw, hw), static_cast<float>(box.gray)},
  };
  for (const Face& f : faces) {
    Eigen::Isometry3d T_box_face = Eigen::Isometry3d::Identity();
    T_box_face.linear().col(0) = f.axis_x;
    T_box_face.linear().col(1) = f.axis_y;
    T_box_face.linear().col(2) = f.axis_x.cross(f.axis_y);
    T_box_face.translation() = f.origin;
    FlatPatch patch;
    patch.T_world_patch = T_world_box * T_box_face;
    patch.bounds = f.bounds;
    patch.shade = FlatPatch::Shade::kUniform;
    patch.bgr = cv::Vec3f::all(f.gray);
    patches.push_back(patch);
  }
}

const cv::Vec3f kBackgroundBgr(0.55f, 0.50f, 0.45f);  // walls/sky beyond the floor

CameraFrameOptions camera_options(int supersample, bool gray) {
  CameraFrameOptions o;
  o.supersample = supersample;
  o.gray_output = gray;
  o.background_bgr = kBackgroundBgr;
  return o;
}

}  // namespace

SimWorld::SimWorld(const WorldScenario& scenario, std::uint32_t seed, const SimWorldOptions& options)
    : scenario_(scenario),
      seed_(seed),
      options_(options),
      bus_(std::make_unique<can::InProcessBus>(can::InProcessDelivery::kStepped)),
      robot_(scenario.scenario.odometry, scenario.scenario.robot.step_m, scenario.scenario.robot.start,
             low32(sub_seed(seed, Stream::kSlip))),
      humanoid_(scenario.world.humanoid.params, scenario.world.humanoid.start, sub_seed(seed, Stream::kHumanoid)),
      k_floor_(sim::floor_camera_intrinsics(scenario.scenario.camera_floor)),
      k_marker_(sim::marker_camera_intrinsics(scenario.world.camera_marker)),
      T_robot_floor_camera_(floor_camera_mount(scenario.scenario.camera_floor.mount)),
      floor_camera_(k_floor_, camera_options(scenario.scenario.camera_floor.supersample, true),
                    scenario.scenario.floor.lines, scenario.scenario.floor.appearance),
      marker_camera_(k_marker_, camera_options(scenario.world.camera_marker.supersample, false),
                     scenario.scenario.floor.lines, scenario.scenario.floor.appearance) {
  bus_->set_time_ns(0);
  host_node_ = bus_->add_node();
  CanPort* left = bus_->add_node();
  CanPort* right = bus_->add_node();
  CanPort* head = bus_->add_node();
  const OdometrySpec& odo = scenario.scenario.odometry;
  wheel_left_.emplace(*left, wheel_params(options, odo, 1, low32(sub_seed(seed, Stream::kEncoderLeft))));
  wheel_right_.emplace(*right, wheel_params(options, odo, 2, low32(sub_seed(seed, Stream::kEncoderRight))));
  SimPanTiltParams pt = options.pan_tilt;
  pt.config.node_id = 3;
  pan_tilt_.emplace(*head, pt);
  last_angle_left_rad_ = wheel_left_->wheel_angle_rad();
  last_angle_right_rad_ = wheel_right_->wheel_angle_rad();
  if (options.irtrans) {
    irtrans_ = std::make_unique<ir::IrTransServer>(options.irtrans_port);
    on_ir_command_ = [this](ir::HumanoidCommand c) { humanoid_.command(c, time_s()); };
  }
  build_static_scene();
}

void SimWorld::build_static_scene() {
  for (const BoxObstacle& box : scenario_.world.obstacles) add_box(patches_, box);
  humanoid_patch_index_ = patches_.size();
  patches_.resize(patches_.size() + 2);  // the humanoid's back and marker, posed per frame
}

void SimWorld::step(double dt_s) noexcept {
  if (!(dt_s > 0.0)) return;
  step_ticks(static_cast<std::uint64_t>(std::llround(dt_s / (static_cast<double>(kTickNs) * 1e-9))));
}

void SimWorld::step_ticks(std::uint64_t ticks) noexcept {
  for (std::uint64_t i = 0; i < ticks; ++i) tick();
  bus_->set_time_ns(time_ns_);
  bus_->deliver();
}

void SimWorld::tick() noexcept {
  bus_->set_time_ns(time_ns_);
  bus_->deliver();
  if (irtrans_) {
    try {
      irtrans_->poll(0, on_ir_command_);
    } catch (...) {
      // poll() only throws if the handler does; ours does not.
    }
  }
  wheel_left_->tick();
  wheel_right_->tick();
  pan_tilt_->tick();
  const double left = wheel_left_->wheel_angle_rad(), right = wheel_right_->wheel_angle_rad();
  robot_.advance({right - last_angle_right_rad_, left - last_angle_left_rad_});
  last_angle_left_rad_ = left;
  last_angle_right_rad_ = right;
  const double dt_s = static_cast<double>(kTickNs) * 1e-9;
  humanoid_.step(time_s(), dt_s);
  time_ns_ += kTickNs;
}

Eigen::Isometry3d SimWorld::T_world_floor_camera() const noexcept {
  return to_isometry(robot_.pose()) * T_robot_floor_camera_;
}

Eigen::Isometry3d SimWorld::T_world_marker_camera() const noexcept {
  return to_isometry(robot_.pose()) * T_robot_marker_camera(scenario_.world.camera_marker, pan_rad(), tilt_rad());
}

Eigen::Isometry3d SimWorld::T_world_marker() const noexcept {
  return T_world_marker_on_humanoid(to_isometry(humanoid_.pose()), options_.humanoid_look);
}

void SimWorld::pose_humanoid_patches() noexcept {
  const std::array<FlatPatch, 2> humanoid =
      humanoid_patches(to_isometry(humanoid_.pose()), options_.humanoid_look, options_.marker_look);
  std::copy(humanoid.begin(), humanoid.end(), patches_.begin() + static_cast<std::ptrdiff_t>(humanoid_patch_index_));
}

std::uint32_t SimWorld::frame_seed() noexcept { return low32(mix(sub_seed(seed_, Stream::kFrames) + frames_++)); }

void SimWorld::render_floor(cv::Mat& gray) {
  pose_humanoid_patches();
  floor_camera_.render(T_world_floor_camera(), patches_, scenario_.scenario.camera_floor.noise_sigma_gray, frame_seed(),
                       gray);
}

void SimWorld::render_marker(cv::Mat& bgr) {
  pose_humanoid_patches();
  marker_camera_.render(T_world_marker_camera(), patches_, scenario_.world.camera_marker.noise_sigma_gray, frame_seed(),
                        bgr);
}

Scene SimWorld::reference_scene() const {
  Scene scene;
  scene.planes.push_back(make_floor_plane(scenario_.scenario.floor.lines, scenario_.scenario.floor.appearance));
  for (std::size_t i = 0; i < humanoid_patch_index_; ++i) scene.planes.push_back(to_scene_plane(patches_[i]));
  add_humanoid_with_marker(scene, to_isometry(humanoid_.pose()), options_.humanoid_look, options_.marker_look);
  scene.background_bgr = kBackgroundBgr;
  return scene;
}

void SimWorld::render_reference(SimCamera camera, cv::Mat& out) const {
  RenderOptions o;
  if (camera == SimCamera::kFloor) {
    o.supersample = scenario_.scenario.camera_floor.supersample;
    o.gray_output = true;
    render(k_floor_, T_world_floor_camera(), reference_scene(), o, out);
  } else {
    o.supersample = scenario_.world.camera_marker.supersample;
    render(k_marker_, T_world_marker_camera(), reference_scene(), o, out);
  }
}

std::uint16_t SimWorld::irtrans_port() const noexcept { return irtrans_ ? irtrans_->port() : 0; }

std::uint64_t SimWorld::ir_commands_received() const noexcept { return irtrans_ ? irtrans_->commands_accepted() : 0; }

bool SimWorld::set_irtrans_available(bool available) noexcept {
  return irtrans_ ? irtrans_->set_available(available) : !available;
}

int SimWorld::ir_clients() const noexcept { return irtrans_ ? irtrans_->clients() : 0; }

bool SimWorld::wait_ir_commands(std::uint64_t count, int timeout_ms) {
  if (!irtrans_) return count == 0;
  return serve_ir_until([&] { return irtrans_->commands_accepted() >= count; }, timeout_ms);
}

bool SimWorld::serve_ir_until(const std::function<bool()>& done, int timeout_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!done()) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return false;
    // Non-blocking poll and a short sleep: done() is often true within
    // microseconds (a pass with nothing to send), so never block for a poll.
    if (irtrans_) irtrans_->poll(0, on_ir_command_);
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
  return true;
}

}  // namespace coopnav::sim
