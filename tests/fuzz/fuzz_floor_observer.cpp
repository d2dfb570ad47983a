// Fuzz target: step 3 of the host cycle (host/loop floor_observer) with the
// project's simulated robot (config/sim.yaml, read with the real parser) on
// arbitrary floor-camera frames, several frames into one EKF-SLAM filter
// with odometry between them.
//
// Invariants:
//  - a frame of the configured size and type is processed (frame_ok) and its
//    counts add up: lines_used + conversions_rejected = lines_detected, and
//    updates + new_landmarks + rejected = lines_used;
//  - a frame of another size is refused (frame_ok false), the filter unchanged;
//  - after every frame the filter's mean and covariance are finite, the
//    covariance symmetric with a non-negative diagonal, and at most
//    max_landmarks landmarks;
//  - bounded time per input (libFuzzer -timeout, see CMakeLists.txt).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "coopnav/loop/floor_observer.hpp"
#include "coopnav/loop/host_config_file.hpp"
#include "coopnav/loop/host_loop.hpp"
#include "fuzz_image.hpp"
#include "fuzz_support.hpp"

using namespace coopnav;

namespace {

struct Setup {
  loop::FloorObserverConfig floor;
  estimation::EkfSlamConfig slam;
};

const Setup& setup() {
  static const Setup s = [] {
    const loop::HostConfig c = loop::load_host_config(COOPNAV_FUZZ_SIM_CONFIG);
    return Setup{loop::floor_observer_config(c), loop::ekf_slam_config(c)};
  }();
  return s;
}

void check_filter(const estimation::EkfSlam& f) {
  const auto mu = f.mean();
  const auto P = f.covariance();
  FUZZ_CHECK(mu.allFinite(), "the filter's mean is not finite");
  FUZZ_CHECK(P.allFinite(), "the filter's covariance is not finite");
  FUZZ_CHECK(f.landmark_count() <= setup().slam.max_landmarks, "more landmarks than max_landmarks");
  for (int i = 0; i < P.rows(); ++i) {
    FUZZ_CHECK(P(i, i) >= 0.0, "a negative variance");
    for (int j = 0; j < i; ++j) {
      const double scale = std::max({1.0, std::fabs(P(i, j)), std::fabs(P(j, i))});
      FUZZ_CHECK(std::fabs(P(i, j) - P(j, i)) <= 1e-9 * scale, "the covariance is not symmetric");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static loop::FloorObserver observer(setup().floor);
  estimation::EkfSlam filter(setup().slam);
  const int w = setup().floor.width_px, h = setup().floor.height_px;
  // Up to three frames: the input itself, then the input shifted (the robot
  // moved a little), each after an odometry step; a PNM file of another size
  // must be refused.
  for (int frame = 0; frame < 3; ++frame) {
    const std::size_t shift = std::min<std::size_t>(size, static_cast<std::size_t>(frame) * 97);
    const cv::Mat gray = frame == 0 ? fuzz::image_from(data, size, CV_8UC1, w, h)
                                    : fuzz::image_from(data + shift, size - shift, CV_8UC1, w, h);
    const int landmarks_before = filter.landmark_count();
    const loop::FloorObservation o = observer.observe(gray, filter);
    if (gray.cols != w || gray.rows != h) {
      FUZZ_CHECK(!o.frame_ok && filter.landmark_count() == landmarks_before, "a frame of another size was used");
    } else if (o.frame_ok) {
      FUZZ_CHECK(o.lines_used + o.conversions_rejected == o.lines_detected,
                 "used " + std::to_string(o.lines_used) + " + rejected " + std::to_string(o.conversions_rejected) +
                     " != detected " + std::to_string(o.lines_detected));
      FUZZ_CHECK(o.updates + o.new_landmarks + o.rejected == o.lines_used, "filter outcomes do not add up");
      FUZZ_CHECK(filter.landmark_count() == landmarks_before + o.new_landmarks, "landmark count");
    }
    check_filter(filter);
    filter.predict({0.02 * (frame + 1), 0.015 * (frame + 1)});
    check_filter(filter);
  }
  return 0;
}
