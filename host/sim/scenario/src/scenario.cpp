#include "coopnav/sim/scenario.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "camera_section.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/common/yaml_file.hpp"
#include "coopnav/common/yaml_reader.hpp"

namespace coopnav::sim {
namespace {

using Reader = YamlReader;

std::vector<FloorLine> parse_lines(const Reader& r, const YAML::Node& lines) {
  if (!lines.IsSequence()) r.fail(lines, "floor.lines", "expected a list of {rho_m, alpha_deg}");
  if (lines.size() > kMaxFloorLines) {
    r.fail(
        lines, "floor.lines",
        "at most " + std::to_string(kMaxFloorLines) + " lines (a floor has tens), got " + std::to_string(lines.size()));
  }
  std::vector<FloorLine> out;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string key = "floor.lines[" + std::to_string(i) + "]";
    const YAML::Node l = lines[i];
    r.check_keys(l, key, {"rho_m", "alpha_deg"});
    out.push_back(canonical_line({r.number(l, key, "rho_m"), deg_to_rad(r.number(l, key, "alpha_deg"))}));
  }
  if (out.empty()) r.fail(lines, "floor.lines", "needs at least one line");
  return out;
}

FloorGrid parse_grid(const Reader& r, const YAML::Node& g) {
  const std::string key = "floor.grid";
  r.check_keys(g, key,
               {"spacing_x_m", "spacing_y_m", "count_x", "count_y", "origin_x_m", "origin_y_m", "rotation_deg"});
  FloorGrid grid;
  grid.spacing_x_m = r.number(g, key, "spacing_x_m");
  grid.spacing_y_m = r.number(g, key, "spacing_y_m");
  grid.count_x = r.integer(g, key, "count_x");
  grid.count_y = r.integer(g, key, "count_y");
  grid.origin_x_m = r.number(g, key, "origin_x_m");
  grid.origin_y_m = r.number(g, key, "origin_y_m");
  grid.rotation_rad = deg_to_rad(r.number(g, key, "rotation_deg"));
  r.positive(g, key, "spacing_x_m", grid.spacing_x_m);
  r.positive(g, key, "spacing_y_m", grid.spacing_y_m);
  r.in_range(g, key, "count_x", grid.count_x, 0, static_cast<int>(kMaxFloorLines));
  r.in_range(g, key, "count_y", grid.count_y, 0, static_cast<int>(kMaxFloorLines));
  if (grid.count_x + grid.count_y == 0) r.fail(g, key, "needs at least one line");
  if (grid.count_x + grid.count_y > static_cast<int>(kMaxFloorLines))
    r.fail(g, key, "count_x + count_y: at most " + std::to_string(kMaxFloorLines) + " lines");
  return grid;
}

FloorLighting parse_lighting(const Reader& r, const YAML::Node& n) {
  const std::string key = "floor.lighting";
  r.check_keys(n, key, {"gradient_per_m", "gradient_deg", "min_light", "shadow"});
  FloorLighting l;
  l.gradient_per_m = r.number_or(n, key, "gradient_per_m", 0.0);
  r.in_range(n, key, "gradient_per_m", l.gradient_per_m, 0.0, 10.0);
  l.gradient_rad = deg_to_rad(r.number_or(n, key, "gradient_deg", 0.0));
  r.in_range(n, key, "gradient_deg", rad_to_deg(l.gradient_rad), -360.0, 360.0);
  l.min_light = r.number_or(n, key, "min_light", l.min_light);
  r.in_range(n, key, "min_light", l.min_light, 0.01, 1.0);
  if (const YAML::Node s = n["shadow"]) {
    const std::string ks = key + ".shadow";
    r.check_keys(s, ks, {"rho_m", "alpha_deg", "light"});
    l.shadow = true;
    l.shadow_rho_m = r.number(s, ks, "rho_m");
    r.in_range(s, ks, "rho_m", l.shadow_rho_m, -1000.0, 1000.0);  // a floor within a kilometre
    l.shadow_alpha_rad = deg_to_rad(r.number(s, ks, "alpha_deg"));
    r.in_range(s, ks, "alpha_deg", rad_to_deg(l.shadow_alpha_rad), -360.0, 360.0);
    l.shadow_light = r.number(s, ks, "light");
    r.in_range(s, ks, "light", l.shadow_light, 0.01, 1.0);
  }
  return l;
}

FloorSpec parse_floor(const Reader& r, const YAML::Node& f) {
  r.check_keys(f, "floor", {"lines", "grid", "line_width_m", "tile_gray", "line_gray", "lighting"});
  FloorSpec spec;
  const bool has_lines = static_cast<bool>(f["lines"]), has_grid = static_cast<bool>(f["grid"]);
  if (has_lines == has_grid) r.fail(f, "floor.lines", "give exactly one of 'floor.lines' and 'floor.grid'");
  spec.lines = has_lines ? parse_lines(r, f["lines"]) : grid_lines(parse_grid(r, f["grid"]));
  spec.appearance.line_width_m = r.number_or(f, "floor", "line_width_m", spec.appearance.line_width_m);
  r.positive(f, "floor", "line_width_m", spec.appearance.line_width_m);
  const double tile = r.number_or(f, "floor", "tile_gray", 0.85), line = r.number_or(f, "floor", "line_gray", 0.15);
  r.in_range(f, "floor", "tile_gray", tile, 0.0, 1.0);
  r.in_range(f, "floor", "line_gray", line, 0.0, 1.0);
  spec.appearance.tile_bgr = cv::Vec3f::all(static_cast<float>(tile));
  spec.appearance.line_bgr = cv::Vec3f::all(static_cast<float>(line));
  if (const YAML::Node l = f["lighting"]) spec.appearance.lighting = parse_lighting(r, l);
  return spec;
}

PathSegment parse_segment(const Reader& r, const YAML::Node& s, const std::string& key) {
  r.check_keys(s, key, {"forward_m", "rotate_deg", "arc"});
  if (s.size() != 1) r.fail(s, key, "each path entry has exactly one of forward_m, rotate_deg, arc");
  PathSegment seg;
  if (s["forward_m"]) {
    seg.kind = PathSegment::Kind::kForward;
    seg.forward_m = r.number(s, key, "forward_m");
  } else if (s["rotate_deg"]) {
    seg.kind = PathSegment::Kind::kRotate;
    seg.angle_rad = deg_to_rad(r.number(s, key, "rotate_deg"));
  } else {
    const std::string akey = key + ".arc";
    const YAML::Node a = s["arc"];
    r.check_keys(a, akey, {"radius_m", "angle_deg"});
    seg.kind = PathSegment::Kind::kArc;
    seg.radius_m = r.number(a, akey, "radius_m");
    seg.angle_rad = deg_to_rad(r.number(a, akey, "angle_deg"));
    r.positive(a, akey, "radius_m", seg.radius_m);
  }
  return seg;
}

RobotSpec parse_robot(const Reader& r, const YAML::Node& n, RobotPathRule path_rule) {
  r.check_keys(n, "robot", {"start", "path", "step_m", "step_deg"});
  RobotSpec spec;
  const YAML::Node start = r.require(n, "robot", "start");
  r.check_keys(start, "robot.start", {"x_m", "y_m", "yaw_deg"});
  spec.start = {r.number(start, "robot.start", "x_m"), r.number(start, "robot.start", "y_m"),
                wrap_angle(deg_to_rad(r.number(start, "robot.start", "yaw_deg")))};
  const YAML::Node path = n["path"];
  if (!path && path_rule == RobotPathRule::kRequired)
    r.fail(n, "robot.path",
           "missing (the SLAM experiment drives the robot along it; only a file with a "
           "'mission' may leave it out)");
  if (path) {
    if (!path.IsSequence() || path.size() == 0) r.fail(path, "robot.path", "expected a non-empty list");
    if (path.size() > kMaxPathSegments) {
      r.fail(path, "robot.path",
             "at most " + std::to_string(kMaxPathSegments) + " entries, got " + std::to_string(path.size()));
    }
    for (std::size_t i = 0; i < path.size(); ++i)
      spec.path.push_back(parse_segment(r, path[i], "robot.path[" + std::to_string(i) + "]"));
  }
  spec.step_m = r.number_or(n, "robot", "step_m", spec.step_m);
  spec.step_rad = deg_to_rad(r.number_or(n, "robot", "step_deg", rad_to_deg(spec.step_rad)));
  r.positive(n, "robot", "step_m", spec.step_m);
  r.positive(n, "robot", "step_deg", spec.step_rad);
  return spec;
}

CameraFloorSpec parse_camera(const Reader& r, const YAML::Node& n) {
  const std::string key = "camera_floor";
  r.check_keys(n, key,
               {"width_px", "height_px", "hfov_deg", "k1", "k2", "p1", "p2", "k3", "mount", "noise_sigma_gray",
                "supersample", "threshold", "local_threshold"});
  CameraFloorSpec c;
  detail::read_camera_image(r, n, key, c.width_px, c.height_px, c.hfov_rad);
  detail::read_camera_distortion(r, n, key, c.k1, c.k2, c.p1, c.p2, c.k3);
  const YAML::Node m = r.require(n, key, "mount");
  r.check_keys(m, key + ".mount", {"x_m", "y_m", "z_m", "pitch_deg"});
  c.mount.x_m = r.number(m, key + ".mount", "x_m");
  c.mount.y_m = r.number(m, key + ".mount", "y_m");
  c.mount.z_m = r.number(m, key + ".mount", "z_m");
  r.positive(m, key + ".mount", "z_m", c.mount.z_m);
  const double pitch_deg = r.number(m, key + ".mount", "pitch_deg");
  r.in_range(m, key + ".mount", "pitch_deg", pitch_deg, 1.0, 90.0);
  c.mount.pitch_rad = deg_to_rad(pitch_deg);
  detail::read_camera_rendering(r, n, key, c.noise_sigma_gray, c.supersample);
  c.threshold = r.integer_or(n, key, "threshold", c.threshold);
  r.in_range(n, key, "threshold", c.threshold, 0, 255);
  if (const YAML::Node lt = n["local_threshold"]) {
    const std::string kl = key + ".local_threshold";
    r.check_keys(lt, kl, {"block_px", "percent"});
    c.local_threshold.block_px = r.integer(lt, kl, "block_px");
    r.in_range(lt, kl, "block_px", c.local_threshold.block_px, 3, 255);
    if (c.local_threshold.block_px % 2 == 0) r.fail(lt, kl + ".block_px", "must be odd");
    c.local_threshold.percent = r.integer_or(lt, kl, "percent", c.local_threshold.percent);
    r.in_range(lt, kl, "percent", c.local_threshold.percent, 1, 100);
  }
  return c;
}

OdometrySpec parse_odometry(const Reader& r, const YAML::Node& n) {
  const std::string key = "odometry";
  r.check_keys(n, key,
               {"wheel_radius_m", "baseline_m", "ticks_per_rev", "wheel_radius_right_error", "wheel_radius_left_error",
                "baseline_error", "slip_sigma", "noise_gain"});
  OdometrySpec o;
  o.wheel_radius_m = r.number(n, key, "wheel_radius_m");
  o.baseline_m = r.number(n, key, "baseline_m");
  o.ticks_per_rev = r.integer(n, key, "ticks_per_rev");
  o.wheel_radius_right_error = r.number(n, key, "wheel_radius_right_error");
  o.wheel_radius_left_error = r.number(n, key, "wheel_radius_left_error");
  o.baseline_error = r.number(n, key, "baseline_error");
  o.slip_sigma = r.number(n, key, "slip_sigma");
  o.noise_gain = r.number_or(n, key, "noise_gain", 0.0);
  r.positive(n, key, "wheel_radius_m", o.wheel_radius_m);
  r.positive(n, key, "baseline_m", o.baseline_m);
  r.in_range(n, key, "ticks_per_rev", o.ticks_per_rev, 1, 1 << 24);
  r.in_range(n, key, "wheel_radius_right_error", o.wheel_radius_right_error, -0.5, 0.5);
  r.in_range(n, key, "wheel_radius_left_error", o.wheel_radius_left_error, -0.5, 0.5);
  r.in_range(n, key, "baseline_error", o.baseline_error, -0.5, 0.5);
  r.in_range(n, key, "slip_sigma", o.slip_sigma, 0.0, 0.5);
  r.in_range(n, key, "noise_gain", o.noise_gain, 0.0, 1.0);
  return o;
}

FilterSpec parse_filter(const Reader& r, const YAML::Node& n) {
  const std::string key = "filter";
  r.check_keys(n, key,
               {"sigma_image_px", "sigma_rho_m", "sigma_alpha_deg", "initial_sigma_xy_m", "initial_sigma_yaw_deg",
                "calibration_sigma_radius", "calibration_sigma_baseline"});
  FilterSpec f;
  f.sigma_image_px = r.number_or(n, key, "sigma_image_px", f.sigma_image_px);
  r.positive(n, key, "sigma_image_px", f.sigma_image_px);
  f.sigma_rho_m = r.number_or(n, key, "sigma_rho_m", f.sigma_rho_m);
  f.sigma_alpha_rad = deg_to_rad(r.number_or(n, key, "sigma_alpha_deg", rad_to_deg(f.sigma_alpha_rad)));
  f.initial_sigma_xy_m = r.number_or(n, key, "initial_sigma_xy_m", f.initial_sigma_xy_m);
  f.initial_sigma_yaw_rad =
      deg_to_rad(r.number_or(n, key, "initial_sigma_yaw_deg", rad_to_deg(f.initial_sigma_yaw_rad)));
  r.positive(n, key, "sigma_rho_m", f.sigma_rho_m);
  r.positive(n, key, "sigma_alpha_deg", f.sigma_alpha_rad);
  r.positive(n, key, "initial_sigma_xy_m", f.initial_sigma_xy_m);
  r.positive(n, key, "initial_sigma_yaw_deg", f.initial_sigma_yaw_rad);
  f.calibration_sigma_radius = r.number_or(n, key, "calibration_sigma_radius", f.calibration_sigma_radius);
  f.calibration_sigma_baseline = r.number_or(n, key, "calibration_sigma_baseline", f.calibration_sigma_baseline);
  r.positive(n, key, "calibration_sigma_radius", f.calibration_sigma_radius);
  r.positive(n, key, "calibration_sigma_baseline", f.calibration_sigma_baseline);
  return f;
}

}  // namespace

