// World scenario sections; see world_spec.hpp.
#include "coopnav/sim/world_spec.hpp"

#include <cmath>
#include <initializer_list>
#include <string>

#include <yaml-cpp/yaml.h>

#include "camera_section.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/common/yaml_reader.hpp"

namespace coopnav::sim {
namespace {

using Reader = YamlReader;

HumanoidSpec parse_humanoid(const Reader& r, const YAML::Node& n) {
  const std::string key = "humanoid";
  r.check_keys(n, key,
               {"start", "walk_speed_m_s", "backward_speed_m_s", "turn_rate_deg_s", "yaw_drift_deg_per_m",
                "yaw_noise_deg_per_sqrt_m", "lateral_slip_ratio", "turn_rate_noise_ratio", "command_latency_s"});
  HumanoidSpec h;
  const YAML::Node start = n["start"];
  if (!start) r.fail(n, "humanoid.start", "missing");
  r.check_keys(start, "humanoid.start", {"x_m", "y_m", "yaw_deg"});
  h.start = {r.number(start, "humanoid.start", "x_m"), r.number(start, "humanoid.start", "y_m"),
             wrap_angle(deg_to_rad(r.number(start, "humanoid.start", "yaw_deg")))};
  HumanoidParams& p = h.params;
  p.walk_speed_m_s = r.number_or(n, key, "walk_speed_m_s", p.walk_speed_m_s);
  p.backward_speed_m_s = r.number_or(n, key, "backward_speed_m_s", p.backward_speed_m_s);
  p.turn_rate_rad_s = deg_to_rad(r.number_or(n, key, "turn_rate_deg_s", rad_to_deg(p.turn_rate_rad_s)));
  p.yaw_drift_rad_per_m = deg_to_rad(r.number_or(n, key, "yaw_drift_deg_per_m", rad_to_deg(p.yaw_drift_rad_per_m)));
  p.yaw_noise_rad_per_sqrt_m =
      deg_to_rad(r.number_or(n, key, "yaw_noise_deg_per_sqrt_m", rad_to_deg(p.yaw_noise_rad_per_sqrt_m)));
  p.lateral_slip_ratio = r.number_or(n, key, "lateral_slip_ratio", p.lateral_slip_ratio);
  p.turn_rate_noise_ratio = r.number_or(n, key, "turn_rate_noise_ratio", p.turn_rate_noise_ratio);
  p.command_latency_s = r.number_or(n, key, "command_latency_s", p.command_latency_s);
  r.in_range(n, key, "walk_speed_m_s", p.walk_speed_m_s, 0.0, 2.0);
  r.in_range(n, key, "backward_speed_m_s", p.backward_speed_m_s, 0.0, 2.0);
  r.in_range(n, key, "turn_rate_deg_s", rad_to_deg(p.turn_rate_rad_s), 0.0, 360.0);
  r.in_range(n, key, "yaw_drift_deg_per_m", rad_to_deg(p.yaw_drift_rad_per_m), 0.0, 90.0);
  r.in_range(n, key, "yaw_noise_deg_per_sqrt_m", rad_to_deg(p.yaw_noise_rad_per_sqrt_m), 0.0, 90.0);
  r.in_range(n, key, "lateral_slip_ratio", p.lateral_slip_ratio, 0.0, 1.0);
  r.in_range(n, key, "turn_rate_noise_ratio", p.turn_rate_noise_ratio, 0.0, 1.0);
  r.in_range(n, key, "command_latency_s", p.command_latency_s, 0.0, 10.0);
  return h;
}

std::vector<BoxObstacle> parse_obstacles(const Reader& r, const YAML::Node& n) {
  if (!n.IsSequence()) r.fail(n, "obstacles", "expected a list of boxes");
  std::vector<BoxObstacle> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = "obstacles[" + std::to_string(i) + "]";
    const YAML::Node b = n[i];
    r.check_keys(b, key, {"x_m", "y_m", "yaw_deg", "length_m", "width_m", "height_m", "gray"});
    BoxObstacle box;
    box.x_m = r.number(b, key, "x_m");
    box.y_m = r.number(b, key, "y_m");
    box.yaw_rad = wrap_angle(deg_to_rad(r.number(b, key, "yaw_deg")));
    box.length_m = r.number(b, key, "length_m");
    box.width_m = r.number(b, key, "width_m");
    box.height_m = r.number(b, key, "height_m");
    box.gray = r.number_or(b, key, "gray", box.gray);
    r.in_range(b, key, "length_m", box.length_m, 1e-3, 100.0);
    r.in_range(b, key, "width_m", box.width_m, 1e-3, 100.0);
    r.in_range(b, key, "height_m", box.height_m, 1e-3, 10.0);
    r.in_range(b, key, "gray", box.gray, 0.0, 1.0);
    out.push_back(box);
  }
  return out;
}

CameraMarkerSpec parse_camera_marker(const Reader& r, const YAML::Node& n) {
  const std::string key = "camera_marker";
  r.check_keys(
      n, key,
      {"width_px", "height_px", "hfov_deg", "k1", "k2", "p1", "p2", "k3", "mount", "noise_sigma_gray", "supersample"});
  CameraMarkerSpec c;
  detail::read_camera_image(r, n, key, c.width_px, c.height_px, c.hfov_rad);
  c.k1 = r.number_or(n, key, "k1", 0.0);
  c.k2 = r.number_or(n, key, "k2", 0.0);
  c.p1 = r.number_or(n, key, "p1", 0.0);
  c.p2 = r.number_or(n, key, "p2", 0.0);
  c.k3 = r.number_or(n, key, "k3", 0.0);
  const YAML::Node m = n["mount"];
  if (!m) r.fail(n, "camera_marker.mount", "missing");
  const std::string mkey = key + ".mount";
  r.check_keys(m, mkey, {"x_m", "y_m", "z_m", "forward_m", "up_m"});
  Eigen::Vector3d& pivot = c.pan_tilt.pivot_robot_m;
  pivot.x() = r.number(m, mkey, "x_m");
  pivot.y() = r.number(m, mkey, "y_m");
  pivot.z() = r.number(m, mkey, "z_m");
  c.p_pan_tilt_camera_m.x() = r.number_or(m, mkey, "forward_m", c.p_pan_tilt_camera_m.x());
  c.p_pan_tilt_camera_m.z() = r.number_or(m, mkey, "up_m", c.p_pan_tilt_camera_m.z());
  r.in_range(m, mkey, "z_m", pivot.z(), 0.01, 5.0);
  detail::read_camera_rendering(r, n, key, c.noise_sigma_gray, c.supersample);
  return c;
}

// `mission: [{straight_m: d} | {turn_deg: a}...]`: metres and
// degrees CCW in the file, MissionLeg values in metres and radians.
std::vector<navigation::MissionLeg> parse_mission(const Reader& r, const YAML::Node& n) {
  if (!n.IsSequence() || n.size() == 0)
    r.fail(n, "mission", "expected a non-empty list of legs, each {straight_m: d} or {turn_deg: a}");
  if (n.size() > navigation::kMaxLegs)
    r.fail(n, "mission",
           "at most " + std::to_string(navigation::kMaxLegs) + " legs (navigation::kMaxLegs), got " +
               std::to_string(n.size()));
  std::vector<navigation::MissionLeg> legs;
  legs.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string key = "mission[" + std::to_string(i) + "]";
    const YAML::Node item = n[i];
    r.check_keys(item, key, {"straight_m", "turn_deg"});
    if (item.size() != 1) r.fail(item, key, "each leg has exactly one of straight_m, turn_deg");
    navigation::MissionLeg leg;
    if (item["straight_m"]) {
      leg.kind = navigation::MissionLeg::Kind::kStraight;
      leg.value = r.number(item, key, "straight_m");  // finite, or it throws
      r.positive(item, key, "straight_m", leg.value);
    } else {
      const double turn_deg = r.number(item, key, "turn_deg");
      if (turn_deg == 0.0) r.fail(item["turn_deg"], key + ".turn_deg", "must be non-zero");
      r.in_range(item, key, "turn_deg", turn_deg, -180.0, 180.0);
      leg.kind = navigation::MissionLeg::Kind::kTurn;
      leg.value = deg_to_rad(turn_deg);
    }
    legs.push_back(leg);
  }
  return legs;
}

}  // namespace

