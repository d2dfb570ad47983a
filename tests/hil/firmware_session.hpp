// HIL session for the board firmware: a vcan interface, real coopnav-board
// processes on it, candump recording the whole session, and a host-side test
// client (two SocketCAN ports: one sends, one receives everything with kernel
// timestamps). Test support code: allocates, throws on set-up failures.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "coopnav/can/socketcan_port.hpp"
#include "coopnav/protocol.hpp"
#include "vcan_interface.hpp"

namespace coopnav::hil::firmware {

struct Received {
  CanFrame frame;
  double t_s = 0.0;  // kernel receive time (CLOCK_MONOTONIC), seconds since the session started
};

class Session {
 public:
  explicit Session(std::string name);
  ~Session();  // stops the boards and candump, saves the candump log

  // Starts coopnav-board with `args` (after --can <iface> --stats).
  void start_board(const std::vector<std::string>& args);
  // Waits until every started board has sent a heartbeat (throws after 10 s).
  void wait_for_boards(std::size_t heartbeats_per_board = 1);

  // Runs for `duration_s`, calling `each_period` every `period_s` (to send
  // commands) and collecting every frame on the bus.
  void run(double duration_s, double period_s, const std::function<void(double t_s)>& each_period);
  void send(const CanFrame& frame);
  // Sends `junk` frames round robin from a third socket (about 4000/s when
  // the machine allows) for at least `min_duration_s` and until `min_frames`
  // were sent (at most `max_duration_s`), interleaved with `each_period` as
  // run() does. Returns the number of junk frames sent.
  std::size_t flood(double min_duration_s, std::size_t min_frames, double max_duration_s,
                    const std::vector<CanFrame>& junk, double period_s,
                    const std::function<void(double t_s)>& each_period);

  double now_s() const;
  const std::vector<Received>& frames() const { return frames_; }
  // Frames of one id received in [from_s, to_s).
  std::vector<Received> frames_of(std::uint32_t id, double from_s = 0.0, double to_s = 1e9) const;
  // Stops the boards (SIGTERM) and returns the largest wake-up lateness (µs)
  // they reported in their --stats line.
  double stop_boards();
  // Deadlines the boards skipped (could not catch up), summed, after stop_boards():
  // non-zero means the platform did not give them real time.
  std::uint64_t missed_deadlines() const { return missed_deadlines_; }
  const std::string& interface_name() const { return vcan_.name(); }

 private:
  void drain_for(double seconds);
  std::string name_;
  VcanInterface vcan_;
  std::unique_ptr<ChildProcess> candump_;
  std::vector<std::unique_ptr<ChildProcess>> boards_;
  can::SocketCanPort tx_;
  can::SocketCanPort rx_;
  can::SocketCanPort flood_;
  std::vector<Received> frames_;
  std::uint64_t t0_monotonic_ns_ = 0;
  std::chrono::steady_clock::time_point t0_;
  bool stopped_ = false;
  std::uint64_t missed_deadlines_ = 0;
};

CanFrame velocity_command(std::uint8_t node, float velocity_rad_s, std::uint8_t counter);
CanFrame pan_tilt_command(float pan_rad, float tilt_rad);

}  // namespace coopnav::hil::firmware