YAML::Node load_scenario_yaml(const std::string& yaml_text, const std::string& source) {
  return parse_yaml_document(yaml_text, source);
}

std::string read_scenario_file(const std::string& path) { return read_yaml_file(path); }

Scenario parse_scenario_sections(const YAML::Node& root, const std::string& source, RobotPathRule path_rule) {
  const Reader r(source);
  if (!root.IsDefined() || root.IsNull()) throw ScenarioError(source + ": the scenario file is empty");
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a mapping of sections (seed, floor, robot, ...)");
  // The top-level dispatch: every section of a scenario file, this file's and world_spec.cpp's.
  for (const auto& kv : root) {
    const std::string name = kv.first.Scalar();
    bool known = false;
    for (std::string_view section : kScenarioSections) known = known || section == name;
    if (!known) {
      std::string list;
      for (std::string_view section : kScenarioSections) {
        if (!list.empty()) list += ", ";
        list += section;
      }
      r.fail(kv.first, name, "unknown top-level key (allowed here: " + list + ")");
    }
  }
  Scenario s;
  s.source = source;
  const int seed = r.integer(root, "", "seed");
  r.in_range(root, "", "seed", seed, 0, 2147483647);
  s.seed = static_cast<std::uint32_t>(seed);
  s.floor = parse_floor(r, r.require(root, "", "floor"));
  s.robot = parse_robot(r, r.require(root, "", "robot"), path_rule);
  s.camera_floor = parse_camera(r, r.require(root, "", "camera_floor"));
  s.odometry = parse_odometry(r, r.require(root, "", "odometry"));
  if (root["filter"]) s.filter = parse_filter(r, root["filter"]);
  return s;
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  return parse_scenario_sections(load_scenario_yaml(yaml_text, source), source, RobotPathRule::kRequired);
}

Scenario load_scenario(const std::string& path) { return parse_scenario(read_scenario_file(path), path); }

}  // namespace coopnav::sim
