// HIL session for the board firmware; see firmware_session.hpp.
#include "firmware_session.hpp"

#include <time.h>

#include <algorithm>
#include <csignal>

#include <cstdio>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <thread>

#include "can_utils.hpp"

namespace coopnav::hil::firmware {
namespace {

// CanFrame::timestamp_ns from SocketCanPort is on CLOCK_MONOTONIC (host/can).
std::uint64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec);
}

void open_port(can::SocketCanPort& port, const std::string& name) {
  can::SocketCanConfig config;
  config.receive_buffer_bytes = 1 << 20;
  if (port.open(name.c_str(), config) != CanStatus::kOk) throw std::runtime_error("cannot open " + name);
}

}  // namespace

Session::Session(std::string name) : name_(std::move(name)) {
  std::setvbuf(stdout, nullptr, _IONBF, 0);  // keep output even if the test aborts
  candump_ = std::make_unique<ChildProcess>(std::vector<std::string>{"candump", "-L", vcan_.name()});
  for (int i = 0; i < 200 && can_receiver_count(vcan_.name()) < 1; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  open_port(tx_, vcan_.name());
  open_port(rx_, vcan_.name());
  open_port(flood_, vcan_.name());
  t0_monotonic_ns_ = monotonic_ns();
  t0_ = std::chrono::steady_clock::now();
}

Session::~Session() {
  if (!stopped_) stop_boards();
  candump_->signal(SIGINT);
  candump_->wait(std::chrono::seconds(3));
  const std::string& log = candump_->output();
  // The session log is the test's artifact: in the build tree when it is
  // writable, otherwise (inside the read-only VM) in the test's output.
  const std::string path = std::string(COOPNAV_HIL_ARTIFACT_DIR) + "/" + name_ + ".candump.log";
  std::ofstream file(path);
  if (file) {
    file << log;
    std::printf("candump log (%zu bytes): %s\n", log.size(), path.c_str());
  } else {
    std::printf("---- candump -L %s (%s) ----\n%s---- end of candump log ----\n", vcan_.name().c_str(), name_.c_str(),
                log.c_str());
  }
}

void Session::start_board(const std::vector<std::string>& args) {
  // The emulated IWDG is lengthened: a software-emulated VM can stall a process
  // for tens of ms, which is not the hung tick the watchdog is for.
  std::vector<std::string> argv{COOPNAV_BOARD_EXE, "--can", vcan_.name(), "--stats", "--watchdog-ms", "2000"};
  argv.insert(argv.end(), args.begin(), args.end());
  boards_.push_back(std::make_unique<ChildProcess>(argv));
}

double Session::now_s() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }

void Session::drain_for(double seconds) {
  const double until = now_s() + seconds;
  CanFrame frame;
  for (;;) {
    const double left = until - now_s();
    if (left <= 0) return;
    if (rx_.receive(frame, static_cast<std::uint64_t>(left * 1e9)) == CanStatus::kOk && !frame.is_error()) {
      const double t = static_cast<double>(static_cast<std::int64_t>(frame.timestamp_ns - t0_monotonic_ns_)) * 1e-9;
      frames_.push_back(Received{frame, t});
    }
  }
}

void Session::wait_for_boards(std::size_t heartbeats_per_board) {
  const double deadline = now_s() + 30.0;  // three sanitizer builds starting in an emulated VM
  while (now_s() < deadline) {
    drain_for(0.05);
    std::size_t ready = 0;
    for (const std::uint32_t id : proto::Heartbeat::kIds) {
      std::size_t count = 0;
      for (const Received& r : frames_) count += r.frame.id == id ? 1 : 0;
      ready += count >= heartbeats_per_board ? 1 : 0;
    }
    if (ready >= boards_.size()) return;
  }
  for (auto& board : boards_)
    std::printf("board %d output: %s\n", static_cast<int>(board->pid()), board->output().c_str());
  std::printf("frames received so far: %zu\n", frames_.size());
  throw std::runtime_error("the boards did not start sending heartbeats within 30 s");
}

void Session::run(double duration_s, double period_s, const std::function<void(double)>& each_period) {
  const double end = now_s() + duration_s;
  double next = now_s();
  while (now_s() < end) {
    if (now_s() >= next) {
      each_period(now_s());
      next += period_s;
    }
    drain_for(std::min(next, end) - now_s());
  }
}

void Session::send(const CanFrame& frame) {
  if (tx_.send(frame, 10'000'000) != CanStatus::kOk) throw std::runtime_error("test client: send failed");
}

std::size_t Session::flood(double min_duration_s, std::size_t min_frames, double max_duration_s,
                           const std::vector<CanFrame>& junk, double period_s,
                           const std::function<void(double)>& each_period) {
  const double start = now_s();
  double next = start;
  std::size_t i = 0;
  std::size_t sent = 0;
  while (now_s() - start < max_duration_s && (now_s() - start < min_duration_s || sent < min_frames)) {
    if (now_s() >= next) {
      each_period(now_s());
      next += period_s;
    }
    for (int burst = 0; burst < 2; ++burst) {
      if (flood_.send(junk[i++ % junk.size()], 0) == CanStatus::kOk) ++sent;
    }
    drain_for(0.0005);  // about 4000 bad frames/s: half of a 1 Mbit/s bus
  }
  return sent;
}

std::vector<Received> Session::frames_of(std::uint32_t id, double from_s, double to_s) const {
  std::vector<Received> out;
  for (const Received& r : frames_) {
    if (r.frame.id == id && r.t_s >= from_s && r.t_s < to_s) out.push_back(r);
  }
  return out;
}

double Session::stop_boards() {
  stopped_ = true;
  double worst_us = 0.0;
  const std::regex lateness("max wake-up lateness ([0-9.]+) us");
  const std::regex missed("missed deadlines ([0-9]+)");
  for (auto& board : boards_) {
    board->signal(SIGTERM);
    if (!board->wait(std::chrono::seconds(3)).exited) board->stop(std::chrono::seconds(1));
    std::smatch match;
    const std::string& out = board->output();
    if (std::regex_search(out, match, lateness)) worst_us = std::max(worst_us, std::stod(match[1].str()));
    if (std::regex_search(out, match, missed)) missed_deadlines_ += std::stoull(match[1].str());
    std::printf("%s", out.c_str());
  }
  return worst_us;
}

CanFrame velocity_command(std::uint8_t node, float velocity_rad_s, std::uint8_t counter) {
  proto::WheelVelocityCmd command;
  command.velocity_setpoint_rad_s = velocity_rad_s;
  command.counter = counter;
  CanFrame frame;
  if (encode(command, node, frame) != proto::EncodeStatus::kOk) throw std::runtime_error("bad velocity command");
  return frame;
}

CanFrame pan_tilt_command(float pan_rad, float tilt_rad) {
  proto::PanTiltCmd command;
  command.pan_angle_rad = pan_rad;
  command.tilt_angle_rad = tilt_rad;
  CanFrame frame;
  if (encode(command, frame) != proto::EncodeStatus::kOk) throw std::runtime_error("bad pan-tilt command");
  return frame;
}

}  // namespace coopnav::hil::firmware
