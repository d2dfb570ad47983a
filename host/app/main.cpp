// coopnav — the host executable. `coopnav <command> [args]`; `coopnav --help`.
#include <cstdio>
#include <exception>
#include <string_view>

#include "command.hpp"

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
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  const coopnav::app::Command* command = coopnav::app::find_command(name);
  if (command == nullptr) {
    std::fprintf(stderr, "coopnav: unknown command '%s' (see 'coopnav --help')\n", argv[1]);
    return 2;
  }
  try {
    return command->main(argc - 1, argv + 1);
  } catch (const std::exception& e) {
    // Start-up configuration errors are exceptions with a message a person can act on.
    std::fprintf(stderr, "coopnav %s: error: %s\n", argv[1], e.what());
    return 1;
  }
}
