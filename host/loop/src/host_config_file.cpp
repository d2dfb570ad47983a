#include "coopnav/loop/host_config_file.hpp"

#include <sched.h>  // CPU_SETSIZE

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <sstream>
#include <string_view>

#include <Eigen/LU>

#include "coopnav/calibration/camera_file.hpp"
#include "coopnav/common/angles.hpp"
#include "coopnav/common/yaml_file.hpp"
#include "coopnav/estimation/ekf_slam.hpp"
#include "coopnav/vision/floor_lines.hpp"

namespace coopnav::loop {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The values a key accepts: an interval, open or closed at either end.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;

  bool contains(double v) const noexcept { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string describe() const {
    if (hi == kInf) return std::string(lo_open ? "> " : ">= ") + fmt(lo);
    std::string s = "in ";
    s += lo_open ? "(" : "[";
    s += fmt(lo);
    s += ", ";
    s += fmt(hi);
    s += hi_open ? ")" : "]";
    return s;
  }
};

constexpr Range kAny{};
constexpr Range kPositive{0.0, kInf, true, false};
constexpr Range kNonNegative{0.0, kInf, false, false};
constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }

enum class Need { kRequired, kOptional };
constexpr Need kReq = Need::kRequired;
constexpr Need kOpt = Need::kOptional;

// Linux dev_valid_name(): 1..IFNAMSIZ-1 characters, not "." or "..", no '/', ':' or white space.
bool valid_interface_name(const std::string& s) {
  if (s.empty() || s.size() > kMaxInterfaceNameChars || s == "." || s == "..") return false;
  for (const char ch : s)
    if (ch == '/' || ch == ':' || std::isspace(static_cast<unsigned char>(ch)) != 0) return false;
  return true;
}

// A host name or an IPv4/IPv6 address: letters, digits, '.', '-', ':'; at most 253 characters.
bool valid_host(const std::string& s) {
  if (s.empty() || s.size() > 253) return false;
  for (const char ch : s)
    if (std::isalnum(static_cast<unsigned char>(ch)) == 0 && ch != '.' && ch != '-' && ch != ':') return false;
  return true;
}

// The keys a camera file replaces.
constexpr const char* kIntrinsicKeys[] = {"width_px", "height_px", "fx", "fy", "cx", "cy",
                                          "k1",       "k2",        "p1", "p2", "k3"};

class Parser {
 public:
  explicit Parser(const std::string& source) : r_(source), source_(source) {}

  HostConfig parse(const YAML::Node& root) const {
    if (!root.IsMap())
      throw ConfigError(source_ + ":" + std::to_string(root.Mark().line + 1) +
                        ": expected a mapping of the sections loop, robot, camera_floor, camera_marker, slam, "
                        "navigation, can, ir, mission");
    keys(root, "", {"loop", "robot", "camera_floor", "camera_marker", "slam", "navigation", "can", "ir", "mission"});
    HostConfig c;
    parse_loop(root, c.loop);
    parse_robot(root, c.robot);
    parse_camera_floor(root, c.camera_floor);
    parse_camera_marker(root, c.camera_marker);
    parse_slam(root, c.slam);
    parse_navigation(root, c.robot, c.navigation);
    parse_can(root, c.loop, c.can);
    parse_ir(root, c.ir);
    parse_mission(root, c.mission);
    return c;
  }

 private:
  // ---- generic reads -------------------------------------------------------

  static std::string join(const std::string& key, std::string_view name) { return YamlReader::join(key, name); }

  // The node to blame for `name`: the key's value when present, else the map.
  static YAML::Node at(const YAML::Node& map, const char* name) {
    const YAML::Node n = map[name];
    return n ? n : map;
  }

  void keys(const YAML::Node& map, const std::string& key, std::initializer_list<std::string_view> allowed) const {
    r_.check_keys(map, key, allowed);
    r_.check_unique_keys(map, key);
  }

  // A sub-mapping; an absent optional one is returned as a null (false) node.
  YAML::Node section(const YAML::Node& map, const std::string& key, const char* name, Need need) const {
    const YAML::Node n = map[name];
    if (!n) {
      if (need == kReq) r_.fail(map, join(key, name), "missing (a required section)");
      return n;  // undefined: false in a condition (a default-constructed Node would be a defined null)
    }
    r_.expect_map(n, join(key, name));
    return n;
  }

