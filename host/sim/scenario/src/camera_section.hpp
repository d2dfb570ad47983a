// Internal to host/sim: the keys the scenario's two simulated cameras
// (camera_floor in scenario.cpp, camera_marker in world_spec.cpp) read the
// same way. Start-up code: throws ConfigError naming the file, line and key.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include <cmath>

#include "coopnav/common/angles.hpp"
#include "coopnav/common/camera_model.hpp"
#include "coopnav/common/yaml_reader.hpp"

namespace coopnav::sim::detail {

// width_px, height_px in [8, 4096]; hfov_deg in [1, 170] (returned in radians).
inline void read_camera_image(const YamlReader& r, const YAML::Node& n, const std::string& key, int& width_px,
                              int& height_px, double& hfov_rad) {
  width_px = r.integer(n, key, "width_px");
  height_px = r.integer(n, key, "height_px");
  r.in_range(n, key, "width_px", width_px, 8, 4096);
  r.in_range(n, key, "height_px", height_px, 8, 4096);
  const double hfov_deg = r.number(n, key, "hfov_deg");
  r.in_range(n, key, "hfov_deg", hfov_deg, 1.0, 170.0);
  hfov_rad = deg_to_rad(hfov_deg);
}

// k1, k2, p1, p2, k3: OpenCV's lens distortion (each optional, default 0; finite).
inline void read_camera_distortion(const YamlReader& r, const YAML::Node& n, const std::string& key, double& k1,
                                   double& k2, double& p1, double& p2, double& k3) {
  k1 = r.number_or(n, key, "k1", 0.0);
  k2 = r.number_or(n, key, "k2", 0.0);
  p1 = r.number_or(n, key, "p1", 0.0);
  p2 = r.number_or(n, key, "p2", 0.0);
  k3 = r.number_or(n, key, "k3", 0.0);
}

// noise_sigma_gray in [0, 100] (default 0); supersample in [1, 8] (default: as given).
inline void read_camera_rendering(const YamlReader& r, const YAML::Node& n, const std::string& key,
                                  double& noise_sigma_gray, int& supersample) {
  noise_sigma_gray = r.number_or(n, key, "noise_sigma_gray", 0.0);
  r.in_range(n, key, "noise_sigma_gray", noise_sigma_gray, 0.0, 100.0);
  supersample = r.integer_or(n, key, "supersample", supersample);
  r.in_range(n, key, "supersample", supersample, 1, 8);
}

// The intrinsics a camera section describes (floor or marker camera: both
// have width_px, height_px, hfov_rad and k1, k2, p1, p2, k3): a centred
// pinhole of that horizontal field of view, square pixels, and the lens.
template <typename CameraSpec>
CameraIntrinsics centred_intrinsics(const CameraSpec& spec) noexcept {
  CameraIntrinsics k;
  k.width_px = spec.width_px;
  k.height_px = spec.height_px;
  k.fx = k.fy = (spec.width_px / 2.0) / std::tan(spec.hfov_rad / 2.0);
  k.cx = (spec.width_px - 1) / 2.0;
  k.cy = (spec.height_px - 1) / 2.0;
  k.k1 = spec.k1;
  k.k2 = spec.k2;
  k.p1 = spec.p1;
  k.p2 = spec.p2;
  k.k3 = spec.k3;
  return k;
}

}  // namespace coopnav::sim::detail
