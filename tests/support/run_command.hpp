// run_command.hpp — runs a shell command for a test and collects its standard
// output (popen): the way tests start third-party judges (node, python, can-utils)
// and read what they print. Test code only: blocks, allocates.
#pragma once

#include <string>

namespace coopnav::test {

struct CommandOutput {
  int exit_code = -1;  // the command's exit status; -1 when it could not start or was killed by a signal
  std::string output;  // everything it wrote to standard output
};

CommandOutput run_command(const std::string& shell_command);

// run_command(), throwing std::runtime_error (the command and its status) unless it exits 0.
std::string run_command_or_throw(const std::string& shell_command);

}  // namespace coopnav::test
