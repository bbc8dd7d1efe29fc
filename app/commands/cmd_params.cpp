// adlayer params: the parameter table (name, unit, default, range, mid-run, doc).
#include <cstdio>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"

namespace {
int run_params(const std::vector<std::string>& args, const std::string&) {
  if (!args.empty() && args[0] == "--markdown") {
    std::printf("%s", adl::params_markdown().c_str());
    return 0;
  }
  if (!args.empty()) throw adl::app::UsageError("unknown option '" + args[0] + "'");
  for (const auto& p : adl::param_table())
    std::printf("%-16s %-14s default %-10s %s; mid-run: %s\n    %s\n",
                p.name.c_str(), p.unit.c_str(), adl::format_param_value(p, p.default_value).c_str(),
                adl::describe_allowed(p).c_str(), adl::describe_mid_run(p).c_str(), p.doc.c_str());
  return 0;
}
}  // namespace

ADL_COMMAND("params", "[--markdown]", "list every parameter with unit, default, range and doc",
            run_params);
