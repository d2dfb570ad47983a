// coopnav/common/yaml_reader.hpp — typed reads out of a YAML document that name
// the key and its line on every error ("file.yaml:12: key 'a.b': ..."), for
// the scenario, world and host configuration files. Start-up configuration
// code: it allocates and throws ConfigError; never call it from the real-time loop.
#pragma once

#include <cmath>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace coopnav {

// A configuration file is wrong: the message names the file, line and key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    throw ConfigError(source_ + ":" + std::to_string(at.Mark().line + 1) + ": key '" + key + "': " + what);
  }

  void expect_map(const YAML::Node& node, const std::string& key) const {
    if (!node.IsMap()) fail(node, key, "expected a mapping");
  }

  // Every key of `map` must be one of `allowed`.
  void check_keys(const YAML::Node& map, const std::string& key,
                  std::initializer_list<std::string_view> allowed) const {
    expect_map(map, key);
    for (const auto& kv : map) {
      const std::string name = kv.first.Scalar();
      bool known = false;
      for (std::string_view a : allowed) known = known || a == name;
      if (!known) {
        std::string list;
        for (std::string_view a : allowed) {
          // Appended piecewise: "" + std::string trips GCC 12's -Wrestrict false positive at -O3.
          if (!list.empty()) list += ", ";
          list += a;
        }
        fail(kv.first, join(key, name.c_str()), "unknown key (allowed here: " + list + ")");
      }
    }
  }

  // No key of `map` appears twice (yaml-cpp keeps both and returns the first on lookup).
  void check_unique_keys(const YAML::Node& map, const std::string& key) const {
    expect_map(map, key);
    for (auto a = map.begin(); a != map.end(); ++a) {
      auto b = a;
      for (++b; b != map.end(); ++b)
        if (b->first.Scalar() == a->first.Scalar())
          fail(b->first, join(key, b->first.Scalar()),
               "given twice (first on line " + std::to_string(a->first.Mark().line + 1) + ")");
    }
  }

  YAML::Node require(const YAML::Node& map, const std::string& key, const char* name) const {
    const YAML::Node n = map[name];
    if (!n) fail(map, join(key, name), "missing");
    return n;
  }

  double number(const YAML::Node& map, const std::string& key, const char* name) const {
    return to_number(require(map, key, name), join(key, name));
  }
  double number_or(const YAML::Node& map, const std::string& key, const char* name, double fallback) const {
    const YAML::Node n = map[name];
    return n ? to_number(n, join(key, name)) : fallback;
  }
  int integer(const YAML::Node& map, const std::string& key, const char* name) const {
    return to_integer(require(map, key, name), join(key, name));
  }
  int integer_or(const YAML::Node& map, const std::string& key, const char* name, int fallback) const {
    const YAML::Node n = map[name];
    return n ? to_integer(n, join(key, name)) : fallback;
  }

  bool boolean(const YAML::Node& map, const std::string& key, const char* name) const {
    return to_bool(require(map, key, name), join(key, name));
  }
  bool boolean_or(const YAML::Node& map, const std::string& key, const char* name, bool fallback) const {
    const YAML::Node n = map[name];
    return n ? to_bool(n, join(key, name)) : fallback;
  }
  std::string text(const YAML::Node& map, const std::string& key, const char* name) const {
    return to_text(require(map, key, name), join(key, name));
  }
  std::string text_or(const YAML::Node& map, const std::string& key, const char* name,
                      const std::string& fallback) const {
    const YAML::Node n = map[name];
    return n ? to_text(n, join(key, name)) : fallback;
  }

  double to_number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::BadConversion&) {
      fail(n, key, "expected a number, got '" + shorten(n.Scalar()) + "'");
    }
    if (!std::isfinite(v)) fail(n, key, "expected a finite number, got '" + shorten(n.Scalar()) + "'");
    if (is_length_key(key) && std::abs(v) > kMaxLengthM) {
      fail(n, key,
           "a length beyond +-" + fmt(kMaxLengthM) + " m, got " + shorten(n.Scalar()) +
               " (a floor, a path or a robot is metres to tens of metres)");
    }
    return v;
  }

  // Every length key (name ending in _m) of every file: a physical bound, so
  // that nothing downstream (plots, grids, maps) meets 1e308 metres.
  static constexpr double kMaxLengthM = 1000.0;
  static bool is_length_key(std::string_view key) noexcept {
    return key.size() > 2 && key.substr(key.size() - 2) == "_m";
  }
  // A value as echoed in a message: at most 40 characters.
  static std::string shorten(const std::string& text) {
    return text.size() > 40 ? text.substr(0, 40) + "... (" + std::to_string(text.size()) + " characters)" : text;
  }
  int to_integer(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected an integer");
    try {
      return n.as<int>();
    } catch (const YAML::BadConversion&) {
      fail(n, key, "expected an integer, got '" + shorten(n.Scalar()) + "'");
    }
  }

  // true/false (YAML 1.1 spellings yes/no, on/off are accepted too).
  bool to_bool(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected true or false");
    try {
      return n.as<bool>();
    } catch (const YAML::BadConversion&) {
      fail(n, key, "expected true or false, got '" + shorten(n.Scalar()) + "'");
    }
  }
  // Any scalar, as written (a null value such as `key:` with nothing after it is an error).
  std::string to_text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.Scalar();
  }

  // Value checks after a successful read.
  void positive(const YAML::Node& map, const std::string& key, const char* name, double v) const {
    if (!(v > 0.0)) fail(map[name], join(key, name), "must be > 0");
  }
  void in_range(const YAML::Node& map, const std::string& key, const char* name, double v, double lo, double hi) const {
    if (!(v >= lo && v <= hi))
      fail(map[name], join(key, name), "must be in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
  }

  static std::string join(const std::string& key, std::string_view name) {
    return key.empty() ? std::string(name) : key + "." + std::string(name);
  }

 private:
  static std::string fmt(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  std::string source_;
};

}  // namespace coopnav