  // Reads a number in `range`; returns false (v untouched) when an optional key is absent.
  bool get_number(const YAML::Node& map, const std::string& key, const char* name, const Range& range, Need need,
                  double& v) const {
    const YAML::Node n = map[name];
    if (!n) {
      if (need == kReq) r_.fail(map, join(key, name), "missing");
      return false;
    }
    const double x = r_.to_number(n, join(key, name));
    if (!range.contains(x))
      r_.fail(n, join(key, name), "must be " + range.describe() + ", got " + YamlReader::shorten(n.Scalar()));
    v = x;
    return true;
  }

  void number(const YAML::Node& map, const std::string& key, const char* name, const Range& range, Need need,
              double& out) const {
    get_number(map, key, name, range, need, out);
  }

  // A key in degrees stored in radians; `range_deg` in the file's degrees.
  void angle(const YAML::Node& map, const std::string& key, const char* name, const Range& range_deg, Need need,
             double& out_rad) const {
    double deg = 0.0;
    if (get_number(map, key, name, range_deg, need, deg)) out_rad = deg_to_rad(deg);
  }

  // A duration given in units of `unit_s` seconds (1e-3 for *_ms), stored in nanoseconds.
  void duration(const YAML::Node& map, const std::string& key, const char* name, double unit_s, Need need,
                std::int64_t& out_ns) const {
    double v = 0.0;
    if (!get_number(map, key, name, open_closed(0.0, kMaxDurationS / unit_s), need, v)) return;
    const double ns = std::round(v * unit_s * 1e9);
    if (ns < 1.0) r_.fail(map[name], join(key, name), "must be at least 1 ns, got " + map[name].Scalar());
    out_ns = static_cast<std::int64_t>(ns);
  }

