// coopnav/firmware/posix/board_options.hpp — command line of coopnav-board:
// which board, which bus, and the plant and configuration it runs with.
// Start-up only: parse() allocates and throws std::runtime_error with a
// message a person can act on.
#pragma once

#include <cstdint>
#include <string>

#include "coopnav/firmware/core/pan_tilt_config.hpp"
#include "coopnav/firmware/core/wheel_config.hpp"
#include "coopnav/firmware/plant/dc_motor.hpp"
#include "coopnav/firmware/plant/quadrature_encoder.hpp"
#include "coopnav/firmware/plant/servo_model.hpp"

namespace coopnav::firmware::posix {

enum class BoardType : std::uint8_t { kWheel, kPanTilt };

struct BoardOptions {
  BoardType type = BoardType::kWheel;
  std::string can = "vcan0";       // interface name or "inproc"
  double duration_s = 0.0;         // 0: until SIGINT/SIGTERM
  std::uint32_t watchdog_ms = 50;  // emulated IWDG: the process aborts if a tick hangs this long
  bool print_stats = false;        // tick execution statistics on exit (stderr)
  WheelConfig wheel{};
  PanTiltConfig pan_tilt{};
  plant::DcMotorParams motor{};
  plant::QuadratureEncoderParams encoder{};
  plant::ServoModelParams servo{};
};

// Parses argv (argv[0] is the program). Throws std::runtime_error on a bad
// option; sets `help` and returns defaults when --help is given.
BoardOptions parse_board_options(int argc, char** argv, bool& help);

// The --help text.
const char* board_usage() noexcept;

}  // namespace coopnav::firmware::posix
