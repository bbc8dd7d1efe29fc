// adlayer params: the parameter table (name, unit, default, range, mid-run, doc).
#include <cstdio>
#include <memory>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"

namespace {
int run_params(bool markdown) {
  if (markdown) {
    std::printf("%s", adl::params_markdown().c_str());
    return 0;
  }
  for (const auto& p : adl::param_table())
    std::printf("%-16s %-14s default %-10s %s; mid-run: %s\n    %s\n",
                p.name.c_str(), p.unit.c_str(), adl::format_param_value(p, p.default_value).c_str(),
                adl::describe_allowed(p).c_str(), adl::describe_mid_run(p).c_str(), p.doc.c_str());
  return 0;
}

adl::app::Runner define_params(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  app.add_flag("--markdown", *markdown, "the table as Markdown (docs/parameters.md)");
  return [markdown](const std::string&) { return run_params(*markdown); };
}
}  // namespace

ADL_COMMAND("params", "[--markdown]", "list every parameter with unit, default, range and doc",
            "  adlayer params\n  adlayer params --markdown > docs/parameters.md\n", define_params);
