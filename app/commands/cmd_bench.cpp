// adlayer bench: wall time against error (issue 7). For the SPH, every time-step method
// (the values of sph_timestep, and "nodrift": the default implicit mode with the drift off) and every N,
// the median wall time of --repeats runs to t~, the steps, the time per particle-step and the
// L1_rel error of B(z) over |z| <= 3 z_inf against the dynamic grid (grid_edge=truncated, its
// default resolution). For grid and fd the same over their resolution, against their finest run.
// Writes a markdown table (--markdown), bench.csv (--out) and the figure (--figure, log-log).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/commands/bench_common.hpp"
#include "app/commands/commands.hpp"
#include "app/session/run.hpp"
#include "solver/params.hpp"

#include "render/frame.hpp"
#include "render/output.hpp"

namespace {
using namespace adl;
using namespace adl::app::bench;

constexpr double kPaperWall = 36000.0;  // the paper's run: 10 h on a 3.6 GHz Pentium IV
constexpr double kTargetError = 0.01;   // issue 7: L1 error of B at most 1 %

struct Row {
  std::string solver, method;
  long n = 0;
  int runs = 0;
  long steps = 0;           // measured (or predicted, when extrapolated)
  double stages = 0;        // RKL2 drift stages (sph rkl2)
  double wall = NAN;        // median, construction + advance (or extrapolated)
  double setup = NAN;       // median construction (the SPH's relaxation included)
  double per_step = NAN;    // advance / (steps N)
  double error = NAN;
  bool extrapolated = false, is_reference = false;
  std::string outcome;
  std::string note;
};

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

Options parse(const std::vector<std::string>& args) {
  Options o;
  std::string t_spec = "1", n_spec;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&] { return app::option_value(args, i); };
    if (a == "--solver") {
      const std::string s = value();
      if (s == "all") o.solvers = {"sph", "grid", "fd"};
      else if (s == "sph" || s == "grid" || s == "fd") o.solvers = {s};
      else throw app::UsageError("--solver: '" + s + "' is not one of sph, grid, fd, all");
    } else if (a == "--N") {
      n_spec = value();
    } else if (a == "--methods") {
      o.methods = split_list(a, value());
      const auto allowed = sph_methods();
      for (const auto& m : o.methods)
        if (std::find(allowed.begin(), allowed.end(), m) == allowed.end())
          throw app::UsageError("--methods: '" + m + "' is not a method; allowed: " + join(allowed));
    } else if (a == "--t") {
      t_spec = value();
    } else if (a == "--repeats") {
      const double r = parse_real(a, value(), 1);
      if (r != std::floor(r) || r > 1000) throw app::UsageError("--repeats: give a whole number 1..1000");
      o.repeats = int(r);
    } else if (a == "--paper-steps") {
      o.paper_steps = parse_counts(a, value()).front();
    } else if (a == "--max-wall") {
      o.max_wall = parse_real(a, value(), 0);
    } else if (a == "--set") {
      o.params.assign(value());
    } else if (a == "--out") {
      o.out_dir = value();
    } else if (a == "--markdown") {
      o.markdown = value();
    } else if (a == "--figure") {
      o.figure = value();
    } else if (a == "--size") {
      app::parse_size(value(), o.width, o.height);
    } else {
      throw app::UsageError("unknown option '" + a + "'");
    }
  }
  if (!n_spec.empty()) o.n = parse_counts("--N", n_spec);
  o.t = app::parse_time(t_spec, o.params.tilde_units());
  if (!(o.t > 0)) throw app::UsageError("--t: give a time > 0");
  if (!o.out_dir.empty()) app::prepare_out_dir(o.out_dir);
  return o;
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

