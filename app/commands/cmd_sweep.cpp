// adlayer sweep: a run command over the grid of parameter sets (app/sweep/, docs/cli.md):
// locally with --jobs N child processes, or written as a Slurm job array (--emit slurm) or a
// GNU parallel task list (--emit parallel) for a cluster's scheduler.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/sweep/sweep_plan.hpp"
#include "app/sweep/sweep_run.hpp"

namespace {
using namespace adl;
using namespace adl::app;

struct SweepArgs {
  std::vector<std::string> sets, command;
  int jobs = 1;
  std::string out_dir, emit = "none", column, slurm_time = "01:00:00";
};

std::string self_path() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("sweep: cannot find the adlayer binary (/proc/self/exe)");
  return exe.string();
}

// The figure's column: --column, else the central field of the command's summary.
std::string figure_column(const SweepArgs& a) {
  if (!a.column.empty()) return a.column;
  return a.command[0] == "sph" ? "B_c_tilde" : "B_c";
}

int run_sweep(const SweepArgs& a) {
  std::vector<sweep::Axis> axes;
  for (const auto& s : a.sets) axes.push_back(sweep::parse_axis(s));
  prepare_out_dir(a.out_dir);
  const sweep::Plan plan = sweep::make_plan(axes, a.command, a.out_dir, self_path());
  if (a.emit == "slurm") {
    const std::string script = sweep::emit_slurm(plan, a.slurm_time);
    std::printf("sweep: wrote %s (%zu array tasks) and %s/sweep_cases.txt; submit with: sbatch %s\n",
                script.c_str(), plan.cases.size(), plan.out_dir.c_str(), script.c_str());
    return 0;
  }
  if (a.emit == "parallel") {
    const std::string tasks = sweep::emit_parallel(plan);
    std::printf("sweep: wrote %s (%zu tasks); run with: parallel --jobs N < %s\n", tasks.c_str(),
                plan.cases.size(), tasks.c_str());
    return 0;
  }
  std::printf("sweep: %zu cases, %d at a time, in %s\n", plan.cases.size(), a.jobs, plan.out_dir.c_str());
  const std::vector<sweep::Outcome> outcomes = sweep::run_local(plan, a.jobs);
  const std::string summary = sweep::write_summary(plan, outcomes);
  const std::string figure = sweep::write_figure(plan, outcomes, figure_column(a));
  size_t failed = 0;
  for (const auto& o : outcomes) failed += o.exit_status != 0;
  std::printf("sweep: wrote %s%s%s; %zu of %zu cases failed\n", summary.c_str(),
              figure.empty() ? "" : " and ", figure.c_str(), failed, outcomes.size());
  return failed ? 1 : 0;
}

Runner define_sweep(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  app.add_option("--set", a->sets, "a swept parameter and its values, repeatable; the cases are "
                 "every combination")->type_name("NAME=V1,V2,...")->allow_extra_args(false);
  app.add_option("--jobs", a->jobs, "cases run at once (local child processes)")
      ->check(whole_in(1, 1024))->capture_default_str();
  app.add_option("--out", a->out_dir, "the sweep's folder: one folder per case, "
                 "sweep_summary.csv, sweep.png (or the emitted files)")->type_name("DIR")->required();
  app.add_option("--emit", a->emit, "none: run here; slurm: write a Slurm job-array script; "
                 "parallel: write a GNU parallel task list")
      ->check(app::one_of({"none", "slurm", "parallel"}))->capture_default_str();
  app.add_option("--column", a->column, "the summary column of the figure (default B_c, sph: "
                 "B_c_tilde)")->type_name("NAME");
  app.add_option("--slurm-time", a->slurm_time, "#SBATCH --time of each array task")
      ->type_name("HH:MM:SS")->capture_default_str();
  app.add_option("command", a->command, "after '--': the command and its options (not --out)")
      ->type_name("-- COMMAND [OPTIONS]");
  return [a](const std::string&) { return run_sweep(*a); };
}
}  // namespace

ADL_COMMAND("sweep", "--set NAME=V1,V2,... [--set ...] --out DIR [--jobs N] [--emit slurm|parallel] "
            "-- COMMAND [OPTIONS]",
            "a run command over every combination of parameter values: locally, or as a Slurm "
            "job array or a GNU parallel task list",
            "  adlayer sweep --set alpha0=0.25,1,4 --set ion_c_prime=0,4e-44 --jobs 2 --out out/sw "
            "-- fd --times 1,5\n"
            "  adlayer sweep --set alpha0=0.25,1,4 --out out/sw --emit slurm -- sph --times 1\n",
            define_sweep);
