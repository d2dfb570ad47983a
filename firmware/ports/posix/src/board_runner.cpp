// POSIX board runner; see board_runner.hpp.
#include "coopnav/firmware/posix/board_runner.hpp"

#include <stdexcept>

namespace coopnav::firmware::posix {
namespace {

constexpr double kPeriodS = 0.001;

}  // namespace

BoardRunner::BoardRunner(const BoardOptions& options, CanPort& can) : options_(options) {
  if (options.type == BoardType::kWheel) {
    wheel_plant_ = std::make_unique<plant::WheelPlant>(options.motor, options.encoder);
    wheel_ = std::make_unique<WheelBoard>(WheelBoardHal{can, *wheel_plant_, *wheel_plant_, watchdog_});
    if (wheel_->configure(options.wheel, watchdog_.caused_last_reset()) != WheelConfigStatus::kOk) {
      throw std::runtime_error("the wheel board refused its configuration");
    }
  } else {
    pan_tilt_plant_ = std::make_unique<plant::PanTiltPlant>(options.servo);
    pan_tilt_ = std::make_unique<PanTiltBoard>(PanTiltBoardHal{can, *pan_tilt_plant_, watchdog_});
    if (pan_tilt_->configure(options.pan_tilt, watchdog_.caused_last_reset()) != PanTiltConfigStatus::kOk) {
      throw std::runtime_error("the pan-tilt board refused its configuration");
    }
  }
}

BoardRunner::~BoardRunner() = default;

void BoardRunner::attach_service(ServiceEndpoint* service) noexcept {
  service_ = service;
  if (wheel_) wheel_->attach_service(service);
  if (pan_tilt_) pan_tilt_->attach_service(service);
}

BoardState BoardRunner::state() const noexcept { return wheel_ ? wheel_->state() : pan_tilt_->state(); }

void BoardRunner::step() noexcept {
  const std::int64_t start = monotonic_ns();
  if (wheel_) {
    wheel_->tick();
  } else {
    pan_tilt_->tick();
  }
  const std::int64_t elapsed = monotonic_ns() - start;
  if (wheel_plant_) wheel_plant_->step(kPeriodS);
  if (pan_tilt_plant_) pan_tilt_plant_->step(kPeriodS);
  if (stats_.ticks == 0 || elapsed < stats_.min_ns) stats_.min_ns = elapsed;
  if (elapsed > stats_.max_ns) stats_.max_ns = elapsed;
  ++stats_.ticks;
  sum_ns_ += static_cast<double>(elapsed);
  stats_.mean_ns = sum_ns_ / static_cast<double>(stats_.ticks);
}

void BoardRunner::run(double duration_s) noexcept {
  watchdog_.start(options_.watchdog_ms);
  tick_.restart();
  const auto limit = static_cast<std::uint64_t>(duration_s * 1000.0 + 0.5);
  for (;;) {
    if (duration_s > 0.0 && tick_.ticks() >= limit) break;
    if (tick_.wait_next() == hal::TickStatus::kStopped) break;
    if (tick_.last_lateness_ns() > stats_.max_lateness_ns) stats_.max_lateness_ns = tick_.last_lateness_ns();
    step();
    if (service_ != nullptr && service_->request() != ServiceRequest::kNone) break;
  }
  watchdog_.disarm();
  stats_.missed_deadlines = tick_.missed_ticks();
}

}  // namespace coopnav::firmware::posix