int run_bench(const std::vector<std::string>& args, const std::string& command_line) {
  const Options o = parse(args);
  const double z_max = 3.0 * z_inf_tilde(o.params);
  std::vector<Row> rows;
  std::string text;
  char line[512];

  auto table_header = [&](const std::string& title, const std::string& reference) {
    text += "### " + title + "\n\nReproduce:\n\n    " + command_line + "\n\n";
    text += reference + "\n\n";
    text += "| method | N | steps | wall (median) | of which setup | time per particle-step | L1 error "
            "of B | outcome |\n";
    text += "|---|---:|---:|---:|---:|---:|---:|---|\n";
  };
  auto table_row = [&](const Row& r) {
    std::string steps = format_count(double(r.steps));
    if (r.stages > 0) steps += " (" + format_count(r.stages) + " RKL2 stages)";
    if (r.extrapolated) steps += " predicted";
    std::string wall = format_seconds(r.wall);
    if (r.extrapolated) wall += " extrapolated";
    else if (r.runs > 0) wall += " (" + std::to_string(r.runs) + (r.runs == 1 ? " run)" : " runs)");
    std::string err = r.is_reference ? "reference" : format_g(r.error);
    std::string outcome = r.outcome;
    if (!r.note.empty()) outcome += "; " + r.note;
    text += "| " + r.method + " | " + std::to_string(r.n) + " | " + steps + " | " + wall + " | " +
            format_seconds(r.setup) + " | " + format_seconds(r.per_step) + " | " + err + " | " + table_cell(outcome) + " |\n";
  };

  for (const std::string& solver : o.solvers) {
    if (solver == "sph") {
      const std::vector<long> ns = o.n.empty() ? std::vector<long>{250, 500, 1000, 2000} : o.n;
      // The converged reference, once: dynamic grid, truncated edge (the SPH's setup).
      Params ref_params = o.params;
      ref_params.set("grid_edge", "truncated");
      std::printf("bench: reference: grid, grid_edge=truncated, grid_points = %ld, to t~ = %g ...\n",
                  ref_params.integer("grid_points"), o.t);
      std::fflush(stdout);
      const TimedRun ref = timed_run("grid", ref_params, o.t, {});
      std::string ref_text;
      if (ref.finished()) {
        std::snprintf(line, sizeof line,
                      "Error: L1_rel of B(z) of the cloud ions over |z~| <= %g (3 z_inf) at t~ = %g "
                      "against the dynamic grid (grid_edge=truncated, grid_points = %ld, grid_dt_max = "
                      "%g; %s). Wall: median of the runs, construction (relaxation included) + "
                      "advance_to, steady_clock, one thread; time per particle-step = advance / "
                      "(steps N).", z_max, o.t, ref_params.integer("grid_points"),
                      ref_params.real("grid_dt_max"), format_seconds(ref.wall()).c_str());
        ref_text = line;
      } else {
        ref_text = "The grid reference did not finish (" + outcome_text(ref) +
                   "): no errors in this table.";
      }
      std::printf("bench: reference %s in %s\n", outcome_text(ref).c_str(),
                  format_seconds(ref.wall()).c_str());
      const size_t first_row = rows.size();
      for (const std::string& method : o.methods) {
        for (long n : ns) {
          Params p = o.params;
          p.set("sph_particles", double(n));
          const bool paper = method == "paper";
          if (method == "nodrift") {  // the default mode (implicit) without the drift
            p.set("sph_timestep", "implicit");
            p.set("sph_drift", "false");
          } else {
            p.set("sph_timestep", method);
          }
          Row row;
          row.solver = solver;
          row.method = method;
          row.n = n;
          if (paper) {
            // Too slow to run to the end: --paper-steps steps, extrapolated from the step
            // count predicted at the last step (steps so far + remaining time / last step).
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
            if (last.outcome == Outcome::StepBudget || last.outcome == Outcome::Finished) {
              const double dt = last.last.dt;
              const double predicted =
                  last.outcome == Outcome::Finished
                      ? double(last.steps)
                      : double(last.steps) + (dt > 0 ? (o.t - last.t_reached) / dt : NAN);
              row.steps = long(std::llround(predicted));
              row.per_step = median(per_step) / double(n);
              row.wall = median(construct) + median(per_step) * predicted;
              row.setup = median(construct);
              row.extrapolated = last.outcome == Outcome::StepBudget;
              row.outcome = "finished";
              if (row.extrapolated) {
                std::snprintf(line, sizeof line,
                              "extrapolated from %ld steps to t~ = %.3g (median of %d), last dt~ = "
                              "%.3g (%s); error not measured", last.steps, last.t_reached, row.runs,
                              dt, last.last.limiter.c_str());
                row.note = line;
              } else if (ref.finished() && !last.profile.z.empty()) {
                row.error = b_error(last.profile, ref.profile, z_max);
              }
            } else {
              row.outcome = outcome_text(last);
            }
          } else {
            const double guess = predicted_wall(rows, solver, method, n);
            if (o.max_wall > 0 && std::isfinite(guess) && guess > o.max_wall) {
              std::snprintf(line, sizeof line, "not run (cost): predicted %s > --max-wall %g s",
                            format_seconds(guess).c_str(), o.max_wall);
              row.outcome = line;
            } else {
              std::vector<double> walls, advances, setups;
              TimedRun last;
              for (int k = 0; k < o.repeats; ++k) {
                last = timed_run("sph", p, o.t, {o.max_wall, 0});
                if (!last.finished()) break;
                setups.push_back(last.construct_s);
                walls.push_back(last.wall());
                advances.push_back(last.advance_s);
                row.runs = k + 1;
                if (last.wall() * (o.repeats - 1 - k) > o.max_wall && o.max_wall > 0) break;
              }
              row.steps = last.steps;
              row.stages = last.last.get("rkl2_stages") - last.first.get("rkl2_stages");
              if (last.finished()) {
                row.wall = median(walls);
                row.setup = median(setups);
                row.per_step = median(advances) / (double(std::max(1L, last.steps)) * double(n));
                row.outcome = "finished";
                if (ref.finished()) row.error = b_error(last.profile, ref.profile, z_max);
                if (row.runs < o.repeats)
                  row.note = std::to_string(row.runs) + " of " + std::to_string(o.repeats) +
                             " repeats (cost)";
              } else {
                row.wall = last.wall();
                row.outcome = outcome_text(last);
              }
            }
          }
          rows.push_back(row);
          std::printf("bench: sph %-9s N = %-6ld steps = %-9ld wall = %-14s L1(B) = %-9s %s\n",
                      method.c_str(), n, row.steps,
                      (format_seconds(row.wall) + (row.extrapolated ? " (extr.)" : "")).c_str(),
                      format_g(row.error).c_str(), row.outcome.c_str());
          std::fflush(stdout);
        }
      }
      table_header("Two-fluid SPH to t~ = " + format_g(o.t, 4), ref_text);
      for (size_t k = first_row; k < rows.size(); ++k) table_row(rows[k]);
      text += "\n";
    } else {
      // grid and fd: their resolution (points; the largest step scaled with the spacing
      // unless --set gives it), the error against the finest run of the sweep.
      const std::string points = solver + "_points", dt_name = solver + "_dt_max";
      const long n0 = o.params.integer(points);
      const double dt0 = o.params.real(dt_name);
      const bool fixed_dt = user_set(o.params, dt_name);
      const std::vector<long> ns =
          o.n.empty() ? std::vector<long>{250, 500, 1000, 2000, 4000} : o.n;
      std::vector<long> sorted = ns;
      std::sort(sorted.begin(), sorted.end());
      std::vector<Row> solver_rows;
      std::vector<Profile> profiles;
      for (long n : ns) {
        Params p = o.params;
        Row row;
        row.solver = solver;
        row.method = solver;
        row.n = n;
        try {
          p.set(points, double(n));
          if (!fixed_dt) {
            const auto* spec = find_param(dt_name);
            p.set(dt_name, std::clamp(dt0 * double(n0) / double(n), spec->min, spec->max));
          }
        } catch (const std::exception& e) {
          throw app::UsageError(std::string("--N: ") + e.what());
        }
        std::vector<double> walls, advances, setups;
        TimedRun last;
        for (int k = 0; k < o.repeats; ++k) {
          last = timed_run(solver, p, o.t, {o.max_wall, 0});
          if (!last.finished()) break;
          setups.push_back(last.construct_s);
          walls.push_back(last.wall());
          advances.push_back(last.advance_s);
          row.runs = k + 1;
        }
        row.steps = last.steps;
        if (last.finished()) {
          row.wall = median(walls);
          row.setup = median(setups);
          row.per_step = median(advances) / (double(std::max(1L, last.steps)) * double(n));
          row.outcome = "finished";
        } else {
          row.wall = last.wall();
          row.outcome = outcome_text(last);
        }
        std::snprintf(line, sizeof line, "dt_max = %.3g", p.real(dt_name));
        row.note = line;
        solver_rows.push_back(row);
        profiles.push_back(last.finished() ? last.profile : Profile());
        std::printf("bench: %-4s N = %-6ld steps = %-7ld wall = %-10s %s\n", solver.c_str(), n,
                    row.steps, format_seconds(row.wall).c_str(), row.outcome.c_str());
        std::fflush(stdout);
      }
      // reference: the finest finished run
      long best = -1;
      for (size_t k = 0; k < solver_rows.size(); ++k)
        if (!profiles[k].z.empty() && (best < 0 || solver_rows[k].n > solver_rows[size_t(best)].n))
          best = long(k);
      for (size_t k = 0; k < solver_rows.size(); ++k) {
        if (best < 0 || profiles[k].z.empty()) continue;
        if (long(k) == best) solver_rows[k].is_reference = true;
        else solver_rows[k].error = b_error(profiles[k], profiles[size_t(best)], z_max);
      }
      std::string ref_text;
      if (best >= 0) {
        std::snprintf(line, sizeof line,
                      "Error: L1_rel of B(z) over |z~| <= %g (3 z_inf) at t~ = %g against the "
                      "finest run of this table (N = %ld). N = %s; %s. Wall: median of the runs, "
                      "construction + advance_to; time per point-step = advance / (steps N).",
                      z_max, o.t, solver_rows[size_t(best)].n, points.c_str(),
                      fixed_dt ? (dt_name + " as set").c_str()
                               : (dt_name + " = " + format_g(dt0) + " x " + std::to_string(n0) +
                                  " / N").c_str());
        ref_text = line;
      } else {
        ref_text = "No run finished: no errors in this table.";
      }
      table_header(solver == "grid" ? "Dynamic grid to t~ = " + format_g(o.t, 4)
                                    : "Quasi-static finite differences to t~ = " + format_g(o.t, 4),
                   ref_text);
      for (const Row& r : solver_rows) table_row(r);
      text += "\n";
      rows.insert(rows.end(), solver_rows.begin(), solver_rows.end());
    }
  }

  std::printf("\n%s", text.c_str());
  if (!o.markdown.empty()) {
    write_text(o.markdown, text);
    std::printf("bench: wrote %s\n", o.markdown.c_str());
  }
  if (!o.out_dir.empty()) {
    std::string csv = "solver,method,N,runs,steps,rkl2_stages,wall_s,extrapolated,setup_s,time_per_particle_step_s,L1_rel_B,outcome\n";
    for (const Row& r : rows) {
      std::snprintf(line, sizeof line, "%s,%s,%ld,%d,%ld,%.0f,%.6g,%d,%.6g,%.6g,%.6g,", r.solver.c_str(),
                    r.method.c_str(), r.n, r.runs, r.steps, r.stages, r.wall, int(r.extrapolated), r.setup,
                    r.per_step, r.is_reference ? 0.0 : r.error);
      std::string outcome = r.outcome;
      for (char& c : outcome)
        if (c == '"') c = '\'';
      csv += line + ("\"" + outcome + "\"\n");
    }
    write_text(o.out_dir + "/bench.csv", csv);
    std::printf("bench: wrote %s/bench.csv\n", o.out_dir.c_str());
  }

  if (!o.figure.empty()) {
    render::Panel panel;
    panel.title = "error of B(z) against wall time, to t̃ = " + format_g(o.t, 4);
    panel.x.title = "wall time (s)";
    panel.y.title = "L1 error of B (relative)";
    panel.x.log = panel.y.log = true;
    panel.legend = render::Corner::BottomLeft;
    panel.notes_corner = render::Corner::TopRight;
    // ranges: decades around the data, the 1 % target and the paper's 10 h
    double xlo = kPaperWall, xhi = kPaperWall, ylo = kTargetError, yhi = kTargetError;
    std::map<std::string, std::vector<const Row*>> lines;
    std::map<std::pair<std::string, long>, double> diffusion_error;
    for (const Row& r : rows)
      if (r.method == "diffusion" && std::isfinite(r.error)) diffusion_error[{r.solver, r.n}] = r.error;
    for (const Row& r : rows) {
      if (!(r.wall > 0)) continue;
      double err = r.error;
      if (r.extrapolated) {  // the paper mode: its error taken from the diffusion run at the same N
        const auto it = diffusion_error.find({r.solver, r.n});
        if (it == diffusion_error.end()) continue;
        err = it->second;
      }
      if (!(err > 0) || !std::isfinite(err)) continue;
      xlo = std::min(xlo, r.wall), xhi = std::max(xhi, r.wall);
      ylo = std::min(ylo, err), yhi = std::max(yhi, err);
      lines[r.solver + "/" + r.method].push_back(&r);
    }
    panel.x.min = std::pow(10.0, std::floor(std::log10(xlo * 0.7)));
    panel.x.max = std::pow(10.0, std::ceil(std::log10(xhi * 1.5)));
    panel.y.min = std::pow(10.0, std::floor(std::log10(ylo * 0.7)));
    panel.y.max = std::pow(10.0, std::ceil(std::log10(yhi * 1.5)));
    size_t colour = 0;
    for (const auto& [key, members] : lines) {
      const Row& r0 = *members.front();
      render::Series s;
      s.color = render::palette::cycle(colour++);
      if (r0.solver == "sph") s.label = "SPH " + r0.method;
      else s.label = r0.solver + " (vs its finest run)";
      if (r0.method == "paper") s.label += " (extrapolated; error of diffusion at same N)";
      long nlo = members.front()->n, nhi = nlo;
      for (const Row* r : members) {
        double err = r->error;
        if (r->extrapolated) err = diffusion_error[{r->solver, r->n}];
        s.x.push_back(r->wall);
        s.y.push_back(err);
        nlo = std::min(nlo, r->n), nhi = std::max(nhi, r->n);
      }
      s.label += nlo == nhi ? ", N = " + std::to_string(nlo)
                            : ", N = " + std::to_string(nlo) + ".." + std::to_string(nhi);
      render::Series points = s;
      points.label.clear();
      points.style = render::SeriesStyle::Points;
      points.width = 4.0f;
      s.style = r0.method == "paper" ? render::SeriesStyle::Dashed : render::SeriesStyle::Line;
      panel.series.push_back(s);
      panel.series.push_back(points);
    }
    render::Series target;
    target.label = "1 % target";
    target.style = render::SeriesStyle::Dashed;
    target.color = render::palette::grey;
    target.width = 1.5f;
    target.x = {panel.x.min, panel.x.max};
    target.y = {kTargetError, kTargetError};
    render::Series paper = target;
    paper.label = "paper: N = 1000, t̃ = 1 in 10 h (36 000 s, Pentium IV)";
    paper.color = render::palette::black;
    paper.x = {kPaperWall, kPaperWall};
    paper.y = {panel.y.min, panel.y.max};
    panel.series.push_back(target);
    panel.series.push_back(paper);
    panel.notes.push_back("one thread; median of " + std::to_string(o.repeats) +
                          (o.repeats == 1 ? " run" : " runs") + " (fewer where a run is costly)");
    panel.notes.push_back("|z̃| ≤ " + format_g(z_max) + " (3 z_{inf})");
    render::FrameData frame;
    frame.panels = {panel};
    render::Renderer renderer(o.width, o.height);
    const std::filesystem::path fig(o.figure);
    if (fig.has_parent_path()) std::filesystem::create_directories(fig.parent_path());
    render::write_png(o.figure, renderer.render(frame, render::Layout::PaperFig3));
    std::printf("bench: wrote %s (%dx%d)\n", o.figure.c_str(), o.width, o.height);
  }
  return 0;
}
}  // namespace

ADL_COMMAND("bench",
            "[--solver sph|grid|fd|all] [--N 250,500,...] [--methods implicit,rkl2,diffusion,paper,nodrift,courant] "
            "[--t T] [--repeats R] [--paper-steps K] [--max-wall S] [--set NAME=VALUE]... "
            "[--out DIR] [--markdown FILE] [--figure FILE.png] [--size WxH]",
            "wall time against the error of B(z) per method and resolution (issue 7): markdown "
            "table, bench.csv and a log-log figure", run_bench);
