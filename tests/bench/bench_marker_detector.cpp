// Rhombus detector time per frame at three resolutions (tracking from the
// previous centroid, and acquisition from no seed), against an OpenCV
// pipeline doing the same job in the same process: membership image
// (cv::transform), threshold, cv::findContours, cv::approxPolyDP to four
// corners. Also the vertex error of both against the rendered truth.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "coopnav/common/angles.hpp"
#include "coopnav/sim/marker_renderer.hpp"
#include "coopnav/sim/scene_renderer.hpp"
#include "coopnav/vision/rhombus_detector.hpp"

using namespace coopnav;

namespace {

constexpr int kFrames = 2000;

CameraIntrinsics camera_of_width(int width_px) {
  CameraIntrinsics k;
  k.width_px = width_px;
  k.height_px = width_px * 3 / 4;
  k.fx = k.fy = 0.9375 * width_px;
  k.cx = (width_px - 1) / 2.0;
  k.cy = (k.height_px - 1) / 2.0;
  return k;
}

struct Frame {
  cv::Mat image;
  std::array<Eigen::Vector2d, 4> truth;
};

// The humanoid turned 20°, 1.4 m in front of the camera, at marker height.
Frame render_frame(const CameraIntrinsics& k) {
  const sim::HumanoidLook body;
  const sim::RhombusMarkerLook look;
  Eigen::Isometry3d T_world_humanoid = Eigen::Isometry3d::Identity();
  T_world_humanoid.linear() = Eigen::AngleAxisd(deg_to_rad(20.0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();
  T_world_camera.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  T_world_camera.translation() = Eigen::Vector3d(-1.4, 0.0, body.mount.centre_height_m);
  sim::Scene scene;
  scene.background_bgr = cv::Vec3f(0.75f, 0.72f, 0.70f);
  scene.planes.push_back(sim::make_plain_floor(cv::Vec3f(0.55f, 0.55f, 0.55f)));
  sim::add_humanoid_with_marker(scene, T_world_humanoid, body, look);
  sim::RenderOptions o;
  o.supersample = 3;
  o.noise_sigma_gray_levels = 2.0;
  o.blur_sigma_px = 0.7;
  o.lighting_gradient_u = 0.3;
  Frame f;
  sim::render(k, T_world_camera, scene, o, f.image);
  sim::true_vertices_px(k, T_world_camera, sim::T_world_marker_on_humanoid(T_world_humanoid, body), look.geometry,
                        f.truth);
  return f;
}

double rms_error(const std::array<Eigen::Vector2d, 4>& v, const std::array<Eigen::Vector2d, 4>& truth) {
  double s = 0.0;
  for (std::size_t i = 0; i < 4; ++i) s += (v[i] - truth[i]).squaredNorm();
  return std::sqrt(s / 4.0);
}

// The OpenCV reference: score image, threshold, largest contour, 4-gon.
struct OpenCvReference {
  cv::Mat score, binary;
  std::vector<std::vector<cv::Point>> contours;
  std::vector<cv::Point> quad;
  bool detect(const cv::Mat& bgr, std::array<Eigen::Vector2d, 4>& v) {
    const vision::RhombusMembership m = vision::RhombusMembership::red_on_neutral();
    cv::transform(bgr, score, cv::Matx13f(m.weight_b, m.weight_g, m.weight_r));
    cv::threshold(score, binary, m.threshold, 255, cv::THRESH_BINARY);
    binary.convertTo(binary, CV_8U);
    cv::findContours(binary, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    std::size_t best = contours.size();
    double best_area = 0.0;
    for (std::size_t i = 0; i < contours.size(); ++i) {
      const double a = cv::contourArea(contours[i]);
      if (a > best_area) best_area = a, best = i;
    }
    if (best == contours.size()) return false;
    cv::approxPolyDP(contours[best], quad, 0.04 * cv::arcLength(contours[best], true), true);
    if (quad.size() != 4) return false;
    // Order left, top, right, bottom.
    std::array<Eigen::Vector2d, 4> q;
    for (std::size_t i = 0; i < 4; ++i) q[i] = Eigen::Vector2d(quad[i].x, quad[i].y);
    auto pick = [&](auto better) {
      std::size_t b = 0;
      for (std::size_t i = 1; i < 4; ++i)
        if (better(q[i], q[b])) b = i;
      return q[b];
    };
    v[0] = pick([](const auto& a, const auto& b) { return a.x() < b.x(); });
    v[1] = pick([](const auto& a, const auto& b) { return a.y() < b.y(); });
    v[2] = pick([](const auto& a, const auto& b) { return a.x() > b.x(); });
    v[3] = pick([](const auto& a, const auto& b) { return a.y() > b.y(); });
    return true;
  }
};

template <typename F>
double us_per_frame(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) f();
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / kFrames;
}

}  // namespace

int main() {
  std::printf(
      "Rhombus detector per frame (%d frames each), marker 1.4 m away turned 20 deg, noise 2 gray levels, blur 0.7 "
      "px\n",
      kFrames);
  for (const int width : {160, 320, 640}) {
    const CameraIntrinsics k = camera_of_width(width);
    const Frame f = render_frame(k);
    vision::RhombusDetector detector;
    vision::RhombusDetection d;
    if (detector.detect(f.image, d) != vision::RhombusStatus::kFound) {
      std::printf("  %dx%d: not found (%s)\n", k.width_px, k.height_px, vision::to_string(detector.last_reject()));
      continue;
    }
    const double ours_rms = rms_error(d.vertices_px, f.truth);
    volatile int sink = 0;
    const double tracking_us = us_per_frame([&] { sink = sink + static_cast<int>(detector.detect(f.image, d)); });
    const double acquire_us = us_per_frame([&] {
      detector.reset_tracking();
      sink = sink + static_cast<int>(detector.detect(f.image, d));
    });
    OpenCvReference ref;
    std::array<Eigen::Vector2d, 4> rv{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                      Eigen::Vector2d::Zero()};
    const bool ref_ok = ref.detect(f.image, rv);
    const double ref_us = us_per_frame([&] { sink = sink + static_cast<int>(ref.detect(f.image, rv)); });
    std::printf(
        "  %3dx%-3d marker %3.0f px wide: tracking %7.1f us, acquiring %7.1f us, RMS %.3f px | OpenCV "
        "contours+approxPolyDP %7.1f us, RMS %s | ratio OpenCV/tracking %.1f, OpenCV/acquiring %.1f\n",
        k.width_px, k.height_px, (f.truth[2] - f.truth[0]).norm(), tracking_us, acquire_us, ours_rms, ref_us,
        ref_ok ? cv::format("%.3f px", rms_error(rv, f.truth)).c_str() : "n/a", ref_us / tracking_us,
        ref_us / acquire_us);
  }
  return 0;
}
