// coopnav-board: a board's firmware core on Linux (see --help).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/can/socketcan_port.hpp"
#include "coopnav/firmware/posix/board_options.hpp"
#include "coopnav/firmware/posix/board_runner.hpp"

namespace {

using namespace coopnav;
using namespace coopnav::firmware::posix;

std::atomic<BoardRunner*> g_runner{nullptr};

void on_stop_signal(int) {
  if (BoardRunner* runner = g_runner.load()) runner->request_stop();
}

void print_frame(const CanFrame& frame) {
  std::printf("  inproc  %03X   [%u] ", static_cast<unsigned>(frame.id), static_cast<unsigned>(frame.dlc));
  for (unsigned i = 0; i < frame.dlc; ++i) std::printf(" %02X", static_cast<unsigned>(frame.data[i]));
  std::printf("\n");
}

void print_stats(const BoardRunner& runner) {
  const TickStats& s = runner.stats();
  std::fprintf(stderr,
               "coopnav-board: %llu ticks, tick execution min %.1f us, mean %.2f us, max %.1f us; "
               "missed deadlines %llu, max wake-up lateness %.1f us; final state %s\n",
               static_cast<unsigned long long>(s.ticks), static_cast<double>(s.min_ns) / 1e3, s.mean_ns / 1e3,
               static_cast<double>(s.max_ns) / 1e3, static_cast<unsigned long long>(s.missed_deadlines),
               static_cast<double>(s.max_lateness_ns) / 1e3, proto::to_string(runner.state()));
}

int run_on(CanPort& port, const BoardOptions& options) {
  BoardRunner runner(options, port);
  g_runner.store(&runner);
  runner.run(options.duration_s);
  g_runner.store(nullptr);
  if (options.print_stats) print_stats(runner);
  return 0;
}

int run_socketcan(const BoardOptions& options) {
  auto port = std::make_unique<can::SocketCanPort>();
  const CanStatus status = port->open(options.can.c_str());
  if (status == CanStatus::kInvalidArgument)
    throw std::runtime_error("--can: '" + options.can + "' is not a valid interface name");
  if (status == CanStatus::kIoError) {
    throw std::runtime_error("cannot open a CAN_RAW socket (errno " + std::to_string(port->last_errno()) +
                             "): this kernel has no SocketCAN; use --can inproc or the VM of tools/hil-run");
  }
  if (status == CanStatus::kInterfaceDown) {
    throw std::runtime_error("CAN interface '" + options.can +
                             "' is absent or down; for a virtual bus: "
                             "ip link add dev " +
                             options.can + " type vcan && ip link set up " + options.can);
  }
  return run_on(*port, options);
}

int run_inproc(const BoardOptions& options) {
  // The in-process bus: the board and a monitor that prints what it sends.
  static can::InProcessBus bus;
  can::InProcessNode* board_node = bus.add_node();
  can::InProcessNode* monitor = bus.add_node();
  std::atomic<bool> done{false};
  std::thread printer([&] {
    CanFrame frame;
    while (!done.load()) {
      if (monitor->receive(frame, 50'000'000) == CanStatus::kOk) print_frame(frame);
    }
  });
  int result = 1;
  try {
    result = run_on(*board_node, options);
  } catch (...) {
    done.store(true);
    printer.join();
    throw;
  }
  done.store(true);
  printer.join();
  std::fflush(stdout);
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    bool help = false;
    const BoardOptions options = parse_board_options(argc, argv, help);
    if (help) {
      std::fputs(board_usage(), stdout);
      return 0;
    }
    struct sigaction action {};
    action.sa_handler = on_stop_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    return options.can == "inproc" ? run_inproc(options) : run_socketcan(options);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "coopnav-board: %s\n", error.what());
    return 1;
  }
}
