// adlayer stability: the hard-case matrix of issue 7. The SPH (make_solver("sph")) over
// alpha0 x eps' (ion_c_prime) x ionisation coefficient C (ion_c) x N, to t~: per run the
// outcome (finished / stopped: message / refused up front: message / not run to the end
// (cost)), steps, wall time, conservation drift (neutral mass; carried + escaped flux; the
// flux integral sum m B / rho_i) and bared ions. Writes a docs/stability.md-style table.
#include <cmath>
#include <cstdio>
#include <memory>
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

struct StabilityArgs {
  bool quick = false;
  std::string alpha0 = "0.1,1,10", eps = "0,1,100", c = "0.01,0.1,1", n, t, markdown;
  double max_wall = -1;
  std::vector<std::string> sets;
};

int run_stability(const StabilityArgs& args, const std::string& command_line) {
  const bool quick = args.quick;
  const std::vector<double> alpha0 = app::split_numbers(args.alpha0),
                            eps_factor = app::split_numbers(args.eps),
                            c_factor = app::split_numbers(args.c);
  std::vector<long> ns;
  for (double n : app::split_numbers(args.n)) ns.push_back(long(n));
  std::string markdown = args.markdown, t_spec = args.t;
  double max_wall = args.max_wall;
  Params base;
  app::apply_sets(args.sets, base);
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
  const int total = int(ns.size() * alpha0.size() * eps_factor.size() * c_factor.size());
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
          // the table so far, rewritten after every run (a long matrix stopped midway keeps it)
          if (!markdown.empty())
            write_text(markdown, text + "\n(partial: " + std::to_string(run) + " of " +
                                     std::to_string(total) + " runs)\n");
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
app::Runner define_stability(CLI::App& app) {
  auto a = std::make_shared<StabilityArgs>();
  app.add_flag("--quick", a->quick, "the small matrix: N = 250, t~ = 0.2, 30 s per run");
  app.add_option("--N", a->n, "SPH particle numbers (default 250,16000; --quick 250)")
      ->type_name("N1,N2,...")->check(app::number_list(1, true));
  app.add_option("--alpha0", a->alpha0, "alpha0 values (field strength, eq. 2)")
      ->type_name("A1,A2,...")->check(app::number_list(0))->capture_default_str();
  app.add_option("--eps", a->eps, "eps' (ion_c_prime) as factors of the paper's value")
      ->type_name("F1,F2,...")->check(app::number_list(0))->capture_default_str();
  app.add_option("--C", a->c, "the ionisation coefficient C (ion_c) as factors of the paper's "
                 "value")->type_name("F1,F2,...")->check(app::number_list(0))->capture_default_str();
  app.add_option("--t", a->t, "end time in t~ or years with 'yr' (default 1; --quick 0.2)");
  app.add_option("--max-wall", a->max_wall, "wall-time budget per run in seconds (default 120; "
                 "--quick 30)")->type_name("S")->check(app::number_in(0, 1e9));
  app::add_set_option(app, a->sets);
  app.add_option("--markdown", a->markdown, "write the table as Markdown")->type_name("FILE");
  return [a](const std::string& command_line) { return run_stability(*a, command_line); };
}
}  // namespace

ADL_COMMAND("stability",
            "[--quick] [--N 250,16000] [--alpha0 0.1,1,10] [--eps 0,1,100] [--C 0.01,0.1,1] [--t T] "
            "[--max-wall S] [--set NAME=VALUE]... [--markdown FILE]",
            "the hard-case matrix of issue 7 (eps' and C as factors of the paper's values): "
            "outcome, steps, wall, conservation drift and bared ions per run", "  adlayer stability --quick\n"
            "  adlayer stability --N 1000 --alpha0 1,4 --eps 1 --C 0.1,1 --markdown out/stab.md\n",
            define_stability);
