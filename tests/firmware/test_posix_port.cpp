// POSIX port: command-line options (defaults, every refusal with its message)
// and the board runner stepping the real core against the plant on the
// in-process bus.
#include <CppUTest/TestHarness.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "coopnav/can/inprocess_bus.hpp"
#include "coopnav/firmware/posix/board_options.hpp"
#include "coopnav/firmware/posix/board_runner.hpp"
#include "coopnav/protocol.hpp"

using namespace coopnav;
using namespace coopnav::firmware;
using namespace coopnav::firmware::posix;

namespace {

BoardOptions parse(std::vector<std::string> args, bool* help_out = nullptr) {
  args.insert(args.begin(), "coopnav-board");
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  bool help = false;
  BoardOptions options = parse_board_options(static_cast<int>(argv.size()), argv.data(), help);
  if (help_out != nullptr) *help_out = help;
  return options;
}

// The message parse() throws, or "" when it accepts the arguments.
std::string refusal(std::vector<std::string> args) {
  try {
    parse(std::move(args));
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "";
}

bool contains(const std::string& text, const char* needle) { return text.find(needle) != std::string::npos; }

}  // namespace

TEST_GROUP(PosixOptions){};

TEST(PosixOptions, WheelDefaultsAreNodeOneWithTheDefaultConfiguration) {
  const BoardOptions options = parse({"--type", "wheel", "--can", "vcan0"});
  CHECK(options.type == BoardType::kWheel);
  UNSIGNED_LONGS_EQUAL(proto::kNodeWheelL, options.wheel.node_id);
  UNSIGNED_LONGS_EQUAL(100, options.wheel.command_timeout_ms);
  CHECK(options.wheel.timeout_action == TimeoutAction::kRampToZero);
  STRCMP_EQUAL("vcan0", options.can.c_str());
}

TEST(PosixOptions, PanTiltDefaultsToNodeThree) {
  const BoardOptions options =
      parse({"--type", "pan_tilt", "--can", "inproc", "--on-timeout", "park", "--slew", "1.5"});
  UNSIGNED_LONGS_EQUAL(proto::kNodePanTilt, options.pan_tilt.node_id);
  CHECK(options.pan_tilt.timeout_action == PanTiltTimeoutAction::kPark);
  DOUBLES_EQUAL(1.5, static_cast<double>(options.pan_tilt.servo[1].max_slew_rad_s), 1e-6);
}

TEST(PosixOptions, PlantAndControllerOptionsReachTheirStructs) {
  const BoardOptions options = parse({"--type", "wheel", "--can", "x", "--node", "2", "--kp", "0.2", "--cpr", "4096",
                                      "--motor-tau", "0.08", "--timeout-ms", "250", "--on-timeout", "brake"});
  UNSIGNED_LONGS_EQUAL(2, options.wheel.node_id);
  DOUBLES_EQUAL(0.2, static_cast<double>(options.wheel.kp_duty_per_rad_s), 1e-6);
  DOUBLES_EQUAL(4096.0, options.encoder.counts_per_rev, 0.0);
  DOUBLES_EQUAL(4096.0, static_cast<double>(options.wheel.counts_per_rev), 0.0);  // core and plant agree
  DOUBLES_EQUAL(0.08, options.motor.time_constant_s, 0.0);
  UNSIGNED_LONGS_EQUAL(250, options.wheel.command_timeout_ms);
  CHECK(options.wheel.timeout_action == TimeoutAction::kBrake);
}

TEST(PosixOptions, HelpIsRecognisedAndDescribesEveryRequiredOption) {
  bool help = false;
  parse({"--help"}, &help);
  CHECK(help);
  CHECK(contains(board_usage(), "--type wheel|pan_tilt"));
  CHECK(contains(board_usage(), "--can IFACE|inproc"));
}

TEST(PosixOptions, RefusesWhatItCannotRunWithAnActionableMessage) {
  CHECK(contains(refusal({"--can", "vcan0"}), "--type wheel|pan_tilt is required"));
  CHECK(contains(refusal({"--type", "wheel"}), "--can IFACE|inproc is required"));
  CHECK(contains(refusal({"--type", "robot", "--can", "x"}), "not wheel or pan_tilt"));
  CHECK(contains(refusal({"--type", "wheel", "--can", "x", "--node", "3"}), "invalid wheel configuration"));
  CHECK(contains(refusal({"--type", "pan_tilt", "--can", "x", "--node", "1"}), "invalid pan-tilt configuration"));
  CHECK(contains(refusal({"--type", "wheel", "--can", "x", "--kp", "fast"}), "is not a number"));
  CHECK(contains(refusal({"--type", "wheel", "--can", "x", "--on-timeout", "park"}), "ramp or brake"));
  CHECK(contains(refusal({"--type", "wheel", "--can", "x", "--bogus", "1"}), "unknown option"));
  CHECK(contains(refusal({"--type", "wheel", "--can"}), "needs a value"));
  CHECK(contains(refusal({"--type", "wheel", "--can", "x", "--gear-ratio", "0"}), "must be positive"));
}

TEST_GROUP(PosixRunner){};

TEST(PosixRunner, StepsTheWheelCoreAgainstThePlantOnTheInProcessBus) {
  auto bus = std::make_unique<can::InProcessBus>();
  can::InProcessNode* board_node = bus->add_node();
  can::InProcessNode* host = bus->add_node();
  BoardOptions options = parse({"--type", "wheel", "--can", "inproc"});
  BoardRunner runner(options, *board_node);
  proto::WheelVelocityCmd command;
  command.velocity_setpoint_rad_s = 6.0F;
  CanFrame frame;
  proto::WheelOdometry last{};
  int odometry = 0;
  for (int i = 0; i < 1000; ++i) {
    if (i % 20 == 0) {
      encode(command, proto::kNodeWheelL, frame);
      CHECK(host->send(frame, 0) == CanStatus::kOk);
    }
    runner.step();
    while (host->receive(frame, 0) == CanStatus::kOk) {
      std::uint8_t node = 0;
      if (decode(frame, last, node) == proto::DecodeStatus::kOk) ++odometry;
    }
  }
  CHECK(odometry >= 100);  // 100 Hz plus the state-change reports
  CHECK(last.state == proto::BoardState::kRunning);
  DOUBLES_EQUAL(6.0, static_cast<double>(last.measured_velocity_rad_s), 0.4);
  DOUBLES_EQUAL(6.0, runner.wheel_plant()->motor().velocity_rad_s(), 0.1);
  UNSIGNED_LONGS_EQUAL(1000, runner.stats().ticks);
}

TEST(PosixRunner, PanTiltServosFollowTheCommand) {
  auto bus = std::make_unique<can::InProcessBus>();
  can::InProcessNode* board_node = bus->add_node();
  can::InProcessNode* host = bus->add_node();
  BoardRunner runner(parse({"--type", "pan_tilt", "--can", "inproc"}), *board_node);
  proto::PanTiltCmd command;
  command.pan_angle_rad = 0.5F;
  command.tilt_angle_rad = -0.25F;
  CanFrame frame;
  for (int i = 0; i < 600; ++i) {
    if (i % 20 == 0) {
      encode(command, frame);
      host->send(frame, 0);
    }
    runner.step();
    while (host->receive(frame, 0) == CanStatus::kOk) {
    }
  }
  // The plant servo sits where the calibrated pulse puts it (default map: ±π/2 ↔ 1–2 ms).
  DOUBLES_EQUAL(0.5, runner.pan_tilt_plant()->servo(0).angle_rad(), 0.002);
  DOUBLES_EQUAL(-0.25, runner.pan_tilt_plant()->servo(1).angle_rad(), 0.002);
}
