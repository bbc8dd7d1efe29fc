// adlayer render-bench: frame time of the headless renderer (docs/rendering.md):
// a frame in memory, PNG frames per second, movie frames per second with encoding.
#include <sys/resource.h>

#include <algorithm>
#include <memory>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/pictures/profile_frames.hpp"
#include "render/frame.hpp"
#include "render/output.hpp"
#include "solver/fd/fd_solver.hpp"
#include "solver/physics/layer.hpp"

namespace {
using namespace adl;
using Clock = std::chrono::steady_clock;

// CPU seconds of the whole process (all llvmpipe threads), less sensitive than the
// wall clock to other work on a shared machine.
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A frame like the SPH runs will show: fd profiles in the three panels, 500 ions and
// 500 neutrals at the initial layer's equal-mass positions (some flagged), the HUD.
render::FrameData bench_frame(const Params& params, const Profile& initial, const Profile& now,
                              const Diagnostics& d, size_t particles, double phase) {
  const app::PlotUnits units{false, params.tilde_units()};
  const double alpha0 = params.real("alpha0"), z_inf = layer::z_inf_tilde(alpha0);
  render::FrameData f;
  f.title = "render-bench";
  f.panels = app::profile_panels({{"fd", &now, render::palette::blue},
                                  {"t̃ = 0", &initial, render::palette::grey,
                                   render::SeriesStyle::Dashed, 1.5f}},
                                 units, alpha0);
  f.particles.title = "particles";
  f.particles.x.title = "z̃";
  f.particles.x.min = -6 * z_inf, f.particles.x.max = 6 * z_inf;
  f.particles.shaded = {{-6 * z_inf, -4.5 * z_inf}, {4.5 * z_inf, 6 * z_inf}};
  render::ParticleRow ions{"ions", render::palette::vermillion, {}, {}, {}};
  render::ParticleRow neutrals{"neutrals", render::palette::blue, {}, {}, {}};
  const size_t half = particles / 2;
  for (size_t i = 0; i < half; ++i) {
    const double s = -1 + 2 * (i + 0.5) / half;
    const double z = z_inf * std::atanh(s * std::tanh(4.5 + 0.6)) + 0.02 * std::sin(phase + i);
    neutrals.z.push_back(z);
    ions.z.push_back(z * 1.003);
    const bool boundary = std::fabs(z) > 4.5 * z_inf;
    neutrals.flags.push_back(boundary ? render::kParticleBoundary : 0);
    ions.flags.push_back(boundary ? render::kParticleBoundary : (i % 97 == 0 ? render::kParticleBared : 0));
    ions.trails.push_back(i % 97 == 0 ? std::vector<double>{z - 0.3, z - 0.2, z - 0.1} : std::vector<double>{});
  }
  f.particles.rows = {ions, neutrals};
  f.hud = app::hud_lines(now.t_tilde, d, d, params, params.tilde_units());
  f.log = {"render-bench: 1000 particles, three panels, HUD"};
  return f;
}

int run_render_bench(app::RunOptions& o, long count) {
  app::finish_run_options(o);
  const std::string out = o.out_dir.empty() ? std::filesystem::temp_directory_path().string() +
                                                  "/adlayer_render_bench"
                                            : o.out_dir;
  app::prepare_out_dir(out);
  const render::Layout layout = render::parse_layout(o.render.layout == "profiles" ? "full" : o.render.layout);
  const int w = o.render.width, h = o.render.height;

  FdSolver solver(FdConfig::from(o.params));
  const Profile initial = solver.profile();
  solver.advance_to(1.0);
  const Profile now = solver.profile();
  const Diagnostics d = solver.diagnostics();

  auto t0 = Clock::now();
  render::Renderer renderer(w, h);
  const double setup = seconds_since(t0);
  std::vector<render::FrameData> frames;
  for (int k = 0; k < 8; ++k) frames.push_back(bench_frame(o.params, initial, now, d, 1000, 0.1 * k));
  renderer.render(frames[0], layout);  // first frame: texture upload

  std::vector<double> ms;
  const double cpu0 = cpu_seconds();
  for (long i = 0; i < count; ++i) {
    t0 = Clock::now();
    renderer.render(frames[i % frames.size()], layout);
    ms.push_back(1e3 * seconds_since(t0));
  }
  const double cpu_ms = 1e3 * (cpu_seconds() - cpu0) / count;
  std::sort(ms.begin(), ms.end());
  double mean = 0;
  for (double m : ms) mean += m / ms.size();
  std::printf("render-bench: %dx%d, layout %s, 1000 particles, 3 panels, HUD; context + fonts %.1f ms\n",
              w, h, render::layout_name(layout).c_str(), 1e3 * setup);
  std::printf("  frame in memory: median %.2f ms, mean %.2f ms, min %.2f ms, CPU %.2f ms a frame "
              "(%ld frames)\n", ms[ms.size() / 2], mean, ms.front(), cpu_ms, count);

  const long png_count = std::max(10L, count / 4);
  render::PngSequence seq(out + "/png");
  t0 = Clock::now();
  for (long i = 0; i < png_count; ++i) seq.write(renderer.render(frames[i % frames.size()], layout));
  seq.finish();
  const double png_s = seconds_since(t0);
  std::printf("  PNG sequence: %.1f frames/s (%ld frames, render + write, %u hardware threads)\n",
              png_count / png_s, png_count, std::thread::hardware_concurrency());
  t0 = Clock::now();
  for (long i = 0; i < 10; ++i)
    render::write_png(out + "/single.png", renderer.render(frames[i % frames.size()], layout));
  std::printf("  single PNG (render + write, no overlap): %.1f ms a frame\n", 100 * seconds_since(t0));

  try {
    render::MovieWriter movie(out + "/bench.mp4", w, h, {25});
    t0 = Clock::now();
    for (long i = 0; i < count; ++i) movie.add(renderer.render(frames[i % frames.size()], layout));
    movie.finish();
    const double movie_s = seconds_since(t0);
    std::printf("  movie (ffmpeg libx264): %.1f frames/s (%ld frames, render + encode)\n",
                count / movie_s, count);
  } catch (const render::OutputError& e) {
    std::printf("  movie: skipped: %s\n", e.what());
  }
  std::filesystem::remove_all(out + "/png");
  return 0;
}
app::Runner define_render_bench(CLI::App& app) {
  auto o = std::make_shared<app::RunOptions>();
  auto count = std::make_shared<long>(200);
  app::add_run_options(app, *o, app::kParams | app::kOut | app::kFrame);
  app.add_option("--count", *count, "frames to time in memory (PNG and movie: a quarter each)")
      ->check(app::whole_in(10, 100000))->capture_default_str();
  return [o, count](const std::string&) { return run_render_bench(*o, *count); };
}
}  // namespace

ADL_COMMAND("render-bench", "[--size WxH] [--layout NAME] [--count N] [--out DIR]",
            "times the headless renderer: frame in memory, PNG and movie frames per second",
            "  adlayer render-bench\n  adlayer render-bench --size 1920x1080 --layout full --count 400\n",
            define_render_bench);
