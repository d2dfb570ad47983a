// coopnav-board command line; see board_options.hpp.
#include "coopnav/firmware/posix/board_options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "coopnav/firmware/core/board_state.hpp"

namespace coopnav::firmware::posix {
namespace {

double to_double(std::string_view option, const char* text) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !std::isfinite(value)) {
    throw std::runtime_error(std::string(option) + ": '" + text + "' is not a number");
  }
  return value;
}

std::uint32_t to_uint(std::string_view option, const char* text, std::uint32_t max) {
  const double value = to_double(option, text);
  if (value < 0 || value > max || value != std::floor(value)) {
    throw std::runtime_error(std::string(option) + ": '" + text + "' must be an integer in [0, " + std::to_string(max) +
                             "]");
  }
  return static_cast<std::uint32_t>(value);
}

}  // namespace

const char* board_usage() noexcept {
  return "usage: coopnav-board --type wheel|pan_tilt --can IFACE|inproc [options]\n"
         "\n"
         "Runs a board's firmware core (the same code as the STM32 image) on Linux:\n"
         "on a SocketCAN interface (vcan0, can0, ...) or on an in-process bus with a\n"
         "monitor that prints the board's frames (\"inproc\"), against a plant model\n"
         "(DC motor + gearbox + quadrature encoder, or two hobby servos), ticking at\n"
         "1 kHz on CLOCK_MONOTONIC absolute deadlines.\n"
         "\n"
         "  --type wheel|pan_tilt     board core to run (required)\n"
         "  --node N                 node id: 1 left wheel, 2 right wheel, 3 pan-tilt\n"
         "                           (default 1 for wheel, 3 for pan_tilt)\n"
         "  --can IFACE|inproc       CAN interface or the in-process bus (required)\n"
         "  --duration S             stop after S seconds (default: until SIGINT/SIGTERM)\n"
         "  --timeout-ms MS          command watchdog (default 100 wheel, 500 pan-tilt)\n"
         "  --on-timeout ACTION      wheel: ramp|brake (default ramp); pan_tilt: hold|park (default hold)\n"
         "  --watchdog-ms MS         emulated IWDG: abort when a tick hangs MS ms (default 50)\n"
         "  --stats                  print tick execution time statistics on exit\n"
         "wheel controller:\n"
         "  --kp K --ki K            PI gains, duty per rad/s and per rad (default 0.125, 2.5)\n"
         "  --max-accel A            setpoint acceleration limit, rad/s^2 (default 200)\n"
         "  --duty-limit D           output saturation, (0, 1] (default 1)\n"
         "wheel plant:\n"
         "  --motor-gain G           motor no-load speed per volt, rad/s/V (default 52.4)\n"
         "  --gear-ratio R           motor turns per wheel turn (default 30)\n"
         "  --motor-tau S            mechanical time constant, s (default 0.05)\n"
         "  --friction-v V           Coulomb friction as a voltage (default 0.6)\n"
         "  --supply-v V             supply voltage (default 12)\n"
         "  --cpr N                  encoder counts per wheel revolution, x4 (default 2048)\n"
         "  --encoder-noise C        encoder reading noise sigma, counts (default 0)\n"
         "  --seed N                 noise seed (default 1)\n"
         "pan-tilt:\n"
         "  --slew R                 slew-rate limit of both servos, rad/s (default 2)\n"
         "  --servo-speed R          plant servo speed, rad/s (default 5)\n"
         "  -h, --help               this text\n"
         "\n"
         "Exit status: 0 after --duration or a signal; 1 on a start-up error (message on\n"
         "stderr); the process aborts (SIGABRT) when the emulated watchdog expires.\n";
}

