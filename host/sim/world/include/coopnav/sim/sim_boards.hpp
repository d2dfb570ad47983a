// coopnav/sim/sim_boards.hpp — the REAL board firmware cores (firmware/core
// WheelBoard, PanTiltBoard) stepped in-process by the world simulator, each
// against its plant (firmware/plant: DC motor + quadrature encoder, two hobby
// servos) and a CAN port of the simulator's bus.
//
// tick() is one 1 ms control period exactly as the POSIX port runs it
// (firmware/ports/posix board_runner.cpp): the core's tick() with the plant's
// current readings, then the plant advanced by 1 ms with the outputs the core
// just set. A board can be powered off (fault injection): its core is no
// longer ticked (no frames, no heartbeats), the H-bridge is open (the motor
// coasts) or the servos get no pulses (limp); powering on again reboots the
// core (a fresh core, configured, stale received frames discarded as a reset
// controller would).
//
// Memory: inline (a core ~0.7 KiB, a wheel plant ~5 KiB), no heap.
// tick() is O(1) (the core's bound), noexcept, allocation free. Construction
// and set_powered(true) are configuration-time (they may throw on a refused
// configuration at construction only).
#pragma once

#include <cstdint>
#include <optional>

#include "coopnav/firmware/core/pan_tilt_board.hpp"
#include "coopnav/firmware/core/wheel_board.hpp"
#include "coopnav/firmware/fake/fake_hal.hpp"
#include "coopnav/firmware/plant/plant_hal.hpp"
#include "coopnav/shared/can_port.hpp"

namespace coopnav::sim {

inline constexpr double kBoardTickS = 0.001;  // the cores' 1 kHz control period

struct SimWheelParams {
  firmware::WheelConfig config{};
  firmware::plant::DcMotorParams motor{};
  firmware::plant::QuadratureEncoderParams encoder{};
};

class SimWheelBoard {
 public:
  // `can` must outlive the board. Throws std::invalid_argument when the core
  // refuses the configuration.
  SimWheelBoard(CanPort& can, const SimWheelParams& params);
  SimWheelBoard(const SimWheelBoard&) = delete;
  SimWheelBoard& operator=(const SimWheelBoard&) = delete;

  void tick() noexcept;
  void set_powered(bool powered) noexcept;
  bool powered() const noexcept { return powered_; }

  // The wheel as the plant moves it (after the gearbox): what drives the robot.
  double wheel_velocity_rad_s() const noexcept { return plant_.motor().velocity_rad_s(); }
  double wheel_angle_rad() const noexcept { return plant_.motor().angle_rad(); }
  const firmware::WheelBoard& core() const noexcept { return *core_; }
  const firmware::plant::WheelPlant& plant() const noexcept { return plant_; }
  std::uint32_t boots() const noexcept { return boots_; }

 private:
  void boot() noexcept;

  CanPort& can_;
  SimWheelParams params_;
  firmware::plant::WheelPlant plant_;
  firmware::fake::FakeWatchdog watchdog_;
  std::optional<firmware::WheelBoard> core_;
  bool powered_ = true;
  std::uint32_t boots_ = 0;
};

struct SimPanTiltParams {
  firmware::PanTiltConfig config{};
  firmware::plant::ServoModelParams servo{};
};

class SimPanTiltBoard {
 public:
  static constexpr std::size_t kPan = firmware::PanTiltConfig::kPan;
  static constexpr std::size_t kTilt = firmware::PanTiltConfig::kTilt;

  SimPanTiltBoard(CanPort& can, const SimPanTiltParams& params);
  SimPanTiltBoard(const SimPanTiltBoard&) = delete;
  SimPanTiltBoard& operator=(const SimPanTiltBoard&) = delete;

  void tick() noexcept;
  void set_powered(bool powered) noexcept;
  bool powered() const noexcept { return powered_; }

  // Physical servo angles (the plant): pan positive left, tilt positive down.
  double pan_rad() const noexcept { return plant_.servo(kPan).angle_rad(); }
  double tilt_rad() const noexcept { return plant_.servo(kTilt).angle_rad(); }
  const firmware::PanTiltBoard& core() const noexcept { return *core_; }
  const firmware::plant::PanTiltPlant& plant() const noexcept { return plant_; }
  std::uint32_t boots() const noexcept { return boots_; }

 private:
  void boot() noexcept;

  CanPort& can_;
  SimPanTiltParams params_;
  firmware::plant::PanTiltPlant plant_;
  firmware::fake::FakeWatchdog watchdog_;
  std::optional<firmware::PanTiltBoard> core_;
  bool powered_ = true;
  std::uint32_t boots_ = 0;
};

}  // namespace coopnav::sim
