// can-utils helpers for HIL tests (see can_utils.hpp).
#include "can_utils.hpp"

#include <signal.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace coopnav::hil {
namespace {

bool parse_hex(const std::string& s, std::uint32_t& out) {
  if (s.empty() || s.size() > 8 || s.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) return false;
  out = static_cast<std::uint32_t>(std::stoul(s, nullptr, 16));
  return true;
}

}  // namespace

std::vector<LoggedFrame> parse_candump_log(const std::string& text) {
  std::vector<LoggedFrame> frames;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::string stamp, iface, frame;
    if (!(fields >> stamp >> iface >> frame) || stamp.front() != '(') continue;
    const std::size_t hash = frame.find('#');
    if (hash == std::string::npos) continue;
    LoggedFrame f;
    f.t_s = std::strtod(stamp.c_str() + 1, nullptr);
    f.interface = iface;
    const std::string id_text = frame.substr(0, hash);
    std::uint32_t raw = 0;
    if (!parse_hex(id_text, raw)) continue;
    if (id_text.size() == 8) {
      f.extended = true;
      f.error = (raw & 0x20000000u) != 0;
      f.id = raw & 0x1FFFFFFFu;
    } else {
      f.id = raw;
    }
    const std::string payload = frame.substr(hash + 1);
    if (!payload.empty() && (payload[0] == 'R' || payload[0] == 'r')) {
      f.remote = true;
    } else {
      bool ok = payload.size() % 2 == 0;
      for (std::size_t i = 0; ok && i < payload.size(); i += 2) {
        std::uint32_t byte = 0;
        ok = parse_hex(payload.substr(i, 2), byte);
        f.data.push_back(static_cast<std::uint8_t>(byte));
      }
      if (!ok) continue;
    }
    frames.push_back(f);
  }
  return frames;
}

void cansend(const std::string& interface, const std::string& frame) {
  const RunResult r = run({"cansend", interface, frame});
  if (!r.status.success()) throw std::runtime_error("cansend " + interface + " " + frame + " failed: " + r.output);
}

int can_receiver_count(const std::string& interface) {
  int count = 0;
  for (const char* list : {"rcvlist_all", "rcvlist_fil", "rcvlist_inv", "rcvlist_sff", "rcvlist_eff", "rcvlist_err"}) {
    std::ifstream in(std::string("/proc/net/can/") + list);
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream fields(line);
      std::string device;
      if (fields >> device && device == interface && line.find("no entry") == std::string::npos) ++count;
    }
  }
  return count;
}

Candump::Candump(const std::string& interface, const std::string& filters, std::chrono::milliseconds ready_timeout) {
  const int before = can_receiver_count(interface);
  std::string spec = interface;
  if (!filters.empty()) spec += "," + filters;
  child_ = std::make_unique<ChildProcess>(std::vector<std::string>{"candump", "-L", spec});
  const auto deadline = std::chrono::steady_clock::now() + ready_timeout;
  while (can_receiver_count(interface) <= before) {
    if (std::chrono::steady_clock::now() > deadline || child_->wait(std::chrono::milliseconds(0)).exited) {
      throw std::runtime_error("candump on " + interface + " did not start listening: " + child_->output());
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

bool Candump::wait_for_frames(std::size_t count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (frames().size() < count) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    child_->wait_for_output("\n\n", std::chrono::milliseconds(20));  // never present: a bounded read
  }
  return true;
}

std::vector<LoggedFrame> Candump::frames() { return parse_candump_log(child_->output()); }

std::vector<LoggedFrame> Candump::stop() {
  child_->signal(SIGINT);
  child_->stop(std::chrono::seconds(2));
  return frames();
}

}  // namespace coopnav::hil
