// Benchmark: control-tick execution time of the board cores on the POSIX port
// (the real core, the plant-backed HAL, the in-process bus for CAN), and the
// step-response settling time of the default wheel configuration. Prints
// figures; there is no third-party reference for a board tick, so the ratio
// printed is against the 1 ms control period (the budget).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/firmware/posix/board_options.hpp"
#include "coopnav/firmware/posix/board_runner.hpp"
#include "coopnav/firmware/posix/posix_devices.hpp"
#include "coopnav/protocol.hpp"

using namespace coopnav;
using namespace coopnav::firmware;

namespace {

constexpr int kTicks = 200'000;
constexpr double kPeriodNs = 1e6;

struct Figures {
  double min_us, median_us, p99_us, max_us, mean_us;
};

Figures summarize(std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  double sum = 0;
  for (double v : ns) sum += v;
  const auto at = [&](double q) { return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))] / 1e3; };
  return Figures{ns.front() / 1e3, at(0.5), at(0.99), ns.back() / 1e3, sum / static_cast<double>(ns.size()) / 1e3};
}

void print(const char* what, const Figures& f) {
  std::printf("%-34s min %6.2f  median %6.2f  p99 %6.2f  max %7.2f  mean %6.2f us  (mean / 1 ms period = %.4f)\n", what,
              f.min_us, f.median_us, f.p99_us, f.max_us, f.mean_us, f.mean_us * 1e3 / kPeriodNs);
}

CanFrame wheel_command(float v, std::uint8_t counter) {
  proto::WheelVelocityCmd command;
  command.velocity_setpoint_rad_s = v;
  command.counter = counter;
  CanFrame frame;
  encode(command, proto::kNodeWheelL, frame);
  return frame;
}

// Times BoardRunner::step() (core tick + plant) with a host node sending a
// command every 10 ticks and draining the board's telemetry.
Figures time_board(posix::BoardOptions options, bool wheel) {
  auto bus = std::make_unique<can::InProcessBus>();
  can::InProcessNode* board_node = bus->add_node();
  can::InProcessNode* host = bus->add_node();
  options.type = wheel ? posix::BoardType::kWheel : posix::BoardType::kPanTilt;
  posix::BoardRunner runner(options, *board_node);
  std::vector<double> ns;
  ns.reserve(kTicks);
  CanFrame frame;
  proto::PanTiltCmd pan_tilt;
  for (int i = 0; i < kTicks; ++i) {
    if (i % 10 == 0) {
      if (wheel) {
        host->send(wheel_command(i % 4000 < 2000 ? 8.0F : -8.0F, static_cast<std::uint8_t>(i)), 0);
      } else {
        pan_tilt.pan_angle_rad = i % 4000 < 2000 ? 1.0F : -1.0F;
        encode(pan_tilt, frame);
        host->send(frame, 0);
      }
    }
    const std::int64_t start = posix::monotonic_ns();
    runner.step();
    ns.push_back(static_cast<double>(posix::monotonic_ns() - start));
    while (host->receive(frame, 0) == CanStatus::kOk) {
    }
  }
  return summarize(ns);
}

void settling(const posix::BoardOptions& options) {
  auto bus = std::make_unique<can::InProcessBus>();
  can::InProcessNode* board_node = bus->add_node();
  can::InProcessNode* host = bus->add_node();
  posix::BoardOptions wheel = options;
  wheel.type = posix::BoardType::kWheel;
  wheel.wheel.max_accel_rad_s2 = 1e5F;  // a pure step
  posix::BoardRunner runner(wheel, *board_node);
  const double target = 10.0;
  double settled_s = 0.0;
  double peak = 0.0;
  CanFrame frame;
  for (int i = 0; i < 2000; ++i) {
    if (i % 10 == 0) host->send(wheel_command(static_cast<float>(target), static_cast<std::uint8_t>(i)), 0);
    runner.step();
    while (host->receive(frame, 0) == CanStatus::kOk) {
    }
    const double v = runner.wheel_plant()->motor().velocity_rad_s();
    peak = std::max(peak, v);
    if (std::fabs(v - target) > 0.02 * target) settled_s = (i + 1) * 1e-3;
  }
  std::printf(
      "wheel step 0 -> 10 rad/s (default PI kp %.3f ki %.2f, plant tau %.0f ms): 2%% settling %.0f ms, "
      "overshoot %.1f %%\n",
      static_cast<double>(wheel.wheel.kp_duty_per_rad_s), static_cast<double>(wheel.wheel.ki_duty_per_rad),
      wheel.motor.time_constant_s * 1e3, settled_s * 1e3, (peak / target - 1.0) * 100.0);
}

}  // namespace

int main() {
  const posix::BoardOptions options;  // the defaults of coopnav-board
  std::printf("board tick on the POSIX port (%d ticks, in-process bus, plant-backed HAL):\n", kTicks);
  print("wheel board tick + plant step", time_board(options, true));
  print("pan-tilt board tick + plant step", time_board(options, false));
  settling(options);
  return 0;
}
