// `coopnav board-config --can IFACE --node N get|set KEY VALUE|save|reset|defaults`:
// a board's stored parameters over CAN (docs/firmware.md, "Configuration over CAN").
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "command.hpp"
#include "coopnav/boot/boot_client.hpp"
#include "coopnav/can/socketcan_open.hpp"
#include "coopnav/protocol.hpp"
#include "coopnav/shared/board_config_keys.hpp"

namespace {

using namespace coopnav;
using proto::BootOpcode;

std::uint32_t bits_of(float value) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof(bits));
  return bits;
}

float float_of(std::uint32_t bits) {
  float value = 0.0F;
  std::memcpy(&value, &bits, sizeof(value));
  return value;
}

int config_main(int argc, char** argv) {
  std::string iface;
  int node = 0;
  std::vector<std::string> words;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--can" && i + 1 < argc) {
      iface = argv[++i];
    } else if (arg == "--node" && i + 1 < argc) {
      node = std::atoi(argv[++i]);
    } else if (arg == "--help" || arg == "-h") {
      std::puts(
          "usage: coopnav board-config --can IFACE --node N get [KEY] | set KEY VALUE | save | reset | defaults\n"
          "get/set work on the board's pending configuration; save writes it to the configuration\n"
          "page (record with CRC and version); reset restarts the board, which then runs with it;\n"
          "defaults puts the built-in values into the pending copy. Keys: wheel kp ki max_accel\n"
          "duty_limit max_velocity watchdog_timeout_ms node_id; pan-tilt pan_min pan_max tilt_min\n"
          "tilt_max pan_slew tilt_slew watchdog_timeout_ms.");
      return app::kExitDone;
    } else {
      words.push_back(arg);
    }
  }
  if (iface.empty() || node < 1 || node > 3 || words.empty()) {
    throw app::UsageError("coopnav board-config: --can IFACE, --node 1..3 and get|set|save|reset|defaults are needed");
  }
  std::unique_ptr<can::SocketCanPort> port;
  try {
    port = can::open_socketcan(iface);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopnav board-config: error: %s\n", e.what());
    return app::kExitCannotStart;
  }
  boot::BootClient client(*port, static_cast<std::uint16_t>(::getpid()));
  const auto n = static_cast<std::uint8_t>(node);
  const auto identity = client.identify(n, std::chrono::milliseconds(900));
  if (!identity) {
    std::fprintf(stderr, "coopnav board-config: error: node %d does not answer\n", node);
    return app::kExitFailed;
  }
  if (identity->in_bootloader) {
    std::fprintf(stderr,
                 "coopnav board-config: error: node %d is in its bootloader; the configuration is served by "
                 "the application\n",
                 node);
    return app::kExitFailed;
  }
  auto run = [&](BootOpcode opcode, std::uint8_t key, std::uint32_t value) {
    const auto r = client.command(n, static_cast<std::uint8_t>(opcode), key, value, std::chrono::milliseconds(1000));
    if (!r) throw std::runtime_error("no answer");
    if (r->status != 0) throw std::runtime_error(std::string("refused: ") + boot::status_name(r->status));
    return *r;
  };
  const std::string& verb = words[0];
  try {
    if (verb == "get") {
      for (const boot::ConfigKey& k : boot::kConfigKeys) {
        if (k.board_type != identity->board_type) continue;
        if (words.size() > 1 && k.name != words[1]) continue;
        const auto r = run(BootOpcode::kConfigGet, k.key, 0);
        std::printf("%.*s = %g %.*s\n", static_cast<int>(k.name.size()), k.name.data(),
                    static_cast<double>(float_of(r.value)), static_cast<int>(k.unit.size()), k.unit.data());
      }
    } else if (verb == "set" && words.size() == 3) {
      const boot::ConfigKey* k = boot::find_config_key(identity->board_type, words[1]);
      if (k == nullptr) throw app::UsageError("coopnav board-config: unknown key '" + words[1] + "' for this board");
      char* end = nullptr;
      const float value = std::strtof(words[2].c_str(), &end);
      if (end == words[2].c_str() || *end != '\0') throw app::UsageError("coopnav board-config: bad value");
      run(BootOpcode::kConfigSet, k->key, bits_of(value));
      std::printf("%s = %g (pending; save and reset to use it)\n", words[1].c_str(), static_cast<double>(value));
    } else if (verb == "save") {
      run(BootOpcode::kConfigSave, 0, 0);
      std::printf("saved\n");
    } else if (verb == "defaults") {
      run(BootOpcode::kConfigDefaults, 0, 0);
      std::printf("defaults restored (pending; save to keep them)\n");
    } else if (verb == "reset") {
      run(BootOpcode::kReset, 0, 0);
      std::printf("reset\n");
    } else {
      throw app::UsageError("coopnav board-config: get [KEY] | set KEY VALUE | save | reset | defaults");
    }
  } catch (const app::UsageError&) {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coopnav board-config: error: %s\n", e.what());
    return app::kExitFailed;
  }
  return app::kExitDone;
}

const app::CommandRegistration kRegistration{
    {"board-config", "get, set, save the parameters of a board over CAN (gains, limits, watchdog, node id)",
     &config_main}};

}  // namespace
