// Shared by the world simulator tests: a small scenario and a host-side CAN helper.
#pragma once

#include <cstdint>
#include <string>
#include <thread>

#include "coopnav/ir/ir_link.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/shared/can_port.hpp"
#include "coopnav/sim/world.hpp"
#include "coopnav/sim/world_spec.hpp"

namespace coopnav::sim::test {

// A 3 x 3 m floor with a 0.5 m grid, the humanoid 0.9 m ahead of the robot
// facing away (its back and marker towards the robot), one box to the left.
inline std::string world_yaml(double radius_right_error = 0.0, double radius_left_error = 0.0,
                              double baseline_error = 0.0, double slip_sigma = 0.0) {
  return std::string(
             "seed: 7\n"
             "floor:\n"
             "  grid: {spacing_x_m: 0.5, spacing_y_m: 0.5, count_x: 9, count_y: 9, origin_x_m: -2.0, origin_y_m: -2.0, "
             "rotation_deg: 0}\n"
             "  line_width_m: 0.02\n"
             "robot:\n"
             "  start: {x_m: 0.1, y_m: 0.2, yaw_deg: 0}\n"
             "  path: [{forward_m: 1.0}]\n"
             "camera_floor: {width_px: 64, height_px: 48, hfov_deg: 60, mount: {x_m: 0.1, y_m: 0.0, z_m: 0.3, "
             "pitch_deg: 60}, supersample: 2, noise_sigma_gray: 2.0}\n"
             "odometry:\n"
             "  wheel_radius_m: 0.03\n"
             "  baseline_m: 0.25\n"
             "  ticks_per_rev: 2048\n"
             "  wheel_radius_right_error: ") +
         std::to_string(radius_right_error) + "\n  wheel_radius_left_error: " + std::to_string(radius_left_error) +
         "\n  baseline_error: " + std::to_string(baseline_error) + "\n  slip_sigma: " + std::to_string(slip_sigma) +
         "\n"
         "humanoid:\n"
         "  start: {x_m: 1.0, y_m: 0.2, yaw_deg: 0}\n"
         "  command_latency_s: 0.1\n"
         "obstacles:\n"
         "  - {x_m: 1.0, y_m: 1.0, yaw_deg: 30, length_m: 0.3, width_m: 0.2, height_m: 0.25, gray: 0.5}\n"
         "camera_marker:\n"
         "  width_px: 80\n"
         "  height_px: 60\n"
         "  hfov_deg: 60\n"
         "  mount: {x_m: 0.05, y_m: 0.0, z_m: 0.30, forward_m: 0.03, up_m: 0.05}\n"
         "  supersample: 2\n"
         "  noise_sigma_gray: 2.0\n";
}

inline WorldScenario world_scenario(double radius_right_error = 0.0, double radius_left_error = 0.0,
                                    double baseline_error = 0.0, double slip_sigma = 0.0) {
  return parse_world_scenario(world_yaml(radius_right_error, radius_left_error, baseline_error, slip_sigma),
                              "world_test.yaml");
}

inline bool send_wheel_velocity(CanPort& port, std::uint8_t node, float velocity_rad_s, std::uint8_t counter) {
  proto::WheelVelocityCmd cmd;
  cmd.velocity_setpoint_rad_s = velocity_rad_s;
  cmd.counter = counter;
  CanFrame frame;
  if (proto::encode(cmd, node, frame) != proto::EncodeStatus::kOk) return false;
  return port.send(frame, 0) == CanStatus::kOk;
}

inline bool send_pan_tilt(CanPort& port, float pan_rad, float tilt_rad) {
  proto::PanTiltCmd cmd;
  cmd.pan_angle_rad = pan_rad;
  cmd.tilt_angle_rad = tilt_rad;
  CanFrame frame;
  if (proto::encode(cmd, frame) != proto::EncodeStatus::kOk) return false;
  return port.send(frame, 0) == CanStatus::kOk;
}

// The real IR client, configured for lock-step simulation: no wall-clock
// repeats (each command is sent once, so the host can count what it sent).
inline ir::IrLinkConfig lockstep_link(std::uint16_t port) {
  ir::IrLinkConfig c;
  c.port = port;
  c.repeat_period_ns = 3'600'000'000'000;  // an hour
  c.poll_period_ns = 1'000'000;
  c.reply_timeout_ms = 200;
  return c;
}

// IrLink::start() waits for the server's answer to its first `stop`, so the
// world must serve meanwhile: start it on a helper thread. Returns true when
// the link is up and the world has received that `stop` (command 1).
inline bool start_link(SimWorld& world, ir::IrLink& link) {
  bool started = false;
  std::thread starter([&link, &started] {
    try {
      link.start();
      started = true;
    } catch (const std::exception&) {
    }
  });
  const bool received = world.wait_ir_commands(world.ir_commands_received() + 1, 5000);
  starter.join();
  return started && received;
}

}  // namespace coopnav::sim::test
