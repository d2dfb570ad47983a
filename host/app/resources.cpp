#include "resources.hpp"

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace coopnav::app {

std::string resolve_bundled(const std::string& arg, const std::string& folder, const std::string& what) {
  if (fs::is_regular_file(arg)) return arg;
  if (fs::is_directory(arg)) throw std::runtime_error("'" + arg + "' is a folder, not a " + what + " file");
  const std::string file = folder + "/" + arg + ".yaml";
  if (fs::exists(file)) return file;
  std::error_code ec;
  fs::path dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
  for (int i = 0; !ec && i < 6 && !dir.empty(); ++i, dir = dir.parent_path()) {
    if (fs::exists(dir / file)) return (dir / file).string();
    if (dir == dir.parent_path()) break;
  }
  throw std::runtime_error("no " + what + " file '" + arg + "' and no bundled " + what + " '" + file +
                           "' (give a path to a .yaml file)");
}

std::uint32_t parse_u32(const std::string& s, const std::string& option) {
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(s.c_str(), &end, 10);
  const std::string shown = s.size() > 40 ? s.substr(0, 40) + "..." : s;  // never echo a huge argument whole
  if (s.empty() || s[0] == '-' || s[0] == '+' || s[0] == ' ' || *end != '\0') {
    throw std::runtime_error(option + " needs a non-negative integer, got '" + shown + "'");
  }
  if (v > 0xffffffffUL || errno == ERANGE) {
    throw std::runtime_error(option + " must be at most 4294967295, got '" + shown + "'");
  }
  return static_cast<std::uint32_t>(v);
}

}  // namespace coopnav::app
