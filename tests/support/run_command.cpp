#include "run_command.hpp"

#include <sys/wait.h>

#include <cstdio>
#include <stdexcept>

namespace coopnav::test {

CommandOutput run_command(const std::string& shell_command) {
  CommandOutput out;
  FILE* pipe = popen(shell_command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.output.append(buffer, n);
  const int status = pclose(pipe);
  out.exit_code = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

std::string run_command_or_throw(const std::string& shell_command) {
  CommandOutput r = run_command(shell_command);
  if (r.exit_code != 0) {
    throw std::runtime_error(shell_command + " failed with status " + std::to_string(r.exit_code));
  }
  return std::move(r.output);
}

}  // namespace coopnav::test
