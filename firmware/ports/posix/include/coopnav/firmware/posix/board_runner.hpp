// coopnav/firmware/posix/board_runner.hpp — one board of the POSIX port: a
// board core, its plant, and the tick loop that steps both.
//
// step() is one control period: the core's tick() with the plant's current
// readings, then the plant advanced by 1 ms with the outputs just set. Its
// execution time (the core's tick alone) is measured with CLOCK_MONOTONIC and
// kept as statistics. run() paces step() with a PosixTickSource until the
// duration elapses or request_stop(). Construction and run() are start-up /
// main-loop code; step() is allocation free.
#pragma once

#include <cstdint>
#include <memory>

#include "coopnav/firmware/core/pan_tilt_board.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "coopnav/firmware/plant/plant_hal.hpp"
#include "coopnav/firmware/posix/board_options.hpp"
#include "coopnav/firmware/posix/posix_devices.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::firmware::posix {

struct TickStats {
  std::uint64_t ticks = 0;
  std::int64_t min_ns = 0;
  std::int64_t max_ns = 0;
  double mean_ns = 0.0;
  std::uint64_t missed_deadlines = 0;
  std::int64_t max_lateness_ns = 0;
};

class BoardRunner {
 public:
  // Builds and configures the board on `can` (which must outlive the runner).
  // Throws std::runtime_error if the configuration is refused.
  BoardRunner(const BoardOptions& options, CanPort& can);
  ~BoardRunner();
  BoardRunner(const BoardRunner&) = delete;
  BoardRunner& operator=(const BoardRunner&) = delete;

  void step() noexcept;
  // Paces step() at 1 kHz; returns after duration_s (0: until request_stop()).
  void run(double duration_s) noexcept;
  void request_stop() noexcept { tick_.request_stop(); }
  // Hands the board's BOOT_* frames to `service` (which must outlive the
  // runner); run() then also returns once the service holds a request
  // (ENTER_BOOTLOADER, RESET): the port's "reset".
  void attach_service(ServiceEndpoint* service) noexcept;

  const TickStats& stats() const noexcept { return stats_; }
  BoardState state() const noexcept;
  // The board cores and plants (null for the other board type).
  const WheelBoard* wheel() const noexcept { return wheel_.get(); }
  const PanTiltBoard* pan_tilt() const noexcept { return pan_tilt_.get(); }
  const plant::WheelPlant* wheel_plant() const noexcept { return wheel_plant_.get(); }
  const plant::PanTiltPlant* pan_tilt_plant() const noexcept { return pan_tilt_plant_.get(); }

 private:
  BoardOptions options_;
  PosixTickSource tick_;
  PosixWatchdog watchdog_;
  std::unique_ptr<plant::WheelPlant> wheel_plant_;
  std::unique_ptr<plant::PanTiltPlant> pan_tilt_plant_;
  std::unique_ptr<WheelBoard> wheel_;
  std::unique_ptr<PanTiltBoard> pan_tilt_;
  const ServiceEndpoint* service_ = nullptr;
  TickStats stats_{};
  double sum_ns_ = 0.0;
};

}  // namespace coopnav::firmware::posix
