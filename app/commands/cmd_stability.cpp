// adlayer stability: the hard-case matrix of issue 7. The SPH (make_solver("sph")) over
// alpha0 x eps' (ion_c_prime) x ionisation coefficient C (ion_c) x N, to t~: per run the
// outcome (finished / stopped: message / refused up front: message / not run to the end
// (cost)), steps, wall time, conservation drift (neutral mass; carried + escaped flux; the
// flux integral sum m B / rho_i) and bared ions. Writes a docs/stability.md-style table.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands/bench_common.hpp"
#include "app/commands/commands.hpp"
#include "solver/core/params.hpp"

namespace {
using namespace adl;
using namespace adl::app::bench;

// Bounds a finished run must keep (docs/sph.md: neutral mass and carried flux are exact).
constexpr double kMassBound = 1e-12;
constexpr double kCarriedFluxBound = 1e-12;

double relative_change(double a, double b) {
  return a != 0 ? std::fabs(b - a) / std::fabs(a) : std::fabs(b - a);
}

int run_stability(const std::vector<std::string>& args, const std::string& command_line) {
  bool quick = false;
  std::vector<double> alpha0 = {0.1, 1, 10}, eps_factor = {0, 1, 100}, c_factor = {0.01, 0.1, 1};
  std::vector<long> ns;
  std::string markdown, t_spec;
  double max_wall = -1;
  Params base;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return app::option_value(args, i); };
    if (a == "--quick") quick = true;
    else if (a == "--markdown") markdown = value();
    else if (a == "--N") ns = parse_counts(a, value());
    else if (a == "--alpha0") alpha0 = parse_reals(a, value(), 0);
    else if (a == "--eps") eps_factor = parse_reals(a, value(), 0);
    else if (a == "--C") c_factor = parse_reals(a, value(), 0);
    else if (a == "--t") t_spec = value();
    else if (a == "--max-wall") max_wall = parse_real(a, value(), 0);
    else if (a == "--set") {
      try {
        base.assign(value());
      } catch (const ParamError& e) {  // a usage error: exit 2 like the run commands
        throw app::UsageError(std::string("--set: ") + e.what());
      }
    } else throw app::UsageError("unknown option '" + a + "'");
  }
  if (ns.empty()) ns = quick ? std::vector<long>{250} : std::vector<long>{250, 16000};
  if (t_spec.empty()) t_spec = quick ? "0.2" : "1";
  if (max_wall < 0) max_wall = quick ? 30 : 120;
  const double t = app::parse_time(t_spec, base.tilde_units(), "--t");
  if (!(t > 0)) throw app::UsageError("--t: give a time > 0");
  // "paper" values: those of the parameters (the table's defaults unless --set changes them)
  const double eps_paper = base.real("ion_c_prime"), c_paper = base.real("ion_c");

  std::string text;
  char line[1024];
  text += "Reproduce:\n\n    " + command_line + "\n\n";
  std::snprintf(line, sizeof line,
                "SPH (sph_timestep = %s, sph_placement = %s), to t~ = %g (t~ in the units of each "
                "run: C changes the time unit); eps' = factor x %g, C = factor x %g (SI, the paper's "
                "values). Wall: construction (relaxation included) + advance_to, one thread; "
                "--max-wall %g s per run. Drift: relative change from t~ = 0 of the neutral mass "
                "(bound %g), of the carried + escaped flux (bound %g) and of the flux integral "
                "sum m B / rho_i (reported, no bound: the SPH estimate of int B dz, which changes as "
                "flux leaves). Bared: ions bared now / bared events.\n\n",
                base.choice("sph_timestep").c_str(), base.choice("sph_placement").c_str(), t,
                eps_paper, c_paper, max_wall, kMassBound, kCarriedFluxBound);
  text += line;
  text += "| run | alpha0 | eps' | C | N | outcome | steps | wall | mass drift | carried flux "
          "drift | flux integral change | bared |\n";
  text += "|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
  int run = 0, finished = 0, stopped = 0, refused = 0, cost = 0, out_of_bounds = 0;
  for (long n : ns)
    for (double a0 : alpha0)
      for (double fe : eps_factor)
        for (double fc : c_factor) {
          ++run;
          Params p = base;
          std::string outcome;
          TimedRun r;
          bool built = true;
          try {
            p.set("sph_particles", double(n));
            p.set("alpha0", a0);
            p.set("ion_c_prime", fe * eps_paper);
            p.set("ion_c", fc * c_paper);
          } catch (const std::exception& e) {
            built = false;
            outcome = std::string("refused up front: ") + e.what();
            ++refused;
          }
          if (built) {
            r = timed_run("sph", p, t, {max_wall, 0});
            switch (r.outcome) {
              case Outcome::Finished: outcome = "finished"; ++finished; break;
              case Outcome::StepBudget: outcome = "finished"; ++finished; break;
              case Outcome::WallBudget: outcome = r.message; ++cost; break;
              case Outcome::Refused: outcome = "refused up front: " + r.message; ++refused; break;
              case Outcome::Stopped:
                std::snprintf(line, sizeof line, "stopped at t~ = %.3g: ", r.t_reached);
                outcome = line + r.message;
                ++stopped;
                break;
            }
          }
          const Diagnostics& d0 = r.first;
          const Diagnostics& d1 = r.last;
          const bool have = built && !d1.values.empty();
          const double mass = have ? relative_change(d0.get("neutral_mass"), d1.get("neutral_mass")) : NAN;
          const double carried =
              have ? relative_change(d0.get("flux_carried") + d0.get("flux_escaped"),
                                     d1.get("flux_carried") + d1.get("flux_escaped"))
                   : NAN;
          const double integral = have ? (d1.get("flux") - d0.get("flux")) / d0.get("flux") : NAN;
          if (r.finished() && built && !(mass <= kMassBound && carried <= kCarriedFluxBound)) {
            outcome += " (conservation outside the bounds)";
            ++out_of_bounds;
          }
          std::string bared = have ? format_count(d1.get("bared")) + " / " +
                                         format_count(d1.get("bared_events"))
                                   : "-";
          std::snprintf(line, sizeof line, "| %d | %g | %g | %g | %ld | %s | %s | %s | %s | %s | %s | %s |\n",
                        run, a0, fe, fc, n, table_cell(outcome, 400).c_str(),
                        built ? format_count(double(r.steps)).c_str() : "-",
                        built ? format_seconds(r.wall()).c_str() : "-", format_g(mass, 2).c_str(),
                        format_g(carried, 2).c_str(), format_g(integral, 3).c_str(), bared.c_str());
          text += line;
          std::printf("stability: run %d: alpha0 = %g, eps' x %g, C x %g, N = %ld: %s (%ld steps, %s)\n",
                      run, a0, fe, fc, n, outcome.c_str(), r.steps, format_seconds(r.wall()).c_str());
          std::fflush(stdout);
        }
  std::snprintf(line, sizeof line,
                "\n%d runs: %d finished, %d stopped with a message, %d refused up front, %d not run "
                "to the end (cost); %d finished outside the conservation bounds.\n",
                run, finished, stopped, refused, cost, out_of_bounds);
  text += line;
  std::printf("\n%s", text.c_str());
  if (!markdown.empty()) {
    write_text(markdown, text);
    std::printf("stability: wrote %s\n", markdown.c_str());
  }
  if (run > 0 && refused == run) {  // nothing was run: a failed command, not a table
    std::fprintf(stderr, "adlayer stability: every run (%d of %d) was refused up front; nothing "
                         "was run (see the outcomes above)\n", refused, run);
    return 1;
  }
  return 0;
}
}  // namespace

ADL_COMMAND("stability",
            "[--quick] [--N 250,16000] [--alpha0 0.1,1,10] [--eps 0,1,100] [--C 0.01,0.1,1] [--t T] "
            "[--max-wall S] [--set NAME=VALUE]... [--markdown FILE]",
            "the hard-case matrix of issue 7 (eps' and C as factors of the paper's values): "
            "outcome, steps, wall, conservation drift and bared ions per run", run_stability);
