// RAII vcan interfaces for HIL tests (see vcan_interface.hpp). Talks rtnetlink
// directly (what `ip link add/set/delete` does), so no process is started:
// under software emulation each `ip` run costs a few hundred milliseconds.
#include "vcan_interface.hpp"

#include <errno.h>
#include <linux/if_link.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <net/if.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace coopnav::hil {
namespace {

constexpr const char* kPrefix = "cnv";

// One rtnetlink request: header, ifinfomsg, attributes; sent and acknowledged.
class LinkRequest {
 public:
  LinkRequest(std::uint16_t type, std::uint16_t flags) {
    buf_.resize(NLMSG_SPACE(sizeof(ifinfomsg)));
    header()->nlmsg_len = static_cast<std::uint32_t>(NLMSG_LENGTH(sizeof(ifinfomsg)));
    header()->nlmsg_type = type;
    header()->nlmsg_flags = static_cast<std::uint16_t>(NLM_F_REQUEST | NLM_F_ACK | flags);
    info()->ifi_family = AF_UNSPEC;
  }
  ifinfomsg* info() { return static_cast<ifinfomsg*>(NLMSG_DATA(header())); }
  // Appends an attribute; returns its offset (for nesting).
  std::size_t add(std::uint16_t type, const void* data, std::size_t len) {
    const std::size_t at = NLMSG_ALIGN(header()->nlmsg_len);
    buf_.resize(at + RTA_SPACE(len));
    auto* rta = reinterpret_cast<rtattr*>(buf_.data() + at);
    rta->rta_type = type;
    rta->rta_len = static_cast<unsigned short>(RTA_LENGTH(len));
    if (len > 0) std::memcpy(RTA_DATA(rta), data, len);
    header()->nlmsg_len = static_cast<std::uint32_t>(at + RTA_SPACE(len));
    return at;
  }
  void add_string(std::uint16_t type, const std::string& s) { add(type, s.c_str(), s.size() + 1); }
  void end_nest(std::size_t at) {
    reinterpret_cast<rtattr*>(buf_.data() + at)->rta_len = static_cast<unsigned short>(header()->nlmsg_len - at);
  }
  // Sends the request and returns the kernel's answer: 0 or a negative errno.
  int execute() {
    const int fd = socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
    if (fd < 0) return -errno;
    sockaddr_nl kernel{};
    kernel.nl_family = AF_NETLINK;
    int result = -EIO;
    if (sendto(fd, buf_.data(), header()->nlmsg_len, 0, reinterpret_cast<sockaddr*>(&kernel), sizeof(kernel)) < 0) {
      result = -errno;
    } else {
      alignas(nlmsghdr) char reply[8192];
      const ssize_t n = recv(fd, reply, sizeof(reply), 0);
      if (n < 0) {
        result = -errno;
      } else {
        auto* h = reinterpret_cast<nlmsghdr*>(reply);
        if (NLMSG_OK(h, static_cast<unsigned>(n)) && h->nlmsg_type == NLMSG_ERROR) {
          result = static_cast<const nlmsgerr*>(NLMSG_DATA(h))->error;
        }
      }
    }
    close(fd);
    return result;
  }

 private:
  nlmsghdr* header() { return reinterpret_cast<nlmsghdr*>(buf_.data()); }
  std::vector<char> buf_;
};

int delete_link(const std::string& name) {
  LinkRequest req(RTM_DELLINK, 0);
  req.add_string(IFLA_IFNAME, name);
  return req.execute();
}

[[noreturn]] void fail(const std::string& what, int err) {
  std::string message = "cannot " + what + ": " + std::strerror(-err);
  if (err == -EOPNOTSUPP)
    message += " (this kernel has no vcan: run HIL tests through tools/hil-run, which uses tools/vcan-vm)";
  if (err == -EPERM) message += " (creating interfaces needs root or CAP_NET_ADMIN)";
  throw std::runtime_error(message);
}

}  // namespace

int remove_stale_vcan_interfaces() {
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
    const auto pid = static_cast<pid_t>(std::stol(pid_text));
    if (kill(pid, 0) != 0 && errno == ESRCH) stale.push_back(name);
  }
  if_freenameindex(list);
  int removed = 0;
  for (const std::string& name : stale) {
    if (delete_link(name) == 0) ++removed;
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
  if (present_) (void)delete_link(name_);
}

void VcanInterface::recreate() {
  // ip link add dev <name> up type vcan
  LinkRequest req(RTM_NEWLINK, NLM_F_CREATE | NLM_F_EXCL);
  req.info()->ifi_flags = IFF_UP;
  req.info()->ifi_change = IFF_UP;
  req.add_string(IFLA_IFNAME, name_);
  const std::size_t linkinfo = req.add(IFLA_LINKINFO, nullptr, 0);
  req.add_string(IFLA_INFO_KIND, "vcan");
  req.end_nest(linkinfo);
  const int err = req.execute();
  if (err != 0) fail("create vcan " + name_, err);
  present_ = true;
}

void VcanInterface::set_up(bool up) {
  // ip link set <name> up|down
  LinkRequest req(RTM_NEWLINK, 0);
  req.info()->ifi_flags = up ? static_cast<unsigned>(IFF_UP) : 0U;
  req.info()->ifi_change = IFF_UP;
  req.add_string(IFLA_IFNAME, name_);
  const int err = req.execute();
  if (err != 0) fail(std::string("set ") + name_ + (up ? " up" : " down"), err);
}

void VcanInterface::remove() {
  const int err = delete_link(name_);
  if (err != 0) fail("delete " + name_, err);
  present_ = false;
}

bool VcanInterface::exists() const { return if_nametoindex(name_.c_str()) != 0; }

}  // namespace coopnav::hil
