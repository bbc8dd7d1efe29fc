#include "app/commands/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "app/commands/bench_common.hpp"
#include "render/frame.hpp"
#include "render/output.hpp"

namespace adl::app::bench {

namespace {
constexpr double kPaperWall = 36000.0;  // the paper's run: 10 h on a 3.6 GHz Pentium IV
constexpr double kTargetError = 0.01;   // issue 7: L1 error of B at most 1 %

// The error of each (solver, N) of the diffusion mode: the error shown for the paper mode,
// which is extrapolated and not measured.
using ErrorsByRun = std::map<std::pair<std::string, long>, double>;

// The plotted rows by solver/method, and the data's range (widened to the 1 % target and
// the paper's 10 h).
struct FigureRows {
  std::map<std::string, std::vector<const Row*>> lines;
  double xlo = kPaperWall, xhi = kPaperWall, ylo = kTargetError, yhi = kTargetError;
};

FigureRows figure_rows(const std::vector<Row>& rows, const ErrorsByRun& diffusion_error) {
  FigureRows f;
  for (const Row& r : rows) {
    if (!(r.wall > 0)) continue;
    double err = r.error;
    if (r.extrapolated) {  // the paper mode: its error taken from the diffusion run at the same N
      const auto it = diffusion_error.find({r.solver, r.n});
      if (it == diffusion_error.end()) continue;
      err = it->second;
    }
    if (!(err > 0) || !std::isfinite(err)) continue;
    f.xlo = std::min(f.xlo, r.wall), f.xhi = std::max(f.xhi, r.wall);
    f.ylo = std::min(f.ylo, err), f.yhi = std::max(f.yhi, err);
    f.lines[r.solver + "/" + r.method].push_back(&r);
  }
  return f;
}

// The line of one solver/method through its rows, labelled with its range of N.
render::Series method_line(const std::vector<const Row*>& members, ErrorsByRun& diffusion_error,
                           size_t colour) {
  const Row& r0 = *members.front();
  render::Series s;
  s.color = render::palette::cycle(colour);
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
  return s;
}

// The 1 % target (horizontal) and the paper's wall time (vertical), across the axes.
void add_target_lines(render::Panel& panel) {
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
}

}  // namespace

std::string table_header(const std::string& title, const std::string& reference,
                         const std::string& command_line) {
  std::string text = "### " + title + "\n\nReproduce:\n\n    " + command_line + "\n\n";
  text += reference + "\n\n";
  text += "| method | N | steps | wall (median) | of which setup | time per particle-step | L1 error "
          "of B | outcome |\n";
  text += "|---|---:|---:|---:|---:|---:|---:|---|\n";
  return text;
}

std::string table_row(const Row& r) {
  std::string steps = format_count(double(r.steps));
  if (r.stages > 0) steps += " (" + format_count(r.stages) + " RKL2 stages)";
  if (r.extrapolated) steps += " predicted";
  std::string wall = format_seconds(r.wall);
  if (r.extrapolated) wall += " extrapolated";
  else if (r.runs > 0) wall += " (" + std::to_string(r.runs) + (r.runs == 1 ? " run)" : " runs)");
  std::string err = r.is_reference ? "reference" : format_g(r.error);
  std::string outcome = r.outcome;
  if (!r.note.empty()) outcome += "; " + r.note;
  return "| " + r.method + " | " + std::to_string(r.n) + " | " + steps + " | " + wall + " | " +
         format_seconds(r.setup) + " | " + format_seconds(r.per_step) + " | " + err + " | " +
         table_cell(outcome) + " |\n";
}

void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::string csv = "solver,method,N,runs,steps,rkl2_stages,wall_s,extrapolated,setup_s,time_per_particle_step_s,L1_rel_B,outcome\n";
  for (const Row& r : rows) {
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%ld,%d,%ld,%.0f,%.6g,%d,%.6g,%.6g,%.6g,", r.solver.c_str(),
                  r.method.c_str(), r.n, r.runs, r.steps, r.stages, r.wall, int(r.extrapolated), r.setup,
                  r.per_step, r.is_reference ? 0.0 : r.error);
    std::string outcome = r.outcome;
    for (char& c : outcome)
      if (c == '"') c = '\'';
    csv += line + ("\"" + outcome + "\"\n");
  }
  write_text(path, csv);
}

void write_figure(const FigureOptions& o, const std::vector<Row>& rows) {
  render::Panel panel;
  panel.title = "error of B(z) against wall time, to t̃ = " + format_g(o.t, 4);
  panel.x.title = "wall time (s)";
  panel.y.title = "L1 error of B (relative)";
  panel.x.log = panel.y.log = true;
  panel.legend = render::Corner::BottomLeft;
  panel.notes_corner = render::Corner::TopRight;
  ErrorsByRun diffusion_error;
  for (const Row& r : rows)
    if (r.method == "diffusion" && std::isfinite(r.error)) diffusion_error[{r.solver, r.n}] = r.error;
  const FigureRows f = figure_rows(rows, diffusion_error);
  // ranges: decades around the data, the 1 % target and the paper's 10 h
  panel.x.min = std::pow(10.0, std::floor(std::log10(f.xlo * 0.7)));
  panel.x.max = std::pow(10.0, std::ceil(std::log10(f.xhi * 1.5)));
  panel.y.min = std::pow(10.0, std::floor(std::log10(f.ylo * 0.7)));
  panel.y.max = std::pow(10.0, std::ceil(std::log10(f.yhi * 1.5)));
  size_t colour = 0;
  for (const auto& [key, members] : f.lines) {
    render::Series s = method_line(members, diffusion_error, colour++);
    render::Series points = s;
    points.label.clear();
    points.style = render::SeriesStyle::Points;
    points.width = 4.0f;
    s.style = members.front()->method == "paper" ? render::SeriesStyle::Dashed : render::SeriesStyle::Line;
    panel.series.push_back(s);
    panel.series.push_back(points);
  }
  add_target_lines(panel);
  panel.notes.push_back("one thread; median of " + std::to_string(o.repeats) +
                        (o.repeats == 1 ? " run" : " runs") + " (fewer where a run is costly)");
  panel.notes.push_back("|z̃| ≤ " + format_g(o.z_max) + " (3 z_{inf})");
  render::FrameData frame;
  frame.panels = {panel};
  render::Renderer renderer(o.width, o.height);
  const std::filesystem::path fig(o.path);
  if (fig.has_parent_path()) std::filesystem::create_directories(fig.parent_path());
  render::write_png(o.path, renderer.render(frame, render::Layout::PaperFig3));
  std::printf("bench: wrote %s (%dx%d)\n", o.path.c_str(), o.width, o.height);
}

}  // namespace adl::app::bench
