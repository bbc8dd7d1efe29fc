// adlayer figures: the paper's figures regenerated from adlayer's own solvers
// (Fig. 1: the initial layer; Fig. 2: finite differences at t~ = 0, 3, 5, 10, 20).
#include <algorithm>
#include <cstdio>
#include <memory>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/pictures/paper_figures.hpp"
#include "render/frame.hpp"
#include "render/output.hpp"
#include "solver/fd/fd_solver.hpp"

namespace {
using namespace adl;

int run_figures(app::RunOptions& o, bool sized) {
  app::finish_run_options(o);
  app::prepare_out_dir(o.out_dir);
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

app::Runner define_figures(CLI::App& app) {
  auto o = std::make_shared<app::RunOptions>();
  app::add_run_options(app, *o, app::kParams | app::kTimes | app::kOut);
  CLI::Option* size = app.add_option_function<std::string>("--size", [o](const std::string& s) {
    app::parse_size(s, o->render.width, o->render.height);
  }, "the figures' size in pixels, WxH (default: each figure's own)")->type_name("WxH");
  return [o, size](const std::string&) { return run_figures(*o, size->count() > 0); };
}
}  // namespace

ADL_COMMAND("figures", "--out DIR [--set NAME=VALUE]... [--times T1,...] [--size WxH]",
            "the paper's Fig. 1 and Fig. 2 (a, b) as PNG files, drawn from adlayer's solvers",
            "  adlayer figures --out out/figures\n"
            "  adlayer figures --out out/a4 --set alpha0=4 --times 0,2,5 --size 1600x900\n",
            define_figures);
