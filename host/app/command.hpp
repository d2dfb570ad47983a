// coopnav/app/command.hpp — the subcommands of the `coopnav` executable.
//
// Each subcommand lives in its own host/app/cmd_<name>.cpp and registers itself
// with a static CommandRegistration. Not real-time code: start-up and tools only.
#pragma once

#include <string_view>

namespace coopnav::app {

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
