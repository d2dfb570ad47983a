// coopnav/app/command.hpp — the subcommands of the `coopnav` executable.
//
// Each subcommand lives in its own host/app/cmd_<name>.cpp and registers itself
// with a static CommandRegistration. Not real-time code: start-up and tools only.
#pragma once

#include <stdexcept>
#include <string_view>

namespace coopnav::app {

// Exit status, one rule for every command (`coopnav --help` states it):
//   0  done (a mission completed, a file written);
//   1  it ran and the result is a failure (a mission aborted, a calibration
//      its images or points cannot give);
//   2  it could not start: bad usage, an unreadable or invalid file, a device
//      or server that cannot be opened.
inline constexpr int kExitDone = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitCannotStart = 2;

// Bad arguments or an unreadable input file: exit 2 (as ConfigError), one line.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// argv[0] is the subcommand's name; returns the process exit code.
using CommandMain = int (*)(int argc, char** argv);

struct Command {
  std::string_view name;
  std::string_view summary;  // one line for `coopnav --help`
  CommandMain main;
};

// Registers a command at static-initialisation time.
struct CommandRegistration {
  explicit CommandRegistration(const Command& command) noexcept;
};

// All registered commands, sorted by name.
const Command* find_command(std::string_view name) noexcept;
void for_each_command(void (*visit)(const Command&)) noexcept;

}  // namespace coopnav::app
