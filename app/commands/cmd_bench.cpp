// adlayer bench: wall time against error (issue 7). For the SPH, every time-step method
// (the values of sph_timestep, and "nodrift": the default implicit mode with the drift off) and every N,
// the median wall time of --repeats runs to t~, the steps, the time per particle-step and the
// L1_rel error of B(z) over |z| <= 3 z_inf against the dynamic grid (grid_edge=truncated, its
// default resolution). For grid and fd the same over their resolution, against their finest run.
// Writes a markdown table (--markdown), bench.csv (--out) and the figure (--figure, log-log).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands/bench_common.hpp"
#include "app/commands/bench_report.hpp"
#include "app/commands/commands.hpp"
#include "app/session/run.hpp"
#include "solver/core/params.hpp"

namespace {
using namespace adl;
using namespace adl::app::bench;

std::vector<std::string> sph_methods() {
  std::vector<std::string> m = find_param("sph_timestep")->choices;
  m.push_back("nodrift");
  return m;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string outcome_text(const TimedRun& r) {
  switch (r.outcome) {
    case Outcome::Finished: return "finished";
    case Outcome::StepBudget: return "finished";
    case Outcome::WallBudget: return r.message;
    case Outcome::Refused: return "refused: " + r.message;
    case Outcome::Stopped: return "stopped: " + r.message;
  }
  return "?";
}

struct Options {
  std::vector<std::string> solvers = {"sph"};
  std::vector<long> n;
  std::vector<std::string> methods = {"implicit", "rkl2", "diffusion"};
  double t = 1.0;
  int repeats = 3;
  long paper_steps = 2000;
  double max_wall = 300.0;
  Params params;
  std::string out_dir, markdown, figure;
  int width = 1280, height = 720;
};

// The options as given; resolve() turns them into Options after parsing.
struct Specs {
  std::string solver = "sph", t = "1";
  std::vector<std::string> sets;
  std::string n;
  std::string size;
};

Options resolve(const Specs& s, Options o) {
  o.solvers = s.solver == "all" ? std::vector<std::string>{"sph", "grid", "fd"}
                                : std::vector<std::string>{s.solver};
  app::apply_sets(s.sets, o.params);
  for (double n : app::split_numbers(s.n)) o.n.push_back(long(n));
  if (!s.size.empty()) app::parse_size(s.size, o.width, o.height);
  o.t = app::parse_time(s.t, o.params.tilde_units(), "--t");
  if (!(o.t > 0)) throw app::UsageError("--t: give a time > 0");
  if (!o.out_dir.empty()) app::prepare_out_dir(o.out_dir);
  return o;
}

void add_options(CLI::App& app, Specs& s, Options& o) {
  app.add_option("--solver", s.solver, "which solver to time")
      ->check(app::one_of({"sph", "grid", "fd", "all"}))->capture_default_str();
  app.add_option("--N", s.n, "resolutions: SPH particles, grid or fd points (default per "
                 "solver)")->type_name("N1,N2,...")->check(app::number_list(1, true));
  app.add_option("--methods", o.methods, "SPH time-step methods; allowed: " + join(sph_methods()))
      ->type_name("M1,M2,...")->delimiter(',')->allow_extra_args(false)
      ->check(app::one_of(sph_methods()))->capture_default_str();
  app.add_option("--t", s.t, "end time in t~ (or years with a 'yr' suffix)")->capture_default_str();
  app.add_option("--repeats", o.repeats, "runs per case (the median wall time is reported)")
      ->check(app::whole_in(1, 1000))->capture_default_str();
  app.add_option("--paper-steps", o.paper_steps, "step budget of the paper method's runs")
      ->check(app::whole_in(1, 1000000000))->capture_default_str();
  app.add_option("--max-wall", o.max_wall, "wall-time budget per run in seconds")
      ->check(app::number_in(0, 1e9))->capture_default_str();
  app::add_set_option(app, s.sets);
  app.add_option("--out", o.out_dir, "write bench.csv into DIR")->type_name("DIR");
  app.add_option("--markdown", o.markdown, "write the table as Markdown")->type_name("FILE");
  app.add_option("--figure", o.figure, "write the log-log figure of wall time against error")
      ->type_name("FILE.png");
  app.add_option("--size", s.size, "the figure's size in pixels, WxH (default 1280x720)")
      ->type_name("WxH");
}

bool user_set(const Params& p, const std::string& name) {
  for (const auto& [k, v] : p.changed())
    if (k == name) return true;
  return false;
}

// Predicted wall of a run at n from the earlier rows of the same method (finished ones).
double predicted_wall(const std::vector<Row>& rows, const std::string& solver,
                      const std::string& method, long n) {
  std::vector<const Row*> done;
  for (const auto& r : rows)
    if (r.solver == solver && r.method == method && std::isfinite(r.wall) && !r.extrapolated &&
        r.outcome == "finished")
      done.push_back(&r);
  if (done.empty()) return NAN;
  const Row& a = *done.back();
  double p = 2.0;  // steps ~ N, cost ~ N: N^2 unless measured
  if (done.size() >= 2) {
    const Row& b = *done[done.size() - 2];
    if (a.n != b.n && a.wall > 0 && b.wall > 0)
      p = std::clamp(std::log(a.wall / b.wall) / std::log(double(a.n) / double(b.n)), 1.0, 4.0);
  }
  return a.wall * std::pow(double(n) / double(a.n), p);
}

// --- timed runs ----------------------------------------------------------------------

// Up to --repeats runs of one configuration, while they finish; with stop_for_cost, fewer
// when the remaining repeats would take longer than --max-wall.
struct Repeats {
  std::vector<double> walls, advances, setups;
  TimedRun last;
  int runs = 0;
};

Repeats repeat_runs(const std::string& solver, const Params& p, const Options& o, bool stop_for_cost) {
  Repeats r;
  for (int k = 0; k < o.repeats; ++k) {
    r.last = timed_run(solver, p, o.t, {o.max_wall, 0});
    if (!r.last.finished()) break;
    r.setups.push_back(r.last.construct_s);
    r.walls.push_back(r.last.wall());
    r.advances.push_back(r.last.advance_s);
    r.runs = k + 1;
    if (stop_for_cost && r.last.wall() * (o.repeats - 1 - k) > o.max_wall && o.max_wall > 0) break;
  }
  return r;
}

// Steps, wall (median), setup, time per step and N, outcome of the repeats into the row.
void record(Row& row, const Repeats& r) {
  row.runs = r.runs;
  row.steps = r.last.steps;
  if (r.last.finished()) {
    row.wall = median(r.walls);
    row.setup = median(r.setups);
    row.per_step = median(r.advances) / (double(std::max(1L, r.last.steps)) * double(row.n));
    row.outcome = "finished";
  } else {
    row.wall = r.last.wall();
    row.outcome = outcome_text(r.last);
  }
}

// --- the SPH table: every method and N against the grid reference ---------------------

Params sph_params(const Params& base, const std::string& method, long n) {
  Params p = base;
  p.set("sph_particles", double(n));
  if (method == "nodrift") {  // the default mode (implicit) without the drift
    p.set("sph_timestep", "implicit");
    p.set("sph_drift", "false");
  } else {
    p.set("sph_timestep", method);
  }
  return p;
}

// The paper mode is too slow to run to the end: --paper-steps steps, extrapolated from the
// step count predicted at the last step (steps so far + remaining time / last step).
void measure_paper_mode(Row& row, Params p, const Options& o, const TimedRun& ref, double z_max) {
  p.set("sph_max_steps", 1e9);
  std::vector<double> construct, per_step;
  TimedRun last;
  for (int k = 0; k < o.repeats; ++k) {
    last = timed_run("sph", p, o.t, {o.max_wall, o.paper_steps});
    if (last.outcome != Outcome::StepBudget && last.outcome != Outcome::Finished) break;
    construct.push_back(last.construct_s);
    per_step.push_back(last.advance_s / double(std::max(1L, last.steps)));
    row.runs = k + 1;
  }
  if (last.outcome != Outcome::StepBudget && last.outcome != Outcome::Finished) {
    row.outcome = outcome_text(last);
    return;
  }
  const double dt = last.last.dt;
  const double predicted = last.outcome == Outcome::Finished
                               ? double(last.steps)
                               : double(last.steps) + (dt > 0 ? (o.t - last.t_reached) / dt : NAN);
  row.steps = long(std::llround(predicted));
  row.per_step = median(per_step) / double(row.n);
  row.wall = median(construct) + median(per_step) * predicted;
  row.setup = median(construct);
  row.extrapolated = last.outcome == Outcome::StepBudget;
  row.outcome = "finished";
  if (row.extrapolated) {
    char line[512];
    std::snprintf(line, sizeof line,
                  "extrapolated from %ld steps to t~ = %.3g (median of %d), last dt~ = "
                  "%.3g (%s); error not measured", last.steps, last.t_reached, row.runs,
                  dt, last.last.limiter.c_str());
    row.note = line;
  } else if (ref.finished() && !last.profile.z.empty()) {
    row.error = b_error(last.profile, ref.profile, z_max);
  }
}

// The other modes run to the end, unless the earlier rows predict more than --max-wall.
void measure_sph_mode(Row& row, const Params& p, const Options& o, const std::vector<Row>& rows,
                      const TimedRun& ref, double z_max) {
  const double guess = predicted_wall(rows, row.solver, row.method, row.n);
  if (o.max_wall > 0 && std::isfinite(guess) && guess > o.max_wall) {
    char line[512];
    std::snprintf(line, sizeof line, "not run (cost): predicted %s > --max-wall %g s",
                  format_seconds(guess).c_str(), o.max_wall);
    row.outcome = line;
    return;
  }
  const Repeats r = repeat_runs("sph", p, o, true);
  record(row, r);
  row.stages = r.last.last.get("rkl2_stages") - r.last.first.get("rkl2_stages");
  if (!r.last.finished()) return;
  if (ref.finished()) row.error = b_error(r.last.profile, ref.profile, z_max);
  if (row.runs < o.repeats)
    row.note = std::to_string(row.runs) + " of " + std::to_string(o.repeats) + " repeats (cost)";
}

std::string sph_reference_text(const TimedRun& ref, const Params& ref_params, const Options& o,
                               double z_max) {
  if (!ref.finished())
    return "The grid reference did not finish (" + outcome_text(ref) + "): no errors in this table.";
  char line[512];
  std::snprintf(line, sizeof line,
                "Error: L1_rel of B(z) of the cloud ions over |z~| <= %g (3 z_inf) at t~ = %g "
                "against the dynamic grid (grid_edge=truncated, grid_points = %ld, grid_dt_max = "
                "%g; %s). Wall: median of the runs, construction (relaxation included) + "
                "advance_to, steady_clock, one thread; time per particle-step = advance / "
                "(steps N).", z_max, o.t, ref_params.integer("grid_points"),
                ref_params.real("grid_dt_max"), format_seconds(ref.wall()).c_str());
  return line;
}

// Adds the SPH rows to `rows`; returns their markdown table.
std::string bench_sph(const Options& o, double z_max, const std::string& command_line,
                      std::vector<Row>& rows) {
  const std::vector<long> ns = o.n.empty() ? std::vector<long>{250, 500, 1000, 2000} : o.n;
  // The converged reference, once: dynamic grid, truncated edge (the SPH's setup).
  Params ref_params = o.params;
  ref_params.set("grid_edge", "truncated");
  std::printf("bench: reference: grid, grid_edge=truncated, grid_points = %ld, to t~ = %g ...\n",
              ref_params.integer("grid_points"), o.t);
  std::fflush(stdout);
  const TimedRun ref = timed_run("grid", ref_params, o.t, {});
  const std::string ref_text = sph_reference_text(ref, ref_params, o, z_max);
  std::printf("bench: reference %s in %s\n", outcome_text(ref).c_str(),
              format_seconds(ref.wall()).c_str());
  const size_t first_row = rows.size();
  for (const std::string& method : o.methods) {
    for (long n : ns) {
      const Params p = sph_params(o.params, method, n);
      Row row;
      row.solver = "sph";
      row.method = method;
      row.n = n;
      if (method == "paper") measure_paper_mode(row, p, o, ref, z_max);
      else measure_sph_mode(row, p, o, rows, ref, z_max);
      rows.push_back(row);
      std::printf("bench: sph %-9s N = %-6ld steps = %-9ld wall = %-14s L1(B) = %-9s %s\n",
                  method.c_str(), n, row.steps,
                  (format_seconds(row.wall) + (row.extrapolated ? " (extr.)" : "")).c_str(),
                  format_g(row.error).c_str(), row.outcome.c_str());
      std::fflush(stdout);
    }
  }
  std::string text = table_header("Two-fluid SPH to t~ = " + format_g(o.t, 4), ref_text, command_line);
  for (size_t k = first_row; k < rows.size(); ++k) text += table_row(rows[k]);
  return text + "\n";
}

// --- grid and fd: their resolution against their finest run ---------------------------

// The resolution of a grid or fd run (points; the largest step scaled with the spacing
// unless --set gives it).
struct Resolution {
  std::string points, dt_name;  // parameter names
  long n0;                      // points of the parameters
  double dt0;                   // their largest step
  bool fixed_dt;                // given by --set
};

Params resolution_params(const Options& o, const Resolution& res, long n) {
  Params p = o.params;
  try {
    p.set(res.points, double(n));
    if (!res.fixed_dt) {
      const auto* spec = find_param(res.dt_name);
      p.set(res.dt_name, std::clamp(res.dt0 * double(res.n0) / double(n), spec->min, spec->max));
    }
  } catch (const std::exception& e) {
    throw app::UsageError(std::string("--N: ") + e.what());
  }
  return p;
}

// The finest finished run is the reference of the others; returns its index, -1 if none.
long mark_reference(std::vector<Row>& rows, const std::vector<Profile>& profiles, double z_max) {
  long best = -1;
  for (size_t k = 0; k < rows.size(); ++k)
    if (!profiles[k].z.empty() && (best < 0 || rows[k].n > rows[size_t(best)].n)) best = long(k);
  for (size_t k = 0; k < rows.size(); ++k) {
    if (best < 0 || profiles[k].z.empty()) continue;
    if (long(k) == best) rows[k].is_reference = true;
    else rows[k].error = b_error(profiles[k], profiles[size_t(best)], z_max);
  }
  return best;
}

std::string resolution_reference_text(const std::vector<Row>& rows, long best,
                                      const Resolution& res, const Options& o, double z_max) {
  if (best < 0) return "No run finished: no errors in this table.";
  char line[512];
  std::snprintf(line, sizeof line,
                "Error: L1_rel of B(z) over |z~| <= %g (3 z_inf) at t~ = %g against the "
                "finest run of this table (N = %ld). N = %s; %s. Wall: median of the runs, "
                "construction + advance_to; time per point-step = advance / (steps N).",
                z_max, o.t, rows[size_t(best)].n, res.points.c_str(),
                res.fixed_dt ? (res.dt_name + " as set").c_str()
                             : (res.dt_name + " = " + format_g(res.dt0) + " x " +
                                std::to_string(res.n0) + " / N").c_str());
  return line;
}

// Adds the rows of grid or fd to `rows`; returns their markdown table.
std::string bench_resolution(const std::string& solver, const Options& o, double z_max,
                             const std::string& command_line, std::vector<Row>& rows) {
  const Resolution res{solver + "_points", solver + "_dt_max", o.params.integer(solver + "_points"),
                       o.params.real(solver + "_dt_max"), user_set(o.params, solver + "_dt_max")};
  const std::vector<long> ns = o.n.empty() ? std::vector<long>{250, 500, 1000, 2000, 4000} : o.n;
  std::vector<Row> solver_rows;
  std::vector<Profile> profiles;
  for (long n : ns) {
    const Params p = resolution_params(o, res, n);
    Row row;
    row.solver = solver;
    row.method = solver;
    row.n = n;
    const Repeats r = repeat_runs(solver, p, o, false);
    record(row, r);
    char line[512];
    std::snprintf(line, sizeof line, "dt_max = %.3g", p.real(res.dt_name));
    row.note = line;
    solver_rows.push_back(row);
    profiles.push_back(r.last.finished() ? r.last.profile : Profile());
    std::printf("bench: %-4s N = %-6ld steps = %-7ld wall = %-10s %s\n", solver.c_str(), n,
                row.steps, format_seconds(row.wall).c_str(), row.outcome.c_str());
    std::fflush(stdout);
  }
  const long best = mark_reference(solver_rows, profiles, z_max);
  const std::string ref_text = resolution_reference_text(solver_rows, best, res, o, z_max);
  std::string text = table_header(solver == "grid" ? "Dynamic grid to t~ = " + format_g(o.t, 4)
                                                   : "Quasi-static finite differences to t~ = " +
                                                         format_g(o.t, 4),
                                  ref_text, command_line);
  for (const Row& r : solver_rows) text += table_row(r);
  rows.insert(rows.end(), solver_rows.begin(), solver_rows.end());
  return text + "\n";
}

int run_bench(const Options& o, const std::string& command_line) {
  const double z_max = 3.0 * z_inf_tilde(o.params);
  std::vector<Row> rows;
  std::string text;
  for (const std::string& solver : o.solvers)
    text += solver == "sph" ? bench_sph(o, z_max, command_line, rows)
                            : bench_resolution(solver, o, z_max, command_line, rows);
  std::printf("\n%s", text.c_str());
  if (!o.markdown.empty()) {
    write_text(o.markdown, text);
    std::printf("bench: wrote %s\n", o.markdown.c_str());
  }
  if (!o.out_dir.empty()) {
    write_csv(o.out_dir + "/bench.csv", rows);
    std::printf("bench: wrote %s/bench.csv\n", o.out_dir.c_str());
  }
  if (!o.figure.empty()) write_figure({o.figure, o.width, o.height, o.t, o.repeats, z_max}, rows);
  return 0;
}

app::Runner define_bench(CLI::App& app) {
  auto s = std::make_shared<Specs>();
  auto o = std::make_shared<Options>();
  add_options(app, *s, *o);
  return [s, o](const std::string& command_line) { return run_bench(resolve(*s, *o), command_line); };
}
}  // namespace

ADL_COMMAND("bench",
            "[--solver sph|grid|fd|all] [--N 250,500,...] [--methods implicit,rkl2,diffusion,paper,nodrift,courant] "
            "[--t T] [--repeats R] [--paper-steps K] [--max-wall S] [--set NAME=VALUE]... "
            "[--out DIR] [--markdown FILE] [--figure FILE.png] [--size WxH]",
            "wall time against the error of B(z) per method and resolution (issue 7): markdown "
            "table, bench.csv and a log-log figure",
            "  adlayer bench --solver sph --N 250,1000 --methods implicit,rkl2 --t 0.5\n"
            "  adlayer bench --solver all --out out/bench --markdown out/bench/bench.md "
            "--figure out/bench/speed.png\n",
            define_bench);
