// adlayer sph2d: the two-fluid SPH layer in two dimensions (x, z), where it can fragment
// (solver/sph2d, docs/layer2d.md). Writes per output time DIR/sph2d_profile_t<T>.csv (the
// x-averaged profile), DIR/sph2d_neutrals_t<T>.csv and DIR/sph2d_ions_t<T>.csv (particles),
// maps (--map QUANTITY, docs/maps2d.md) with --frames DIR / --png FILE / --movie FILE.mp4
// (frames evenly spaced in t~), then DIR/sph2d_summary.csv; --snapshot FILE writes a restart
// file at the end, --restart FILE continues one.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/pictures/layer2d_map.hpp"
#include "app/session/progress.hpp"
#include "app/session/run.hpp"
#include "render/colormap.hpp"
#include "render/frame.hpp"
#include "render/output.hpp"
#include "solver/io/csv.hpp"
#include "solver/io/snapshot_h5.hpp"
#include "solver/sph2d/layer_maps.hpp"
#include "solver/sph2d/sph2d_solver.hpp"
#include "solver/sph2d/splash2d.hpp"

namespace {
using namespace adl;

void write_particles(const std::string& dir, const std::string& label,
                     const sph2d::Sph2dSolver& s) {
  const double tau = s.config().tau;
  io::Table n{{"x_tilde", "z_tilde", "vx_tilde", "vz_tilde", "mass", "rho_tilde", "h_tilde"}, {}};
  const auto& N = s.neutrals();
  for (size_t a = 0; a < N.size(); ++a)
    n.rows.push_back({N.x[a], N.z[a], N.vx[a] / tau, N.vz[a] / tau, N.m[a], N.rho[a], N.h[a]});
  io::write_table_csv(dir + "/sph2d_neutrals_t" + label + ".csv", n);
  // drift in the 1D profiles' v_d unit (half a z~ per t~): 2 / tau of layer units
  io::Table i{{"id", "x_tilde", "z_tilde", "flux", "B_tilde", "rho_n_tilde", "vdx", "vdz", "h_tilde"}, {}};
  const auto& I = s.ions();
  for (size_t a = 0; a < I.size(); ++a)
    i.rows.push_back({double(I.id[a]), I.x[a], I.z[a], I.flux[a], I.B[a], I.rho_n[a],
                      2.0 / tau * I.vdx[a], 2.0 / tau * I.vdz[a], I.h[a]});
  io::write_table_csv(dir + "/sph2d_ions_t" + label + ".csv", i);
}

struct Sph2dArgs {
  app::RunOptions run;
  std::string snapshot_path, restart_path;
  app::Layer2dMapOptions map;
  std::string reference;  // a 1D solver run beside, drawn next to the map's x-average
  bool splash = false;    // DIR/splash/: the particles and map settings for splash
  int movie_frames = 60;
};

// The movie's times: n evenly spaced in t~ from the start to the last output time.
std::vector<double> movie_times(double t0, double t1, int n) {
  std::vector<double> t;
  for (int k = 0; k < n; ++k) t.push_back(n == 1 ? t1 : t0 + (t1 - t0) * k / (n - 1));
  t.back() = t1;  // exactly the last output time
  return t;
}

int run_sph2d(Sph2dArgs& a, const std::string& command_line) {
  app::RunOptions& o = a.run;
  app::finish_run_options(o);
  const std::string& snapshot_path = a.snapshot_path;
  const std::string& restart_path = a.restart_path;
  if (o.time_specs.empty()) throw app::UsageError("--times T1,T2,... is required");
  app::prepare_out_dir(o.out_dir);
  const auto wall0 = std::chrono::steady_clock::now();
  std::unique_ptr<sph2d::Sph2dSolver> solver;
  if (!restart_path.empty()) {
    io::Snapshot snap = io::read_snapshot(restart_path);
    if (snap.state.solver != "sph2d")
      throw std::runtime_error("--restart " + restart_path + ": a snapshot of '" +
                               snap.state.solver + "', not of sph2d");
    o.params = snap.params;
    solver = std::make_unique<sph2d::Sph2dSolver>(o.params);
    solver->restore(snap.state);
  } else {
    solver = std::make_unique<sph2d::Sph2dSolver>(o.params);
  }
  sph2d::Sph2dSolver& s = *solver;
  const auto& c = s.config();
  std::printf("sph2d: %zu neutrals + %zu ions, L_x = %.4g z~ (%.4g z_inf), edge %.4g z_inf, "
              "tau = %.5g, drift %s, perturbation %s\n", s.neutrals().size(), s.ions().size(),
              c.lx, c.lx / c.z_inf, c.z_edge / c.z_inf, c.tau, c.drift ? "on" : "off",
              o.params.choice("sph2d_perturbation").c_str());
  s.check_reachable(o.times().back());
  io::Table summary{{"t_tilde", "steps", "dt_tilde", "neutral_mass", "flux_carried",
                     "flux_escaped", "ions_escaped", "momentum_x", "momentum_z",
                     "mode_amplitude", "wall_s"}, {}};
  const bool frames = !o.render.frames_dir.empty();
  if (frames) app::prepare_out_dir(o.render.frames_dir);
  const bool pictures = frames || !o.render.png_path.empty() || !o.render.movie_path.empty();
  a.map.physical = o.render.physical_units;
  a.map.threads = std::max(1, c.threads);
  std::unique_ptr<render::Renderer> renderer;
  if (pictures) renderer = std::make_unique<render::Renderer>(o.render.width, o.render.height);
  std::unique_ptr<Solver> reference;
  if (!a.reference.empty()) reference = app::make_solver(a.reference, o.params);
  auto picture = [&] {
    app::Layer2dReferences refs;
    if (reference) {
      reference->advance_to(s.time());
      refs.emplace_back(a.reference + " (1D), t̃ = " + io::time_label(s.time()), reference->profile());
    }
    return app::layer2d_map_picture(*renderer, s, o.params, a.map, refs);
  };
  std::unique_ptr<render::MovieWriter> movie;
  std::vector<double> movie_at;
  if (!o.render.movie_path.empty()) {
    try {
      movie = std::make_unique<render::MovieWriter>(o.render.movie_path, o.render.width,
                                                    o.render.height, render::MovieOptions{o.render.fps});
      movie_at = movie_times(s.time(), o.times().back(), a.movie_frames);
    } catch (const render::OutputError& e) {
      std::fprintf(stderr, "%s; going on without the movie\n", e.what());
    }
  }
  render::Image last;
  app::ProgressBar bar(o.quiet, o.warn_wall);  // on stderr, on a terminal
  bar.start(s.time(), o.times().back(), "sph2d");
  s.set_progress_hook([&bar](double now) { bar.update(now); });
  std::vector<double> outputs = o.times();
  size_t next_movie = 0;
  for (double t : outputs) {
    for (; next_movie < movie_at.size() && movie_at[next_movie] <= t; ++next_movie) {
      s.advance_to(std::max(s.time(), movie_at[next_movie]));
      movie->add(picture());
    }
    s.advance_to(t);
    bar.finish();
    const Diagnostics d = s.diagnostics();
    const std::string label = io::time_label(t);
    io::write_profile_csv(o.out_dir + "/sph2d_profile_t" + label + ".csv", s.profile(), c.tilde);
    write_particles(o.out_dir, label, s);
    if (a.splash) {
      app::prepare_out_dir(o.out_dir + "/splash");
      sph2d::write_splash_layer(o.out_dir + "/splash", "sph2d_t" + label + "_", s.neutrals(),
                                s.ions(), c.lx, t);
      sph2d::write_splash_map_settings(o.out_dir + "/splash", c.lx,
                                       sph2d::layer_map_half_height(c), 800, true);
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    summary.rows.push_back({t, double(d.steps), d.dt, d.get("mass"), d.get("flux_carried"),
                            d.get("flux_escaped"), d.get("ions_escaped"), d.get("momentum_x"),
                            d.get("momentum_z"), d.get("mode_amplitude"), wall});
    std::printf("sph2d: t~ = %-8g steps = %ld  dt~ = %.3g (%s)  mode amplitude %.4e  flux "
                "escaped %.4g  wall = %.1f s\n", t, d.steps, d.dt, d.limiter.c_str(),
                d.get("mode_amplitude"), d.get("flux_escaped"), wall);
    if (frames || !o.render.png_path.empty()) {
      last = picture();
      if (frames) render::write_png(o.render.frames_dir + "/sph2d_" + a.map.quantity + "_t" + label + ".png", last);
    }
  }
  if (movie) {
    movie->finish();
    std::printf("sph2d: wrote %d movie frames to %s\n", movie->frames(), o.render.movie_path.c_str());
  }
  s.set_progress_hook(nullptr);
  io::write_table_csv(o.out_dir + "/sph2d_summary.csv", summary);
  if (!o.render.png_path.empty()) render::write_png(o.render.png_path, last);
  if (!snapshot_path.empty())
    io::write_snapshot(snapshot_path, io::Snapshot{s.snapshot(), o.params, "", command_line, {}});
  std::printf("sph2d: wrote %zu output times and sph2d_summary.csv to %s\n", summary.rows.size(),
              o.out_dir.c_str());
  return 0;
}

app::Runner define_sph2d(CLI::App& app) {
  auto a = std::make_shared<Sph2dArgs>();
  app::RunOptions& o = a->run;
  app::add_run_options(app, o, app::kParams | app::kTimes | app::kOut | app::kProgress);
  const char* g = "Pictures (docs/maps2d.md)";
  app.add_option("--frames", o.render.frames_dir, "write the map per output time into DIR "
                 "(DIR/sph2d_QUANTITY_t<T>.png)")->type_name("DIR")->group(g);
  app.add_option("--png", o.render.png_path, "write the last map as a PNG")
      ->type_name("FILE")->group(g);
  app.add_option("--movie", o.render.movie_path, "write a movie of the map through ffmpeg, "
                 "frames evenly spaced in t~ up to the last output time")
      ->type_name("FILE.mp4")->group(g);
  app.add_option("--movie-frames", a->movie_frames, "frames of the movie")
      ->check(app::whole_in(1, 100000))->capture_default_str()->group(g);
  app.add_option("--fps", o.render.fps, "movie frames per second")->check(app::whole_in(1, 240))
      ->capture_default_str()->group(g);
  app.add_option_function<std::string>("--size", [a](const std::string& spec) {
    app::parse_size(spec, a->run.render.width, a->run.render.height);
  }, "map size in pixels, WxH with W, H in 16..8192 (default 1280x720)")->type_name("WxH")->group(g);
  app.add_option("--map", a->map.quantity, "the quantity drawn (docs/maps2d.md)")
      ->check(app::one_of(sph2d::map_quantity_names()))->capture_default_str()->group(g);
  app.add_option("--colormap", a->map.colour_map, "colour map (default: the quantity's own)")
      ->check(app::one_of(render::colour_map_names()))->type_name("NAME")->group(g);
  app.add_option("--overlay", a->map.overlay, "particles over the map")
      ->check(app::one_of(app::layer2d_overlays()))->capture_default_str()->group(g);
  app.add_option("--arrows", a->map.arrows, "arrows over the map: the neutrals' velocity or the ions' drift")
      ->check(app::one_of(app::layer2d_arrow_fields()))->capture_default_str()->group(g);
  app.add_option_function<std::vector<double>>("--map-range", [a](const std::vector<double>& r) {
    if (r.size() != 2 || !(r[1] > r[0]))
      throw CLI::ValidationError("--map-range", "give LO,HI with HI > LO (the colour bar's unit)");
    a->map.min = r[0], a->map.max = r[1];
  }, "the colour bar's range LO,HI in its unit (default: from the map)")
      ->type_name("LO,HI")->delimiter(',')->expected(2)->group(g);
  app.add_option_function<std::string>("--units", [a](const std::string& u) {
    a->run.render.physical_units = u == "physical";
  }, "axis units: tilde (x, z in z_inf, tilde units) or physical (AU, kg/m^3, nT, km/s)")
      ->check(app::one_of({"tilde", "physical"}))->type_name("U")->group(g);
  app.add_option("--reference", a->reference, "a 1D solver run beside (fd or sph), drawn next "
                 "to the map's x-average")->check(app::one_of({"fd", "sph"}))->group(g);
  app.add_flag("--splash", a->splash, "write DIR/splash/sph2d_t<T>_neutrals.csv and _ions.csv "
               "with splash.limits and splash.defaults (docs/maps2d.md)");
  app.add_option("--snapshot", a->snapshot_path, "write a restart file at the end")
      ->type_name("FILE");
  app.add_option("--restart", a->restart_path, "continue an sph2d snapshot (its parameters "
                 "replace --set)")->type_name("FILE");
  return [a](const std::string& command_line) { return run_sph2d(*a, command_line); };
}
}  // namespace

ADL_COMMAND("sph2d",
            "[--set NAME=VALUE]... --times T1,T2,... --out DIR [--frames DIR] [--png FILE] "
            "[--movie FILE.mp4] [--map QUANTITY] [--colormap NAME] [--overlay WHAT] [--arrows WHAT] "
            "[--size WxH] [--snapshot FILE] [--restart FILE]",
            "two-fluid SPH of the layer in two dimensions (x, z): fragmentation",
            "  adlayer sph2d --times 1,2 --out out/sph2d --png out/sph2d/map.png\n"
            "  adlayer sph2d --times 1 --out out/s --map B --overlay ions --arrows drift --frames out/s/f\n"
            "  adlayer sph2d --times 4 --out out/s2 --restart out/sph2d/s.h5 --snapshot out/s2/s.h5\n",
            define_sph2d);
