// One command's parse (CLI11) and run, with adlayer's exit statuses: 0 done, 1 a failed run or
// output (any exception), 2 a usage error (a CLI11 parse error or app::UsageError).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"

namespace adl::app {
namespace {

// "usage: adlayer NAME SYNOPSIS" as the first line of the help.
class Formatter : public CLI::Formatter {
 public:
  explicit Formatter(std::string usage) : usage_(std::move(usage)) {}
  std::string make_usage(const CLI::App*, std::string) const override { return usage_ + "\n"; }

 private:
  std::string usage_;
};

std::string usage_line(const Command& c) { return "usage: adlayer " + c.name + " " + c.usage; }

// Arguments CLI11 did not take: options no command knows, or a stray word.
void refuse_extras(const CLI::App& app) {
  std::vector<std::string> rest = app.remaining();
  rest.erase(std::remove(rest.begin(), rest.end(), "--"), rest.end());  // CLI11 keeps the mark
  if (rest.empty()) return;
  if (rest[0].size() > 1 && rest[0][0] == '-') throw UsageError("unknown option '" + rest[0] + "'");
  throw UsageError("unexpected argument '" + rest[0] + "'");
}

int usage_error(const Command& c, const std::string& message) {
  std::fprintf(stderr, "adlayer %s: %s\n%s\n(adlayer %s --help lists the options)\n",
               c.name.c_str(), message.c_str(), usage_line(c).c_str(), c.name.c_str());
  return 2;
}
}  // namespace

void configure_app(const Command& c, CLI::App& app) {
  app.formatter(std::make_shared<Formatter>(usage_line(c)));
  app.footer(c.examples.empty() ? "" : "Examples:\n" + c.examples);
  app.allow_extras();
  app.get_formatter()->column_width(34);
}

Runner parse_command(const Command& c, CLI::App& app, const std::vector<std::string>& args) {
  const Runner run = c.define(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them reversed
  app.parse(reversed);
  refuse_extras(app);
  return run;
}

int dispatch(const Command& c, const std::vector<std::string>& args, const std::string& command_line) {
  CLI::App app(c.summary, "adlayer " + c.name);
  configure_app(c, app);
  try {
    const Runner run = parse_command(c, app, args);
    return run(command_line);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    return usage_error(c, e.what());
  } catch (const UsageError& e) {
    return usage_error(c, e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "adlayer %s: error: %s\n", c.name.c_str(), e.what());
    return 1;
  }
}

}  // namespace adl::app
