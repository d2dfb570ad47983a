// bench_world: speed of the lock-step world simulator.
//  - step(): simulated seconds per wall second (the real-time factor; the
//    reference is the wall clock the --realtime mode would pace it to), with
//    the three firmware cores, the plants, the bus and the IRTrans poll, while
//    a host node commands the wheels and the head every 20 ms;
//  - render_floor() / render_marker(): milliseconds per frame at 160x120 and
//    320x240, supersample 2.
#include <chrono>
#include <cstdio>
#include <string>

#include <opencv2/core.hpp>

#include "coopnav/protocol.hpp"
#include "coopnav/sim/world.hpp"

namespace {

std::string yaml(int w, int h) {
  const std::string size = "width_px: " + std::to_string(w) + ", height_px: " + std::to_string(h);
  return "seed: 1\n"
         "floor:\n"
         "  grid: {spacing_x_m: 0.5, spacing_y_m: 0.5, count_x: 9, count_y: 9, origin_x_m: -2.0, origin_y_m: -2.0, "
         "rotation_deg: 0}\n"
         "robot:\n  start: {x_m: 0.1, y_m: 0.2, yaw_deg: 0}\n  path: [{forward_m: 1.0}]\n"
         "camera_floor: {" +
         size +
         ", hfov_deg: 60, mount: {x_m: 0.1, y_m: 0.0, z_m: 0.3, pitch_deg: 60}, "
         "supersample: 2, noise_sigma_gray: 2.0}\n"
         "odometry: {wheel_radius_m: 0.03, baseline_m: 0.25, ticks_per_rev: 2048, wheel_radius_right_error: 0.01, "
         "wheel_radius_left_error: -0.01, baseline_error: 0.02, slip_sigma: 0.02}\n"
         "humanoid:\n  start: {x_m: 1.0, y_m: 0.2, yaw_deg: 0}\n"
         "obstacles:\n  - {x_m: 1.0, y_m: 1.0, yaw_deg: 30, length_m: 0.3, width_m: 0.2, height_m: 0.25}\n"
         "camera_marker: {" +
         size +
         ", hfov_deg: 60, mount: {x_m: 0.05, y_m: 0.0, z_m: 0.30}, supersample: 2, "
         "noise_sigma_gray: 2.0}\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main() {
  namespace proto = coopnav::proto;
  {
    coopnav::sim::SimWorld world(coopnav::sim::parse_world_scenario(yaml(160, 120), "bench.yaml"), 1);
    constexpr int kCycles = 1000;  // 20 s simulated
    std::uint8_t counter = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kCycles; ++i) {
      for (std::uint8_t node : {proto::kNodeWheelL, proto::kNodeWheelR}) {
        proto::WheelVelocityCmd cmd;
        cmd.velocity_setpoint_rad_s = node == proto::kNodeWheelL ? 4.0F : 5.0F;
        cmd.counter = counter;
        coopnav::CanFrame f;
        if (proto::encode(cmd, node, f) == proto::EncodeStatus::kOk) world.host_bus_node().send(f, 0);
      }
      ++counter;
      world.step(0.02);
      coopnav::CanFrame f;
      while (world.host_bus_node().receive(f, 0) == coopnav::CanStatus::kOk) {
      }
    }
    const double wall_s = seconds_since(t0);
    std::printf("world step: %.1f s simulated in %.3f s wall: real-time factor %.1f (%.2f us per 1 ms tick)\n",
                world.time_s(), wall_s, world.time_s() / wall_s, wall_s / static_cast<double>(world.ticks()) * 1e6);
  }
  for (const int w : {160, 320}) {
    const int h = w * 3 / 4;
    coopnav::sim::SimWorld world(coopnav::sim::parse_world_scenario(yaml(w, h), "bench.yaml"), 1);
    cv::Mat gray, bgr;
    constexpr int kFrames = 5;
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kFrames; ++i) world.render_floor(gray);
    const double floor_ms = seconds_since(t0) / kFrames * 1e3;
    t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < kFrames; ++i) world.render_marker(bgr);
    const double marker_ms = seconds_since(t0) / kFrames * 1e3;
    std::printf("render %dx%d supersample 2: floor %.1f ms/frame, marker %.1f ms/frame (%.2f frames/s for both)\n", w,
                h, floor_ms, marker_ms, 1e3 / (floor_ms + marker_ms));
  }
  return 0;
}
