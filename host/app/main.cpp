// coopnav — the host executable. `coopnav <command> [args]`; `coopnav --help`.
#include <cstdio>
#include <exception>
#include <string_view>

#include "command.hpp"
#include "coopnav/common/yaml_reader.hpp"
#include "coopnav/version.hpp"

namespace {

std::FILE* g_usage_out = stdout;  // where print_usage's command list goes

void print_usage(std::FILE* out) {
  g_usage_out = out;
  std::fprintf(out,
               "usage: coopnav <command> [options]\n"
               "       coopnav <command> --help\n\n"
               "commands:\n");
  coopnav::app::for_each_command([](const coopnav::app::Command& c) {
    std::fprintf(g_usage_out, "  %-16.*s %.*s\n", static_cast<int>(c.name.size()), c.name.data(),
                 static_cast<int>(c.summary.size()), c.summary.data());
  });
  std::fprintf(out,
               "\n  coopnav --version   the version and the git commit it was built from\n\n"
               "Exit status of every command: 0 done; 1 it ran and the result is a failure (a mission\n"
               "aborted, a calibration its images or points cannot give); 2 it could not start (bad\n"
               "usage, an unreadable or invalid file, a device or server that cannot be opened).\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return coopnav::app::kExitCannotStart;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  if (name == "--version" || name == "version") {
    std::printf("coopnav %s (git %s)\n", coopnav::kVersion, coopnav::kGitCommit);
    return 0;
  }
  const coopnav::app::Command* command = coopnav::app::find_command(name);
  if (command == nullptr) {
    std::fprintf(stderr, "coopnav: unknown command '%s' (see 'coopnav --help')\n", argv[1]);
    return coopnav::app::kExitCannotStart;
  }
  try {
    return command->main(argc - 1, argv + 1);
  } catch (const coopnav::app::UsageError& e) {
    std::fprintf(stderr, "coopnav %s: error: %s\n", argv[1], e.what());
    return coopnav::app::kExitCannotStart;
  } catch (const coopnav::ConfigError& e) {
    std::fprintf(stderr, "coopnav %s: error: %s\n", argv[1], e.what());
    return coopnav::app::kExitCannotStart;
  } catch (const std::exception& e) {
    // The command ran and could not give its result; the message says why.
    std::fprintf(stderr, "coopnav %s: error: %s\n", argv[1], e.what());
    return coopnav::app::kExitFailed;
  }
}
