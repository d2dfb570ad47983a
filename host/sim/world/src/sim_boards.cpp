// In-process board cores on their plants; see sim_boards.hpp.
#include "coopnav/sim/sim_boards.hpp"

#include <stdexcept>

namespace coopnav::sim {
namespace {

// A reset CAN controller starts with an empty receive FIFO.
void discard_received(CanPort& can) noexcept {
  CanFrame frame;
  while (can.receive(frame, 0) == CanStatus::kOk) {
  }
}

}  // namespace

SimWheelBoard::SimWheelBoard(CanPort& can, const SimWheelParams& params)
    : can_(can), params_(params), plant_(params.motor, params.encoder) {
  if (firmware::validate(params.config) != firmware::WheelConfigStatus::kOk)
    throw std::invalid_argument("simulated wheel board: the firmware core refuses its configuration");
  boot();
}

void SimWheelBoard::boot() noexcept {
  discard_received(can_);
  core_.emplace(firmware::WheelBoardHal{can_, plant_, plant_, watchdog_});
  core_->configure(params_.config, false);
  ++boots_;
}

void SimWheelBoard::tick() noexcept {
  if (powered_) core_->tick();
  plant_.step(kBoardTickS);
}

void SimWheelBoard::set_powered(bool powered) noexcept {
  if (powered == powered_) return;
  powered_ = powered;
  if (powered) {
    boot();
  } else {
    plant_.coast();  // no gate drive: the bridge is open
  }
}

SimPanTiltBoard::SimPanTiltBoard(CanPort& can, const SimPanTiltParams& params)
    : can_(can), params_(params), plant_(params.servo) {
  if (firmware::validate(params.config) != firmware::PanTiltConfigStatus::kOk)
    throw std::invalid_argument("simulated pan-tilt board: the firmware core refuses its configuration");
  boot();
}

void SimPanTiltBoard::boot() noexcept {
  discard_received(can_);
  core_.emplace(firmware::PanTiltBoardHal{can_, plant_, watchdog_});
  core_->configure(params_.config, false);
  ++boots_;
}

void SimPanTiltBoard::tick() noexcept {
  if (powered_) core_->tick();
  plant_.step(kBoardTickS);
}

void SimPanTiltBoard::set_powered(bool powered) noexcept {
  if (powered == powered_) return;
  powered_ = powered;
  if (powered) {
    boot();
  } else {
    plant_.disable(kPan);  // no pulses: the servos go limp where they are
    plant_.disable(kTilt);
  }
}

}  // namespace coopnav::sim