BoardOptions parse_board_options(int argc, char** argv, bool& help) {
  BoardOptions options;
  help = false;
  bool have_type = false;
  bool have_can = false;
  bool have_node = false;
  bool have_timeout = false;
  std::uint32_t node = 0;
  std::uint32_t timeout_ms = 0;
  std::string on_timeout;
  double slew = -1.0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "-h" || arg == "--help") {
      help = true;
      return options;
    }
    if (arg == "--stats") {
      options.print_stats = true;
      continue;
    }
    if (i + 1 >= argc) throw std::runtime_error(std::string(arg) + " needs a value (see --help)");
    const char* value = argv[++i];
    if (arg == "--type") {
      const std::string_view type = value;
      if (type == "wheel")
        options.type = BoardType::kWheel;
      else if (type == "pan_tilt")
        options.type = BoardType::kPanTilt;
      else
        throw std::runtime_error("--type: '" + std::string(type) + "' is not wheel or pan_tilt");
      have_type = true;
    } else if (arg == "--node") {
      node = to_uint(arg, value, 255);
      have_node = true;
    } else if (arg == "--can") {
      options.can = value;
      have_can = !options.can.empty();
    } else if (arg == "--duration") {
      options.duration_s = to_double(arg, value);
      if (options.duration_s < 0) throw std::runtime_error("--duration must be >= 0");
    } else if (arg == "--timeout-ms") {
      timeout_ms = to_uint(arg, value, 65535);
      have_timeout = true;
    } else if (arg == "--on-timeout") {
      on_timeout = value;
    } else if (arg == "--watchdog-ms") {
      options.watchdog_ms = to_uint(arg, value, 60000);
    } else if (arg == "--kp") {
      options.wheel.kp_duty_per_rad_s = static_cast<float>(to_double(arg, value));
    } else if (arg == "--ki") {
      options.wheel.ki_duty_per_rad = static_cast<float>(to_double(arg, value));
    } else if (arg == "--max-accel") {
      options.wheel.max_accel_rad_s2 = static_cast<float>(to_double(arg, value));
    } else if (arg == "--duty-limit") {
      options.wheel.duty_limit = static_cast<float>(to_double(arg, value));
    } else if (arg == "--motor-gain") {
      options.motor.motor_gain_rad_s_per_v = to_double(arg, value);
    } else if (arg == "--gear-ratio") {
      options.motor.gear_ratio = to_double(arg, value);
    } else if (arg == "--motor-tau") {
      options.motor.time_constant_s = to_double(arg, value);
    } else if (arg == "--friction-v") {
      options.motor.friction_v = to_double(arg, value);
    } else if (arg == "--supply-v") {
      options.motor.supply_voltage_v = to_double(arg, value);
    } else if (arg == "--cpr") {
      options.encoder.counts_per_rev = to_double(arg, value);
      options.wheel.counts_per_rev = static_cast<float>(options.encoder.counts_per_rev);
    } else if (arg == "--encoder-noise") {
      options.encoder.noise_counts = to_double(arg, value);
    } else if (arg == "--seed") {
      options.encoder.seed = to_uint(arg, value, UINT32_MAX);
    } else if (arg == "--slew") {
      slew = to_double(arg, value);
    } else if (arg == "--servo-speed") {
      options.servo.max_speed_rad_s = to_double(arg, value);
    } else {
      throw std::runtime_error("unknown option '" + std::string(arg) + "' (see --help)");
    }
  }
  if (!have_type) throw std::runtime_error("--type wheel|pan_tilt is required (see --help)");
  if (!have_can) throw std::runtime_error("--can IFACE|inproc is required (see --help)");
  if (options.motor.gear_ratio <= 0 || options.motor.time_constant_s <= 0 || options.motor.supply_voltage_v <= 0 ||
      options.encoder.counts_per_rev < 1 || options.encoder.noise_counts < 0 || options.servo.max_speed_rad_s <= 0) {
    throw std::runtime_error("plant parameters must be positive (gear ratio, time constant, supply, cpr, speeds)");
  }
  if (options.type == BoardType::kWheel) {
    options.wheel.node_id = have_node ? static_cast<std::uint8_t>(node) : proto::kNodeWheelL;
    if (have_timeout) options.wheel.command_timeout_ms = static_cast<std::uint16_t>(timeout_ms);
    if (on_timeout == "brake")
      options.wheel.timeout_action = TimeoutAction::kBrake;
    else if (on_timeout.empty() || on_timeout == "ramp")
      options.wheel.timeout_action = TimeoutAction::kRampToZero;
    else
      throw std::runtime_error("--on-timeout for a wheel is ramp or brake, not '" + on_timeout + "'");
    if (validate(options.wheel) != WheelConfigStatus::kOk) {
      throw std::runtime_error(
          "invalid wheel configuration (node must be 1 or 2, gains >= 0, duty limit in (0, 1], "
          "acceleration > 0, timeout > 0)");
    }
  } else {
    options.pan_tilt.node_id = have_node ? static_cast<std::uint8_t>(node) : proto::kNodePanTilt;
    if (have_timeout) options.pan_tilt.command_timeout_ms = static_cast<std::uint16_t>(timeout_ms);
    if (on_timeout == "park")
      options.pan_tilt.timeout_action = PanTiltTimeoutAction::kPark;
    else if (on_timeout.empty() || on_timeout == "hold")
      options.pan_tilt.timeout_action = PanTiltTimeoutAction::kHold;
    else
      throw std::runtime_error("--on-timeout for the pan-tilt is hold or park, not '" + on_timeout + "'");
    if (slew >= 0) {
      for (ServoCalibration& servo : options.pan_tilt.servo) servo.max_slew_rad_s = static_cast<float>(slew);
    }
    if (validate(options.pan_tilt) != PanTiltConfigStatus::kOk) {
      throw std::runtime_error("invalid pan-tilt configuration (node must be 3, slew > 0, timeout > 0)");
    }
  }
  return options;
}

}  // namespace coopnav::firmware::posix
