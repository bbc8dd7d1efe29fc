// adlayer: ambipolar diffusion in a self-gravitating molecular layer.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"

namespace adl::app {
std::vector<Command>& command_registry() {
  static std::vector<Command> registry;
  return registry;
}
}  // namespace adl::app

static void print_help() {
  std::printf("adlayer %s: ambipolar diffusion in a self-gravitating molecular layer\n\n",
              ADL_VERSION);
  std::printf("usage: adlayer COMMAND [options]\n\ncommands:\n");
  for (const auto& c : adl::app::command_registry())
    std::printf("  %-8s %s\n           %s\n", c.name.c_str(), c.usage.c_str(), c.summary.c_str());
}

int main(int argc, char** argv) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_help();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : adl::app::command_registry()) {
    if (c.name != name) continue;
    if (!args.empty() && (args[0] == "--help" || args[0] == "-h")) {
      std::printf("usage: adlayer %s %s\n  %s\n", name.c_str(), c.usage.c_str(), c.summary.c_str());
      std::printf("  parameters for --set: 'adlayer params'; docs: README.md, docs/\n");
      return 0;
    }
    try {
      return c.run(args, command_line);
    } catch (const adl::app::UsageError& e) {
      std::fprintf(stderr, "adlayer %s: %s\nusage: adlayer %s %s\n", name.c_str(), e.what(),
                   name.c_str(), c.usage.c_str());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "adlayer %s: error: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "adlayer: unknown command '%s'; run 'adlayer --help' for the list\n",
               name.c_str());
  return 2;
}
