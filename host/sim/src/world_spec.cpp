// World scenario sections; see world_spec.hpp.
#include "coopnav/sim/world_spec.hpp"
#include "coopnav/common/yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string_view>

#include <yaml-cpp/yaml.h>

#include "coopnav/common/angles.hpp"

namespace coopnav::sim {
namespace {

constexpr std::string_view kWorldSections[] = {"humanoid", "obstacles", "camera_marker"};
constexpr std::string_view kSlamSections[] = {"seed", "floor", "robot", "camera_floor", "odometry", "filter"};

bool is_world_section(std::string_view name) {
  for (std::string_view s : kWorldSections)
    if (s == name) return true;
  return false;
}

using Reader = YamlReader;

HumanoidSpec parse_humanoid(const Reader& r, const YAML::Node& n) {
  const std::string key = "humanoid";
  r.check_keys(n, key, {"start", "walk_speed_m_s", "backward_speed_m_s", "turn_rate_deg_s", "yaw_drift_deg_per_m",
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
  r.check_keys(n, key, {"width_px", "height_px", "hfov_deg", "k1", "k2", "p1", "p2", "k3", "mount",
                        "noise_sigma_gray", "supersample"});
  CameraMarkerSpec c;
  c.width_px = r.integer(n, key, "width_px");
  c.height_px = r.integer(n, key, "height_px");
  r.in_range(n, key, "width_px", c.width_px, 8, 4096);
  r.in_range(n, key, "height_px", c.height_px, 8, 4096);
  const double hfov_deg = r.number(n, key, "hfov_deg");
  r.in_range(n, key, "hfov_deg", hfov_deg, 1.0, 170.0);
  c.hfov_rad = deg_to_rad(hfov_deg);
  c.k1 = r.number_or(n, key, "k1", 0.0);
  c.k2 = r.number_or(n, key, "k2", 0.0);
  c.p1 = r.number_or(n, key, "p1", 0.0);
  c.p2 = r.number_or(n, key, "p2", 0.0);
  c.k3 = r.number_or(n, key, "k3", 0.0);
  const YAML::Node m = n["mount"];
  if (!m) r.fail(n, "camera_marker.mount", "missing");
  const std::string mkey = key + ".mount";
  r.check_keys(m, mkey, {"x_m", "y_m", "z_m", "forward_m", "up_m"});
  c.mount.x_m = r.number(m, mkey, "x_m");
  c.mount.y_m = r.number(m, mkey, "y_m");
  c.mount.z_m = r.number(m, mkey, "z_m");
  c.mount.forward_m = r.number_or(m, mkey, "forward_m", c.mount.forward_m);
  c.mount.up_m = r.number_or(m, mkey, "up_m", c.mount.up_m);
  r.in_range(m, mkey, "z_m", c.mount.z_m, 0.01, 5.0);
  c.noise_sigma_gray = r.number_or(n, key, "noise_sigma_gray", 0.0);
  r.in_range(n, key, "noise_sigma_gray", c.noise_sigma_gray, 0.0, 100.0);
  c.supersample = r.integer_or(n, key, "supersample", c.supersample);
  r.in_range(n, key, "supersample", c.supersample, 1, 8);
  return c;
}

YAML::Node load_yaml(const std::string& yaml_text, const std::string& source) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
}

// The text with every line of the world sections turned into a comment.
std::string without_world_sections(const std::string& yaml_text, const YAML::Node& root, const std::string& source) {
  std::vector<int> section_lines;  // first line of every top-level key
  std::vector<int> world_lines;
  for (const auto& kv : root) {
    section_lines.push_back(kv.first.Mark().line);
    if (is_world_section(kv.first.Scalar())) world_lines.push_back(kv.first.Mark().line);
  }
  if (world_lines.empty()) return yaml_text;
  if (root.Style() == YAML::EmitterStyle::Flow)
    throw ScenarioError(source + ": the top-level mapping must be in block style when it holds humanoid, "
                                 "obstacles or camera_marker");
  std::vector<std::string> lines;
  std::istringstream in(yaml_text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (const int first : world_lines) {
    int end = static_cast<int>(lines.size());
    for (const int other : section_lines)
      if (other > first && other < end) end = other;
    for (int i = first; i < end; ++i) {
      // clear + push_back: assigning "#" trips GCC 12's -Wrestrict false positive at -O3.
      std::string& line = lines[static_cast<std::size_t>(i)];
      line.clear();
      line.push_back('#');
    }
  }
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

}  // namespace

WorldSpec parse_world_spec(const std::string& yaml_text, const std::string& source) {
  const Reader r(source);
  const YAML::Node root = load_yaml(yaml_text, source);
  if (!root.IsMap()) r.fail(root, "", "expected a mapping at the top level");
  WorldSpec spec;
  for (const auto& kv : root) {
    const std::string name = kv.first.Scalar();
    bool slam = false;
    for (std::string_view s : kSlamSections) slam = slam || s == name;
    if (slam || is_world_section(name)) continue;
    r.fail(kv.first, name,
           "unknown key (allowed here: seed, floor, robot, camera_floor, odometry, filter, humanoid, obstacles, "
           "camera_marker)");
  }
  if (root["humanoid"]) spec.humanoid = parse_humanoid(r, root["humanoid"]);
  if (root["obstacles"]) spec.obstacles = parse_obstacles(r, root["obstacles"]);
  if (root["camera_marker"]) spec.camera_marker = parse_camera_marker(r, root["camera_marker"]);
  return spec;
}

WorldScenario parse_world_scenario(const std::string& yaml_text, const std::string& source) {
  WorldScenario out;
  out.world = parse_world_spec(yaml_text, source);
  const YAML::Node root = load_yaml(yaml_text, source);
  out.scenario = parse_scenario(without_world_sections(yaml_text, root, source), source);
  return out;
}

WorldScenario load_world_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path + ": cannot open the scenario file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_world_scenario(text.str(), path);
}

}  // namespace coopnav::sim
