// Internal to host/sim: the keys the scenario's two simulated cameras
// (camera_floor in scenario.cpp, camera_marker in world_spec.cpp) read the
// same way. Start-up code: throws ConfigError naming the file, line and key.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "coopnav/common/angles.hpp"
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

// noise_sigma_gray in [0, 100] (default 0); supersample in [1, 8] (default: as given).
inline void read_camera_rendering(const YamlReader& r, const YAML::Node& n, const std::string& key,
                                  double& noise_sigma_gray, int& supersample) {
  noise_sigma_gray = r.number_or(n, key, "noise_sigma_gray", 0.0);
  r.in_range(n, key, "noise_sigma_gray", noise_sigma_gray, 0.0, 100.0);
  supersample = r.integer_or(n, key, "supersample", supersample);
  r.in_range(n, key, "supersample", supersample, 1, 8);
}

}  // namespace coopnav::sim::detail