WorldSpec parse_world_sections(const YAML::Node& root, const std::string& source) {
  const Reader r(source);
  if (!root.IsMap()) r.fail(root, "(top level)", "expected a mapping of sections (seed, floor, robot, ...)");
  WorldSpec spec;
  spec.has_humanoid = static_cast<bool>(root["humanoid"]);
  if (spec.has_humanoid) spec.humanoid = parse_humanoid(r, root["humanoid"]);
  if (root["obstacles"]) spec.obstacles = parse_obstacles(r, root["obstacles"]);
  if (root["camera_marker"]) spec.camera_marker = parse_camera_marker(r, root["camera_marker"]);
  if (const YAML::Node mission = root["mission"]) {
    // The ideal path starts at humanoid.start (parse_humanoid requires it in the section).
    if (!spec.has_humanoid)
      r.fail(mission, "humanoid.start", "missing: a mission needs the humanoid's start pose (its path starts there)");
    spec.mission = parse_mission(r, mission);
  }
  return spec;
}

WorldScenario parse_world_scenario(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = load_scenario_yaml(yaml_text, source);
  WorldScenario out;
  const RobotPathRule path_rule = root.IsMap() && root["mission"] ? RobotPathRule::kOptional : RobotPathRule::kRequired;
  out.scenario = parse_scenario_sections(root, source, path_rule);
  out.world = parse_world_sections(root, source);
  return out;
}

WorldScenario load_world_scenario(const std::string& path) {
  return parse_world_scenario(read_scenario_file(path), path);
}

}  // namespace coopnav::sim
