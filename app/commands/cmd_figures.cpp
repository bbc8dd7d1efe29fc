// adlayer figures: the paper's figures regenerated from adlayer's own solvers
// (Fig. 1: the initial layer; Fig. 2: finite differences at t~ = 0, 3, 5, 10, 20).
#include <algorithm>
#include <cstdio>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/pictures/paper_figures.hpp"
#include "render/frame.hpp"
#include "render/output.hpp"
#include "solver/fd/fd_solver.hpp"

namespace {
using namespace adl;

int run_figures(const std::vector<std::string>& args, const std::string&) {
  app::RunOptions o = app::parse_run_options(args);
  app::prepare_out_dir(o.out_dir);
  if (o.render.wanted())
    throw app::UsageError("--frames, --png and --movie are for the run commands; figures writes "
                          "fig1.png and fig2.png to --out");
  const bool sized = std::find(args.begin(), args.end(), "--size") != args.end();
  auto write = [&](const render::FrameData& frame, const app::FigureFormat& format,
                   const std::string& name) {
    const int w = sized ? o.render.width : format.width, h = sized ? o.render.height : format.height;
    render::Renderer renderer(w, h);
    const std::string path = o.out_dir + "/" + name;
    render::write_png(path, renderer.render(frame, format.layout));
    std::printf("figures: wrote %s (%dx%d)\n", path.c_str(), w, h);
  };

  write(app::paper_fig1(o.params), app::kFig1Format, "fig1.png");

  std::vector<double> times = o.times();
  if (times.empty()) times = app::paper_fig2_times();
  FdSolver solver(FdConfig::from(o.params));
  std::vector<Profile> profiles;
  for (double t : times) {
    solver.advance_to(t);
    profiles.push_back(solver.profile());
  }
  write(app::paper_fig2(profiles), app::kFig2Format, "fig2.png");
  return 0;
}
}  // namespace

ADL_COMMAND("figures", "--out DIR [--set NAME=VALUE]... [--times T1,...] [--size WxH]",
            "the paper's Fig. 1 and Fig. 2 (a, b) as PNG files, drawn from adlayer's solvers",
            run_figures);
