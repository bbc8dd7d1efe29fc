// adlayer: ambipolar diffusion in a self-gravitating molecular layer.
// `adlayer`, `adlayer help` and `adlayer --help` list the commands; `adlayer --version`;
// `adlayer COMMAND [options]` parses the command's options with CLI11 (app/commands/).
#include <cstdio>
#include <string>
#include <vector>

#include "app/commands/commands.hpp"

namespace adl::app {
std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}
}  // namespace adl::app

namespace {
using adl::app::Command;

void print_commands() {
  std::printf("adlayer %s: ambipolar diffusion in a self-gravitating molecular layer\n\n",
              ADL_VERSION);
  std::printf("usage: adlayer COMMAND [options]   (adlayer COMMAND --help: its options)\n"
              "       adlayer --version\n\ncommands:\n");
  for (const auto& c : adl::app::command_registry())
    std::printf("  %-13s %s\n", c.name.c_str(), c.summary.c_str());
  std::printf("\nexit status: 0 done, 1 a failed run or output, 2 a usage error (docs/cli.md)\n");
}

const Command* find_command(const std::string& name) {
  for (const auto& c : adl::app::command_registry())
    if (c.name == name) return &c;
  return nullptr;
}

int unknown_command(const std::string& name) {
  std::fprintf(stderr, "adlayer: unknown command '%s'; run 'adlayer --help' for the list\n",
               name.c_str());
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  const std::string first = argc > 1 ? argv[1] : "";
  if (argc < 2 || first == "--help" || first == "-h" || (first == "help" && argc == 2)) {
    print_commands();
    return argc < 2 ? 2 : 0;
  }
  if (first == "--version" || first == "-V") {
    std::printf("%s", adl::app::version_text().c_str());
    return 0;
  }
  if (first == "help") {  // adlayer help COMMAND: that command's --help
    const Command* c = find_command(argv[2]);
    return c ? adl::app::dispatch(*c, {"--help"}, command_line) : unknown_command(argv[2]);
  }
  const Command* c = find_command(first);
  if (!c) return unknown_command(first);
  return adl::app::dispatch(*c, std::vector<std::string>(argv + 2, argv + argc), command_line);
}
