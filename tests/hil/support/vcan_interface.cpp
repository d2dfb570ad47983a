// RAII vcan interfaces for HIL tests (see vcan_interface.hpp).
#include "vcan_interface.hpp"

#include <errno.h>
#include <net/if.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>

#include "child_process.hpp"

namespace coopnav::hil {
namespace {

constexpr const char* kPrefix = "cnv";

void ip(const std::vector<std::string>& args, const std::string& what) {
  std::vector<std::string> argv{"ip"};
  argv.insert(argv.end(), args.begin(), args.end());
  const RunResult r = run(argv, std::chrono::seconds(20));
  if (!r.status.success()) {
    throw std::runtime_error("cannot " + what + ": `ip` exit " + std::to_string(r.status.exit_code) + ": " +
                             r.output + " (HIL tests need root and a kernel with vcan; run them through tools/hil-run)");
  }
}

}  // namespace

int remove_stale_vcan_interfaces() {
  int removed = 0;
  struct if_nameindex* list = if_nameindex();
  if (list == nullptr) return 0;
  std::vector<std::string> stale;
  for (struct if_nameindex* it = list; it->if_index != 0; ++it) {
    const std::string name = it->if_name;
    if (name.rfind(kPrefix, 0) != 0) continue;
    const std::size_t sep = name.find('_');
    if (sep == std::string::npos || sep <= 3) continue;
    const std::string pid_text = name.substr(3, sep - 3);
    if (pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(name);
  }
  if_freenameindex(list);
  for (const std::string& name : stale) {
    if (run({"ip", "link", "delete", "dev", name}).status.success()) ++removed;
  }
  return removed;
}

VcanInterface::VcanInterface() {
  static std::atomic<int> sequence{0};
  remove_stale_vcan_interfaces();
  name_ = std::string(kPrefix) + std::to_string(getpid()) + "_" + std::to_string(sequence++);
  recreate();
}

VcanInterface::~VcanInterface() {
  if (present_) (void)run({"ip", "link", "delete", "dev", name_});
}

void VcanInterface::recreate() {
  ip({"link", "add", "dev", name_, "type", "vcan"}, "create vcan " + name_);
  present_ = true;
  set_up(true);
}

void VcanInterface::set_up(bool up) { ip({"link", "set", name_, up ? "up" : "down"}, "set " + name_ + " up/down"); }

void VcanInterface::remove() {
  ip({"link", "delete", "dev", name_}, "delete " + name_);
  present_ = false;
}

bool VcanInterface::exists() const { return if_nametoindex(name_.c_str()) != 0; }

}  // namespace coopnav::hil