  template <typename Int>
  void integer(const YAML::Node& map, const std::string& key, const char* name, long lo, long hi, Need need,
               Int& out) const {
    const YAML::Node n = map[name];
    if (!n) {
      if (need == kReq) r_.fail(map, join(key, name), "missing");
      return;
    }
    const int v = r_.to_integer(n, join(key, name));
    if (v < lo || v > hi)
      r_.fail(n, join(key, name),
              "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  YamlReader::shorten(n.Scalar()));
    out = static_cast<Int>(v);
  }

  void boolean(const YAML::Node& map, const std::string& key, const char* name, bool& out) const {
    out = r_.boolean_or(map, key, name, out);
  }

  // A V4L2 device path: optional, but when given an absolute path.
  void device(const YAML::Node& map, const std::string& key, std::string& out) const {
    if (!map["device"]) return;
    const std::string d = r_.text(map, key, "device");
    if (d.size() < 2 || d.front() != '/')
      r_.fail(map["device"], join(key, "device"),
              "must be an absolute device path such as /dev/video0, got '" + YamlReader::shorten(d) + "'");
    out = d;
  }

  // `big` must exceed `small` (hysteresis pairs, timeouts above periods). The
  // values are shown in file units (`to_file` converts from the stored one).
  void ordered(const YAML::Node& map, const std::string& key, const char* big, double big_v, const char* small,
               double small_v, double to_file, const std::string& why) const {
    if (big_v > small_v) return;
    const char* blamed = map[big] ? big : small;
    r_.fail(at(map, blamed), join(key, blamed),
            join(key, big) + " (" + fmt(big_v * to_file) + ") must be greater than " + join(key, small) + " (" +
                fmt(small_v * to_file) + "): " + why);
  }

  // {x_m, y_m, yaw_deg}, all required; the yaw wrapped to (-pi, pi].
  coopnav::Pose2D pose(const YAML::Node& map, const std::string& key, const char* name) const {
    const YAML::Node m = section(map, key, name, kReq);
    const std::string k = join(key, name);
    keys(m, k, {"x_m", "y_m", "yaw_deg"});
    coopnav::Pose2D p;
    number(m, k, "x_m", kAny, kReq, p.x_m);
    number(m, k, "y_m", kAny, kReq, p.y_m);
    angle(m, k, "yaw_deg", kAny, kReq, p.yaw_rad);
    p.yaw_rad = wrap_angle(p.yaw_rad);
    return p;
  }

  // Either `calibration: FILE` (what `coopnav calibrate` wrote; a relative
  // path is taken from the configuration file's folder) or the keys width_px,
  // height_px, fx, fy, cx, cy (required) and k1, k2, p1, p2, k3 (optional, 0).
  CameraIntrinsics intrinsics(const YAML::Node& m, const std::string& key) const {
    if (m["calibration"]) return calibrated_intrinsics(m, key);
    CameraIntrinsics k;
    integer(m, key, "width_px", 1, kMaxImageSidePx, kReq, k.width_px);
    integer(m, key, "height_px", 1, kMaxImageSidePx, kReq, k.height_px);
    number(m, key, "fx", kPositive, kReq, k.fx);
    number(m, key, "fy", kPositive, kReq, k.fy);
    // The principal point inside the image.
    number(m, key, "cx", closed(0.0, k.width_px), kReq, k.cx);
    number(m, key, "cy", closed(0.0, k.height_px), kReq, k.cy);
    number(m, key, "k1", kAny, kOpt, k.k1);
    number(m, key, "k2", kAny, kOpt, k.k2);
    number(m, key, "p1", kAny, kOpt, k.p1);
    number(m, key, "p2", kAny, kOpt, k.p2);
    number(m, key, "k3", kAny, kOpt, k.k3);
    return k;
  }

  CameraIntrinsics calibrated_intrinsics(const YAML::Node& m, const std::string& key) const {
    const YAML::Node n = m["calibration"];
    const std::string kc = join(key, "calibration");
    for (const char* other : kIntrinsicKeys) {
      if (m[other]) {
        r_.fail(m[other], join(key, other),
                "given with " + kc + " (the camera file holds the intrinsics): give one or the other");
      }
    }
    const std::string name = r_.to_text(n, kc);
    if (name.empty()) r_.fail(n, kc, "expected the path of a camera file (coopnav calibrate --out)");
    std::filesystem::path path(name);
    if (path.is_relative()) path = std::filesystem::path(source_).parent_path() / path;
    CameraIntrinsics k;
    try {
      k = calibration::read_camera_file(path.string());
    } catch (const std::exception& e) {
      r_.fail(n, kc, e.what());
    }
    const auto bad = [&](const std::string& what) { r_.fail(n, kc, path.string() + ": " + what); };
    if (k.width_px < 1 || k.width_px > kMaxImageSidePx || k.height_px < 1 || k.height_px > kMaxImageSidePx)
      bad("image size " + std::to_string(k.width_px) + " x " + std::to_string(k.height_px) + " px out of range");
    if (!(std::isfinite(k.fx) && k.fx > 0.0 && std::isfinite(k.fy) && k.fy > 0.0)) bad("fx and fy must be > 0");
    if (!(k.cx >= 0.0 && k.cx <= k.width_px && k.cy >= 0.0 && k.cy <= k.height_px))
      bad("the principal point (cx, cy) must lie in the image");
    for (const double d : {k.skew, k.k1, k.k2, k.p1, k.p2, k.k3})
      if (!std::isfinite(d)) bad("a distortion or skew value is not finite");
    return k;
  }

  // ---- sections ------------------------------------------------------------

  void parse_loop(const YAML::Node& root, LoopSection& s) const {
    const YAML::Node m = section(root, "", "loop", kReq);
    keys(m, "loop", {"period_ms", "rt"});
    duration(m, "loop", "period_ms", 1e-3, kReq, s.period_ns);
    const YAML::Node rt = section(m, "loop", "rt", kOpt);
    if (!rt) return;
    const std::string k = "loop.rt";
    keys(rt, k,
         {"sched_fifo", "priority", "cpu", "lock_memory", "tune_malloc", "prefault_stack_kib", "prefault_heap_kib"});
    boolean(rt, k, "sched_fifo", s.rt.sched_fifo);
    integer(rt, k, "priority", 1, 99, kOpt, s.rt.fifo_priority);
    integer(rt, k, "cpu", -1, CPU_SETSIZE - 1, kOpt, s.rt.cpu);
    boolean(rt, k, "lock_memory", s.rt.lock_memory);
    boolean(rt, k, "tune_malloc", s.rt.tune_malloc);
    std::size_t stack_kib = s.rt.prefault_stack_bytes / 1024, heap_kib = s.rt.prefault_heap_bytes / 1024;
    integer(rt, k, "prefault_stack_kib", 0, static_cast<long>(kMaxPrefaultStackKib), kOpt, stack_kib);
    integer(rt, k, "prefault_heap_kib", 0, static_cast<long>(kMaxPrefaultHeapKib), kOpt, heap_kib);
    s.rt.prefault_stack_bytes = stack_kib * 1024;
    s.rt.prefault_heap_bytes = heap_kib * 1024;
  }

  void parse_robot(const YAML::Node& root, RobotSection& s) const {
    const YAML::Node m = section(root, "", "robot", kReq);
    const std::string k = "robot";
    keys(m, k,
         {"wheel_radius_m", "baseline_m", "ticks_per_rev", "max_wheel_rad_s", "start", "start_sigma_xy_m",
          "start_sigma_yaw_deg"});
    number(m, k, "wheel_radius_m", kPositive, kReq, s.wheel_radius_m);
    number(m, k, "baseline_m", kPositive, kReq, s.baseline_m);
    integer(m, k, "ticks_per_rev", 1, std::numeric_limits<int>::max(), kReq, s.ticks_per_rev);
    number(m, k, "max_wheel_rad_s", kPositive, kReq, s.max_wheel_rad_s);
    s.start = pose(m, k, "start");
    number(m, k, "start_sigma_xy_m", kPositive, kOpt, s.start_sigma_xy_m);
    angle(m, k, "start_sigma_yaw_deg", kPositive, kOpt, s.start_sigma_yaw_rad);
  }

  void parse_camera_floor(const YAML::Node& root, FloorCameraSection& s) const {
    const YAML::Node m = section(root, "", "camera_floor", kReq);
    const std::string k = "camera_floor";
    keys(m, k,
         {"device",
          "calibration",
          "width_px",
          "height_px",
          "fx",
          "fy",
          "cx",
          "cy",
          "k1",
          "k2",
          "p1",
          "p2",
          "k3",
          "mount",
          "homography",
          "threshold",
          "local_threshold",
          "hough_votes",
          "frame_period_ms",
          "sigma_image_px",
          "sigma_rho_m",
          "sigma_alpha_deg"});
    device(m, k, s.device);
    s.intrinsics = intrinsics(m, k);

    const YAML::Node mount = section(m, k, "mount", kReq);
    const std::string km = "camera_floor.mount";
    keys(mount, km, {"x_m", "y_m", "z_m", "pitch_deg"});
    double x_m = 0, y_m = 0, z_m = 0, pitch_rad = 0;
    number(mount, km, "x_m", kAny, kReq, x_m);
    number(mount, km, "y_m", kAny, kReq, y_m);
    number(mount, km, "z_m", kPositive, kReq, z_m);
    angle(mount, km, "pitch_deg", open_closed(0.0, 90.0), kReq, pitch_rad);  // looking down at the floor
    s.T_robot_camera = pitched_camera_mount(x_m, y_m, z_m, pitch_rad);

    const YAML::Node h = m["homography"];
    if (h) {
      if (!h.IsSequence() || h.size() != 9)
        r_.fail(h, join(k, "homography"), "expected a list of 9 numbers (row-major, image px -> robot floor m)");
      Eigen::Matrix3d H;
      for (std::size_t i = 0; i < 9; ++i)
        H(static_cast<Eigen::Index>(i / 3), static_cast<Eigen::Index>(i % 3)) =
            r_.to_number(h[i], join(k, "homography[" + std::to_string(i) + "]"));
      if (H(2, 2) == 0.0) r_.fail(h[8], join(k, "homography[8]"), "h33 must be non-zero (it is scaled to 1)");
      H /= H(2, 2);
      if (!H.fullPivLu().isInvertible()) r_.fail(h, join(k, "homography"), "singular (rank < 3)");
      s.H_floor_image = H;
      s.has_homography = true;
    } else {
      Eigen::Matrix3d H_image_floor;
      const vision::FloorHomographyStatus st =
          vision::floor_homography_from_pose(s.intrinsics, s.T_robot_camera, H_image_floor, s.H_floor_image);
      if (st != vision::FloorHomographyStatus::kOk)
        r_.fail(mount, km,
                "this mount does not image the floor (no homography from it); fix it or give "
                "camera_floor.homography");
      s.has_homography = false;
    }

    integer(m, k, "threshold", 0, 255, kOpt, s.threshold);
    const YAML::Node lt = section(m, k, "local_threshold", kOpt);
    if (lt) {
      const std::string kl = "camera_floor.local_threshold";
      keys(lt, kl, {"block_px", "percent"});
      integer(lt, kl, "block_px", 3, 255, kReq, s.local_threshold.block_px);
      if (s.local_threshold.block_px % 2 == 0) r_.fail(lt["block_px"], join(kl, "block_px"), "must be odd");
      integer(lt, kl, "percent", 1, 100, kOpt, s.local_threshold.percent);
    }
    integer(m, k, "hough_votes", 1, std::numeric_limits<int>::max(), kOpt, s.hough_votes);
    duration(m, k, "frame_period_ms", 1e-3, kOpt, s.frame_period_ns);
    number(m, k, "sigma_image_px", kPositive, kOpt, s.sigma_image_px);
    number(m, k, "sigma_rho_m", kPositive, kOpt, s.sigma_rho_m);
    angle(m, k, "sigma_alpha_deg", kPositive, kOpt, s.sigma_alpha_rad);
  }

  void parse_camera_marker(const YAML::Node& root, MarkerCameraSection& s) const {
    const YAML::Node m = section(root, "", "camera_marker", kReq);
    const std::string k = "camera_marker";
    keys(m, k,
         {"device", "calibration", "width_px", "height_px", "fx", "fy", "cx", "cy", "k1", "k2", "p1", "p2", "k3",
          "pan_tilt", "marker", "frame_period_ms", "vertex_sigma_px"});
    device(m, k, s.device);
    s.intrinsics = intrinsics(m, k);

    const YAML::Node pt = section(m, k, "pan_tilt", kReq);
    const std::string kp = "camera_marker.pan_tilt";
    keys(pt, kp, {"pivot_x_m", "pivot_y_m", "pivot_z_m", "camera_x_m", "camera_y_m", "camera_z_m"});
    number(pt, kp, "pivot_x_m", kAny, kReq, s.pan_tilt.pivot_robot_m.x());
    number(pt, kp, "pivot_y_m", kAny, kReq, s.pan_tilt.pivot_robot_m.y());
    number(pt, kp, "pivot_z_m", kPositive, kReq, s.pan_tilt.pivot_robot_m.z());
    number(pt, kp, "camera_x_m", kAny, kReq, s.p_pan_tilt_camera_m.x());
    number(pt, kp, "camera_y_m", kAny, kReq, s.p_pan_tilt_camera_m.y());
    number(pt, kp, "camera_z_m", kAny, kReq, s.p_pan_tilt_camera_m.z());

    const YAML::Node mk = section(m, k, "marker", kReq);
    const std::string kk = "camera_marker.marker";
    keys(mk, kk, {"width_m", "height_m", "centre_height_m", "back_offset_m"});
    number(mk, kk, "width_m", kPositive, kReq, s.marker.width_m);
    number(mk, kk, "height_m", kPositive, kReq, s.marker.height_m);
    number(mk, kk, "centre_height_m", kPositive, kReq, s.marker_mount.centre_height_m);
    number(mk, kk, "back_offset_m", kNonNegative, kReq, s.marker_mount.back_offset_m);

    duration(m, k, "frame_period_ms", 1e-3, kOpt, s.frame_period_ns);
    number(m, k, "vertex_sigma_px", kPositive, kOpt, s.vertex_sigma_px);
  }

  void parse_slam(const YAML::Node& root, SlamSection& s) const {
    const YAML::Node m = section(root, "", "slam", kOpt);
    if (!m) return;
    const std::string k = "slam";
    keys(m, k,
         {"odometry_noise_gain", "calibration_sigma_radius", "calibration_sigma_baseline", "association_rho_m",
          "association_alpha_deg", "max_landmarks"});
    number(m, k, "odometry_noise_gain", kNonNegative, kOpt, s.odometry_noise_gain);  // M of Eq. 3.17
    number(m, k, "calibration_sigma_radius", kNonNegative, kOpt, s.calibration_sigma_radius);
    number(m, k, "calibration_sigma_baseline", kNonNegative, kOpt, s.calibration_sigma_baseline);
    number(m, k, "association_rho_m", kPositive, kOpt, s.association_rho_m);
    angle(m, k, "association_alpha_deg", open_closed(0.0, 180.0), kOpt, s.association_alpha_rad);
    integer(m, k, "max_landmarks", 1, estimation::kMaxLandmarks, kOpt, s.max_landmarks);
  }

  void parse_navigation(const YAML::Node& root, const RobotSection& robot, NavigationSection& s) const {
    // The position controller drives the wheels robot: describes.
    s.position.wheel_radius_m = robot.wheel_radius_m;
    s.position.wheel_base_m = robot.baseline_m;
    s.position.max_wheel_rad_s = robot.max_wheel_rad_s;

    const YAML::Node m = section(root, "", "navigation", kOpt);
    if (!m) return;
    keys(m, "navigation", {"humanoid", "follower", "sequencer", "position", "gait", "obstacles"});
    constexpr double kToDeg = 180.0 / kPi;

    if (const YAML::Node h = section(m, "navigation", "humanoid", kOpt)) {  // §4.6, Fig. 4.6
      const std::string k = "navigation.humanoid";
      auto& p = s.humanoid;
      keys(h, k, {"turn_start_deg", "turn_done_deg", "walk_start_m", "walk_done_m", "grid_half_width_m"});
      angle(h, k, "turn_start_deg", open_closed(0.0, 180.0), kOpt, p.turn_start_rad);
      angle(h, k, "turn_done_deg", open_closed(0.0, 180.0), kOpt, p.turn_done_rad);
      number(h, k, "walk_start_m", kPositive, kOpt, p.walk_start_m);
      number(h, k, "walk_done_m", kPositive, kOpt, p.walk_done_m);
      number(h, k, "grid_half_width_m", kPositive, kOpt, p.grid_half_width_m);
      ordered(h, k, "turn_start_deg", p.turn_start_rad, "turn_done_deg", p.turn_done_rad, kToDeg,
              "the hysteresis v > v_done keeps the IR command from chattering");
      ordered(h, k, "walk_start_m", p.walk_start_m, "walk_done_m", p.walk_done_m, 1.0,
              "the hysteresis l > l_done keeps the IR command from chattering");
    }

    if (const YAML::Node g = section(m, "navigation", "gait", kOpt)) {  // the humanoid filter's motion model
      const std::string k = "navigation.gait";
      auto& p = s.humanoid_filter.gait;
      keys(g, k,
           {"walk_speed_m_s", "backward_speed_m_s", "turn_rate_deg_s", "speed_time_constant_ms", "command_latency_ms"});
      number(g, k, "walk_speed_m_s", kPositive, kOpt, p.walk_speed_m_s);
      number(g, k, "backward_speed_m_s", kPositive, kOpt, p.backward_speed_m_s);
      angle(g, k, "turn_rate_deg_s", open_closed(0.0, 360.0), kOpt, p.turn_rate_rad_s);
      double tau_ms = p.speed_time_constant_s * 1e3;
      number(g, k, "speed_time_constant_ms", kNonNegative, kOpt, tau_ms);
      p.speed_time_constant_s = tau_ms * 1e-3;
      double latency_ms = p.command_latency_s * 1e3;
      number(g, k, "command_latency_ms", closed(0.0, 2000.0), kOpt, latency_ms);
      p.command_latency_s = latency_ms * 1e-3;
    }

    if (const YAML::Node f = section(m, "navigation", "follower", kOpt)) {  // §4.7, Fig. 4.8
      const std::string k = "navigation.follower";
      auto& p = s.follower;
      keys(f, k,
           {"distance_m", "critical_angle_deg", "robot_radius_m", "pan_limit_deg", "reposition_tolerance_m",
            "centred_tolerance_deg", "candidate_steps"});
      number(f, k, "distance_m", kPositive, kOpt, p.distance_m);
      angle(f, k, "critical_angle_deg", open_closed(0.0, 90.0), kOpt, p.critical_angle_rad);
      number(f, k, "robot_radius_m", kPositive, kOpt, p.robot_radius_m);
      angle(f, k, "pan_limit_deg", open_closed(0.0, 180.0), kOpt, p.pan_limit_rad);
      number(f, k, "reposition_tolerance_m", kPositive, kOpt, p.reposition_tolerance_m);
      angle(f, k, "centred_tolerance_deg", open_closed(0.0, 90.0), kOpt, p.centred_tolerance_rad);
      integer(f, k, "candidate_steps", 1, 360, kOpt, p.candidate_steps);
    }

    if (const YAML::Node q = section(m, "navigation", "sequencer", kOpt)) {  // §4.5
      const std::string k = "navigation.sequencer";
      auto& p = s.sequencer;
      keys(q, k, {"reference_speed_m_s", "reference_lead_max_m", "leg_done_m", "curve_step_deg", "heading_done_deg"});
      number(q, k, "reference_speed_m_s", kPositive, kOpt, p.reference_speed_m_s);
      number(q, k, "reference_lead_max_m", kPositive, kOpt, p.reference_lead_max_m);
      number(q, k, "leg_done_m", kPositive, kOpt, p.leg_done_m);
      angle(q, k, "curve_step_deg", open_closed(0.0, 180.0), kOpt, p.curve_step_rad);
      angle(q, k, "heading_done_deg", open_closed(0.0, 180.0), kOpt, p.heading_done_rad);
      ordered(q, k, "curve_step_deg", p.curve_step_rad, "heading_done_deg", p.heading_done_rad, kToDeg,
              "a curve step no larger than the heading tolerance is done before it starts");
    }
    // Across two sections: the key given in the file is blamed (leg_done_m first).
    if (!(s.sequencer.leg_done_m > s.humanoid.walk_done_m)) {
      const YAML::Node q = m["sequencer"], h = m["humanoid"];
      const bool blame_leg = (q && q["leg_done_m"]) || !(h && h["walk_done_m"]);
      const std::string msg = "navigation.sequencer.leg_done_m (" + fmt(s.sequencer.leg_done_m) +
                              ") must be greater than navigation.humanoid.walk_done_m (" + fmt(s.humanoid.walk_done_m) +
                              "): else the humanoid could stop for good within walk_done of a leg's end but outside "
                              "leg_done, and the leg would never end";
      if (blame_leg) {
        r_.fail(q ? at(q, "leg_done_m") : m, "navigation.sequencer.leg_done_m", msg);
      } else {
        r_.fail(at(h, "walk_done_m"), "navigation.humanoid.walk_done_m", msg);
      }
    }

    if (const YAML::Node c = section(m, "navigation", "position", kOpt)) {
      const std::string k = "navigation.position";
      auto& p = s.position;
      keys(c, k,
           {"kp_distance_1_s", "ki_distance_1_s2", "kp_heading_1_s", "ki_heading_1_s2", "max_speed_m_s",
            "max_turn_rate_deg_s", "arrive_radius_m", "drive_heading_limit_deg", "max_wheel_accel_rad_s2"});
      number(c, k, "kp_distance_1_s", kNonNegative, kOpt, p.kp_distance_1_s);
      number(c, k, "ki_distance_1_s2", kNonNegative, kOpt, p.ki_distance_1_s2);
      number(c, k, "kp_heading_1_s", kNonNegative, kOpt, p.kp_heading_1_s);
      number(c, k, "ki_heading_1_s2", kNonNegative, kOpt, p.ki_heading_1_s2);
      number(c, k, "max_speed_m_s", kPositive, kOpt, p.max_speed_m_s);
      angle(c, k, "max_turn_rate_deg_s", open_closed(0.0, 1080.0), kOpt, p.max_turn_rate_rad_s);
      number(c, k, "arrive_radius_m", kPositive, kOpt, p.arrive_radius_m);
      angle(c, k, "drive_heading_limit_deg", open_closed(0.0, 180.0), kOpt, p.drive_heading_limit_rad);
      number(c, k, "max_wheel_accel_rad_s2", kNonNegative, kOpt, p.max_wheel_accel_rad_s2);
    }

    if (const YAML::Node obs = m["obstacles"]) {
      if (!obs.IsSequence()) r_.fail(obs, "navigation.obstacles", "expected a list of boxes");
      if (obs.size() > navigation::kMaxObstacles)
        r_.fail(obs, "navigation.obstacles",
                "at most " + std::to_string(navigation::kMaxObstacles) + " boxes (kMaxObstacles), got " +
                    std::to_string(obs.size()));
      for (std::size_t i = 0; i < obs.size(); ++i) {
        const YAML::Node b = obs[i];
        const std::string k = "navigation.obstacles[" + std::to_string(i) + "]";
        keys(b, k, {"x_min_m", "y_min_m", "x_max_m", "y_max_m"});
        navigation::Box box;
        number(b, k, "x_min_m", kAny, kReq, box.x_min_m);
        number(b, k, "y_min_m", kAny, kReq, box.y_min_m);
        number(b, k, "x_max_m", kAny, kReq, box.x_max_m);
        number(b, k, "y_max_m", kAny, kReq, box.y_max_m);
        ordered(b, k, "x_max_m", box.x_max_m, "x_min_m", box.x_min_m, 1.0, "a box has a positive extent");
        ordered(b, k, "y_max_m", box.y_max_m, "y_min_m", box.y_min_m, 1.0, "a box has a positive extent");
        s.obstacles.push_back(box);
      }
    }
  }

  void parse_can(const YAML::Node& root, const LoopSection& loop, CanSection& s) const {
    const YAML::Node m = section(root, "", "can", kReq);
    const std::string k = "can";
    keys(m, k, {"interface", "heartbeat_timeout_ms"});
    s.interface = r_.text(m, k, "interface");
    if (!valid_interface_name(s.interface))
      r_.fail(m["interface"], join(k, "interface"),
              "must be 'inprocess' or a network interface name of 1.." + std::to_string(kMaxInterfaceNameChars) +
                  " characters without '/', ':' or spaces (IFNAMSIZ), got '" + s.interface + "'");
    duration(m, k, "heartbeat_timeout_ms", 1e-3, kOpt, s.heartbeat_timeout_ns);
    if (s.heartbeat_timeout_ns <= loop.period_ns)
      r_.fail(at(m, "heartbeat_timeout_ms"), join(k, "heartbeat_timeout_ms"),
              "must be longer than loop.period_ms (" + fmt(static_cast<double>(loop.period_ns) * 1e-6) +
                  " ms), or every cycle would time the boards out");
  }

  void parse_ir(const YAML::Node& root, IrSection& s) const {
    const YAML::Node m = section(root, "", "ir", kReq);
    const std::string k = "ir";
    keys(m, k, {"host", "port", "repeat_period_ms", "lost_stop_ms", "server_lost_abort_ms"});
    s.host = r_.text(m, k, "host");
    if (!valid_host(s.host))
      r_.fail(m["host"], join(k, "host"),
              "must be a host name or IP address (letters, digits, '.', '-', ':'), got '" + s.host + "'");
    integer(m, k, "port", 1, 65535, kReq, s.port);
    duration(m, k, "repeat_period_ms", 1e-3, kOpt, s.repeat_period_ns);
    duration(m, k, "lost_stop_ms", 1e-3, kOpt, s.tracking_lost_stop_ns);
    duration(m, k, "server_lost_abort_ms", 1e-3, kOpt, s.server_lost_abort_ns);
  }

  void parse_mission(const YAML::Node& root, MissionSection& s) const {
    const YAML::Node m = section(root, "", "mission", kReq);
    const std::string k = "mission";
    keys(m, k, {"humanoid_start", "legs", "marker_search_timeout_ms", "reposition_timeout_ms", "timeout_s"});
    s.humanoid_start = pose(m, k, "humanoid_start");

    const YAML::Node legs = r_.require(m, k, "legs");
    if (!legs.IsSequence() || legs.size() == 0)
      r_.fail(legs, "mission.legs", "expected a non-empty list of {straight_m: ...} or {turn_deg: ...}");
    if (legs.size() > navigation::kMaxLegs)
      r_.fail(
          legs, "mission.legs",
          "at most " + std::to_string(navigation::kMaxLegs) + " legs (kMaxLegs), got " + std::to_string(legs.size()));
    s.legs.clear();
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const YAML::Node leg = legs[i];
      const std::string kl = "mission.legs[" + std::to_string(i) + "]";
      keys(leg, kl, {"straight_m", "turn_deg"});
      if (leg.size() != 1) r_.fail(leg, kl, "give exactly one of straight_m or turn_deg");
      navigation::MissionLeg l;
      if (leg["straight_m"]) {
        l.kind = navigation::MissionLeg::Kind::kStraight;
        number(leg, kl, "straight_m", kPositive, kReq, l.value);
      } else {
        l.kind = navigation::MissionLeg::Kind::kTurn;
        double deg = 0.0;
        get_number(leg, kl, "turn_deg", closed(-360.0, 360.0), kReq, deg);
        if (deg == 0.0) r_.fail(leg["turn_deg"], join(kl, "turn_deg"), "must be non-zero (CCW positive)");
        l.value = deg_to_rad(deg);
      }
      s.legs.push_back(l);
    }
    duration(m, k, "marker_search_timeout_ms", 1e-3, kOpt, s.marker_search_timeout_ns);
    duration(m, k, "reposition_timeout_ms", 1e-3, kOpt, s.reposition_timeout_ns);
    duration(m, k, "timeout_s", 1.0, kOpt, s.timeout_ns);
  }

  YamlReader r_;
  std::string source_;
};

}  // namespace

HostConfig parse_host_config(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = parse_yaml_document(yaml_text, source);
  if (!root.IsDefined() || root.IsNull()) throw ConfigError(source + ": empty configuration");
  return Parser(source).parse(root);
}

HostConfig load_host_config(const std::string& path) { return parse_host_config(read_yaml_file(path), path); }

void require_hardware_keys(const HostConfig& config, const std::string& source) {
  if (config.camera_floor.device.empty())
    throw ConfigError(source +
                      ": key 'camera_floor.device': required on real hardware (coopnav run), e.g. /dev/video0");
  if (config.camera_marker.device.empty())
    throw ConfigError(source +
                      ": key 'camera_marker.device': required on real hardware (coopnav run), e.g. /dev/video1");
  if (config.camera_marker.device == config.camera_floor.device)
    throw ConfigError(source + ": key 'camera_marker.device': the same device as camera_floor.device (" +
                      config.camera_floor.device + "); the robot has two cameras");
  if (config.can.interface == "inprocess")
    throw ConfigError(source +
                      ": key 'can.interface': 'inprocess' is the simulator's bus; real hardware needs a SocketCAN "
                      "interface such as can0");
}

}  // namespace coopnav::loop
