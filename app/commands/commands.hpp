#pragma once
// adlayer's sub-commands. Each lives in its own app/commands/cmd_*.cpp and registers itself
// with a static ADL_COMMAND(...) so main() can list, describe and dispatch them. A command's
// `define` adds its options to a CLI11 app (bound to its own state) and returns the function
// that runs it after parsing.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace adl::app {

using Runner = std::function<int(const std::string& command_line)>;

struct Command {
  std::string name;
  std::string usage;     // one line: the synopsis after "adlayer NAME"
  std::string summary;   // one line: what it does
  std::string examples;  // shown at the end of `adlayer NAME --help`
  Runner (*define)(CLI::App& app);
};

std::vector<Command>& command_registry();

struct CommandRegistration {
  explicit CommandRegistration(Command c) { command_registry().push_back(std::move(c)); }
};

// The help's usage line and footer, extras allowed (refused after parsing), for `c`'s app.
void configure_app(const Command& c, CLI::App& app);
// Adds `c`'s options to `app` (configure_app first), parses args (without the program and
// command names) and refuses what is left over: the runner, not yet run. Throws CLI11's
// parse errors and UsageError (the fuzz target fuzz/fuzz_cli.cpp parses without running).
Runner parse_command(const Command& c, CLI::App& app, const std::vector<std::string>& args);
// Parses args (without the program and command names) for `c` with CLI11 and runs it: the
// exit status (0; 1 a failed run or output; 2 a usage error, with the message on stderr).
int dispatch(const Command& c, const std::vector<std::string>& args, const std::string& command_line);
// A scene by its path, or by its name in scenes/ (of the working folder or the shipped one),
// with or without ".lua" (run, console, view); throws UsageError naming it.
std::string find_scene(const std::string& name);
// `adlayer --version`: version, git commit, build type and the libraries' versions.
std::string version_text();

}  // namespace adl::app

#define ADL_COMMAND_CAT2(a, b) a##b
#define ADL_COMMAND_CAT(a, b) ADL_COMMAND_CAT2(a, b)
#define ADL_COMMAND(...)                                                            \
  static const ::adl::app::CommandRegistration ADL_COMMAND_CAT(adl_command_, __LINE__) { \
    ::adl::app::Command { __VA_ARGS__ }                                             \
  }
