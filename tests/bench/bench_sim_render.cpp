// bench_sim_render: milliseconds per frame of the world simulator's cameras,
// the fast path (SimWorld::render_floor / render_marker: CameraFrameRenderer)
// against the reference ray caster on the same scene in the same process
// (SimWorld::render_reference: sim::render, one ray per sub-sample against
// every plane, std::function shades, no pixel noise).
//
// Scene: the world tests' 0.5 m grid (18 lines), the humanoid 0.9 m ahead
// with its marker, a box to the left; 160x120 and 320x240, supersample 2,
// pixel noise 2 levels. Marker camera views: the humanoid ahead, and panned
// towards the box (box faces and humanoid both in view).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include <opencv2/core.hpp>

#include "coopnav/protocol.hpp"
#include "coopnav/sim/camera_frame_renderer.hpp"
#include "coopnav/sim/camera_rig.hpp"
#include "coopnav/sim/marker_renderer.hpp"
#include "coopnav/sim/world.hpp"

namespace {

namespace sim = coopnav::sim;

std::string yaml(int w, int h) {
  const std::string size = "width_px: " + std::to_string(w) + ", height_px: " + std::to_string(h);
  return "seed: 1\n"
         "floor:\n"
         "  grid: {spacing_x_m: 0.5, spacing_y_m: 0.5, count_x: 9, count_y: 9, origin_x_m: -2.0, origin_y_m: -2.0, "
         "rotation_deg: 0}\n"
         "  line_width_m: 0.02\n"
         "robot:\n  start: {x_m: 0.1, y_m: 0.2, yaw_deg: 0}\n  path: [{forward_m: 1.0}]\n"
         "camera_floor: {" +
         size +
         ", hfov_deg: 60, mount: {x_m: 0.1, y_m: 0.0, z_m: 0.3, pitch_deg: 60}, "
         "supersample: 2, noise_sigma_gray: 2.0}\n"
         "odometry: {wheel_radius_m: 0.03, baseline_m: 0.25, ticks_per_rev: 2048, wheel_radius_right_error: 0.0, "
         "wheel_radius_left_error: 0.0, baseline_error: 0.0, slip_sigma: 0.0}\n"
         "humanoid:\n  start: {x_m: 1.0, y_m: 0.2, yaw_deg: 0}\n"
         "obstacles:\n  - {x_m: 1.0, y_m: 1.0, yaw_deg: 30, length_m: 0.3, width_m: 0.2, height_m: 0.25, gray: 0.5}\n"
         "camera_marker: {" +
         size +
         ", hfov_deg: 60, mount: {x_m: 0.05, y_m: 0.0, z_m: 0.30}, supersample: 2, "
         "noise_sigma_gray: 2.0}\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void point_head(sim::SimWorld& world, float pan_rad, float tilt_rad) {
  for (int i = 0; i < 50; ++i) {  // 1 s: the servos reach the angles
    coopnav::proto::PanTiltCmd cmd;
    cmd.pan_angle_rad = pan_rad;
    cmd.tilt_angle_rad = tilt_rad;
    coopnav::CanFrame f;
    if (coopnav::proto::encode(cmd, f) == coopnav::proto::EncodeStatus::kOk) world.host_bus_node().send(f, 0);
    world.step(0.02);
    while (world.host_bus_node().receive(f, 0) == coopnav::CanStatus::kOk) {
    }
  }
}

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// Milliseconds per frame of `frames` calls of f: wall clock and process CPU
// time (all threads; the two cores are shared, so CPU time is the steadier figure).
struct Cost {
  double wall_ms, cpu_ms;
};
template <typename F>
Cost ms_per_frame(int frames, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = process_cpu_s();
  for (int i = 0; i < frames; ++i) f();
  return {seconds_since(t0) / frames * 1e3, (process_cpu_s() - c0) / frames * 1e3};
}

void print(const char* what, int w, int h, const Cost& fast, const Cost& reference) {
  std::printf("%dx%d N=2 %-34s fast %6.2f ms/frame (CPU %6.2f), reference %7.1f ms/frame (CPU %7.1f), ratio %5.1fx\n",
              w, h, what, fast.wall_ms, fast.cpu_ms, reference.wall_ms, reference.cpu_ms,
              reference.cpu_ms / fast.cpu_ms);
}

}  // namespace

int main() {
  for (const int w : {160, 320}) {
    const int h = w * 3 / 4;
    sim::SimWorldOptions options;
    options.irtrans = false;
    sim::SimWorld world(sim::parse_world_scenario(yaml(w, h), "bench.yaml"), 1, options);
    cv::Mat gray, bgr, reference;
    const int fast_frames = 50, reference_frames = w == 160 ? 2 : 1;
    const Cost floor_fast = ms_per_frame(fast_frames, [&] { world.render_floor(gray); });
    const Cost floor_ref =
        ms_per_frame(reference_frames, [&] { world.render_reference(sim::SimCamera::kFloor, reference); });
    print("floor camera (gray)", w, h, floor_fast, floor_ref);
    const double box_bearing = std::atan2(1.0 - 0.2, 1.0 - 0.1);
    for (const double pan : {0.0, box_bearing}) {
      point_head(world, static_cast<float>(pan), 0.1F);
      const Cost marker_fast = ms_per_frame(fast_frames, [&] { world.render_marker(bgr); });
      const Cost marker_ref =
          ms_per_frame(reference_frames, [&] { world.render_reference(sim::SimCamera::kMarker, reference); });
      print(pan == 0.0 ? "marker camera (BGR), humanoid ahead" : "marker camera (BGR), box and humanoid", w, h,
            marker_fast, marker_ref);
      // Break-down: the same frame without any patch (floor only) and with the humanoid's two.
      sim::CameraFrameOptions o;
      o.supersample = 2;
      sim::CameraFrameRenderer floor_only(world.marker_camera_intrinsics(), o, world.scenario().scenario.floor.lines,
                                          world.scenario().scenario.floor.appearance);
      const auto humanoid = sim::humanoid_patches(coopnav::to_isometry(world.T_world_humanoid()), sim::HumanoidLook{},
                                                  sim::RhombusMarkerLook{});
      const Cost no_patch =
          ms_per_frame(fast_frames, [&] { floor_only.render(world.T_world_marker_camera(), {}, 2.0, 1, bgr); });
      const Cost with_humanoid =
          ms_per_frame(fast_frames, [&] { floor_only.render(world.T_world_marker_camera(), humanoid, 2.0, 1, bgr); });
      std::printf("    break-down: floor only %.2f ms (CPU %.2f), + humanoid patches %.2f ms (CPU %.2f, %zu samples)\n",
                  no_patch.wall_ms, no_patch.cpu_ms, with_humanoid.wall_ms, with_humanoid.cpu_ms,
                  floor_only.patch_samples());
    }
  }
  return 0;
}
