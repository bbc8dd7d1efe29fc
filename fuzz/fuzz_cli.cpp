// libFuzzer target for the command line and the parameter parser (issue 20). Each input is
// split into lines, one argument each; the first names the command (else its first byte picks
// one). Then (1) the command's options are parsed by CLI11 as adlayer does (parse_command:
// its validators and callbacks, the left-over check; the runner is not run, so no solver
// starts); (2) the shared run options (--set, --times, pictures) are parsed and finished as
// the run commands finish them; (3) every line is tried as NAME=VALUE, a decimal, a time, a
// frame size and a number list. Findings (abort): a crash or sanitizer report; a bad argument
// that is not a usage error (CLI11's or UsageError: exit 2); a value accepted that breaks the
// rules: non-decimal syntax (hex, inf, nan, trailing text), a non-finite or out-of-range
// parameter, a negative, non-finite or unsorted time, a frame size outside 16..8192.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "solver/core/params.hpp"

namespace adl::app {
std::vector<Command>& command_registry() {  // as app/main.cpp: the commands register here
  static std::vector<Command> registry;
  return registry;
}
}  // namespace adl::app

namespace {
using namespace adl;

[[noreturn]] void finding(const std::string& what, const std::string& input) {
  std::fprintf(stderr, "fuzz_cli finding: %s (input '%s')\n", what.c_str(), input.c_str());
  std::abort();
}

// The strict decimal grammar: [+-] digits [. digits] [(e|E) [+-] digits], a digit in the
// mantissa. Written apart from parse_decimal so that the two check each other.
bool is_decimal_syntax(const std::string& s) {
  size_t i = 0, mantissa = 0;
  const auto digits = [&] {
    size_t d = 0;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i, ++d;
    return d;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  mantissa += digits();
  if (i < s.size() && s[i] == '.') ++i, mantissa += digits();
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

void check_decimal(const std::string& s) {
  double v = 0;
  if (!parse_decimal(s, v)) return;
  if (!is_decimal_syntax(s)) finding("parse_decimal accepted a non-decimal", s);
  if (!std::isfinite(v)) finding("parse_decimal gave a non-finite value", s);
}

// a parameter's stored value obeys its table entry
void check_param(const Params& p, const std::string& name, const std::string& input) {
  const ParamSpec* spec = find_param(name);
  if (!spec) finding("an unknown parameter was accepted", input);
  const double v = p.real(name);
  if (!std::isfinite(v) || v < spec->min || v > spec->max)
    finding("a parameter outside its range was accepted", input);
  if (spec->kind != ParamKind::Real && v != std::floor(v))
    finding("a fractional integer, boolean or choice was accepted", input);
  if (spec->kind == ParamKind::Choice && v >= double(spec->choices.size()))
    finding("a choice index past the choices was accepted", input);
}

void check_params(const Params& p, const std::string& input) {
  for (const auto& spec : param_table()) check_param(p, spec.name, input);
}

void check_times(const std::vector<double>& t, const std::string& input) {
  for (size_t k = 0; k < t.size(); ++k)
    if (!std::isfinite(t[k]) || t[k] < 0 || (k > 0 && !(t[k] > t[k - 1])))
      finding("a time list that is not finite, >= 0 and ascending was accepted", input);
}

void check_size(int w, int h, const std::string& input) {
  if (w < 16 || h < 16 || w > 8192 || h > 8192) finding("a frame size outside 16..8192", input);
}

// (3) one line through the single parsers
void parse_line(Params& params, const std::string& line) {
  check_decimal(line);
  const size_t eq = line.find('=');
  try {
    params.assign(line);
    check_param(params, line.substr(0, eq), line);
  } catch (const ParamError&) {
  }
  try {
    const double t = app::parse_time(line, params.tilde_units());
    check_times({t}, line);
  } catch (const app::UsageError&) {
  }
  try {
    int w = 0, h = 0;
    app::parse_size(line, w, h);
    check_size(w, h, line);
  } catch (const app::UsageError&) {
  }
  const std::string e = app::number_list(0.0)(std::string(line));
  if (e.empty())
    for (double v : app::split_numbers(line))
      if (!std::isfinite(v) || v < 0) finding("number_list accepted a bad item", line);
}

// (1) a command's options, parsed as adlayer parses them (not run)
void parse_command_line(const app::Command& c, const std::vector<std::string>& args,
                        const std::string& input) {
  CLI::App app(c.summary, "adlayer " + c.name);
  app::configure_app(c, app);
  try {
    app::parse_command(c, app, args);
  } catch (const CLI::CallForHelp&) {
    if (app.help().empty()) finding("an empty --help", input);
  } catch (const CLI::Error&) {       // CLI11's usage errors (and --help-all, --version)
  } catch (const app::UsageError&) {  // adlayer's
  } catch (const std::exception& e) {
    finding(std::string("a bad argument that is not a usage error: ") + e.what(), input);
  }
}

// (2) the run commands' shared options, finished as they finish them
void parse_run_options(const std::vector<std::string>& args, const std::string& input) {
  CLI::App app("fuzz", "adlayer fuzz");
  app.allow_extras();
  app::RunOptions o;
  app::add_run_options(app, o);
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
    app::finish_run_options(o);
  } catch (const CLI::Error&) {
    return;
  } catch (const app::UsageError&) {
    return;
  } catch (const std::exception& e) {
    finding(std::string("a bad run option that is not a usage error: ") + e.what(), input);
  }
  check_params(o.params, input);
  check_times(o.times(), input);
  check_size(o.render.width, o.render.height, input);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return -1;  // command lines, not files
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args;
  size_t start = 0;
  for (size_t k = 0; k <= input.size(); ++k)
    if (k == input.size() || input[k] == '\n') {
      args.push_back(input.substr(start, k - start));
      start = k + 1;
    }
  const auto& commands = app::command_registry();
  if (commands.empty()) finding("no commands registered", input);
  const app::Command* command = &commands[size ? data[0] % commands.size() : 0];
  for (const auto& c : commands)
    if (c.name == args[0]) command = &c;
  const bool named = command->name == args[0];
  const std::vector<std::string> rest(args.begin() + (named ? 1 : 0), args.end());
  parse_command_line(*command, rest, input);
  parse_run_options(rest, input);
  Params params;
  for (const auto& line : args) parse_line(params, line);
  return 0;
}
