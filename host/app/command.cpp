#include "command.hpp"

#include <array>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

namespace coopnav::app {
namespace {

constexpr std::size_t kMaxCommands = 32;

struct Registry {
  std::array<Command, kMaxCommands> commands{};
  std::size_t count = 0;
};

Registry& registry() noexcept {
  static Registry r;
  return r;
}

}  // namespace

CommandRegistration::CommandRegistration(const Command& command) noexcept {
  Registry& r = registry();
  if (r.count == kMaxCommands) {
    std::fprintf(stderr, "coopnav: too many subcommands (kMaxCommands = %zu)\n", kMaxCommands);
    std::abort();
  }
  std::size_t i = r.count++;
  // Insertion sort by name keeps --help ordered.
  while (i > 0 && r.commands[i - 1].name > command.name) {
    r.commands[i] = r.commands[i - 1];
    --i;
  }
  r.commands[i] = command;
}

const Command* find_command(std::string_view name) noexcept {
  const Registry& r = registry();
  for (std::size_t i = 0; i < r.count; ++i) {
    if (r.commands[i].name == name) return &r.commands[i];
  }
  return nullptr;
}

void for_each_command(void (*visit)(const Command&)) noexcept {
  const Registry& r = registry();
  for (std::size_t i = 0; i < r.count; ++i) visit(r.commands[i]);
}

}  // namespace coopnav::app
