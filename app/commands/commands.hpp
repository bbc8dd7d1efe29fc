#pragma once
// adlayer's sub-commands. Each lives in its own app/cmd_*.cpp and registers
// itself with a static ADL_COMMAND(...) so main() can list and dispatch them.
#include <string>
#include <vector>

namespace adl::app {

struct Command {
  std::string name;
  std::string usage;    // one line: arguments
  std::string summary;  // one line: what it does
  int (*run)(const std::vector<std::string>& args, const std::string& command_line);
};

std::vector<Command>& command_registry();

struct CommandRegistration {
  explicit CommandRegistration(Command c) { command_registry().push_back(std::move(c)); }
};

}  // namespace adl::app

#define ADL_COMMAND_CAT2(a, b) a##b
#define ADL_COMMAND_CAT(a, b) ADL_COMMAND_CAT2(a, b)
#define ADL_COMMAND(...)                                                            \
  static const ::adl::app::CommandRegistration ADL_COMMAND_CAT(adl_command_, __LINE__) { \
    ::adl::app::Command { __VA_ARGS__ }                                             \
  }
