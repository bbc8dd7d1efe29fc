// adlayer sph: two-fluid SPH of the layer (paper section 3, Fig. 3).
// Writes per output time DIR/sph_ions_t<T>.csv and DIR/sph_neutrals_t<T>.csv, then
// DIR/sph_summary.csv and DIR/sph.h5 (the same data with units); DIR/splash/sph_<index>.csv
// per output time for splash (docs/splash.md); DIR/sph.xmf, the XDMF sidecar (ParaView, VisIt).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "app/cli.hpp"
#include "app/commands/commands.hpp"
#include "app/pictures/picture_output.hpp"
#include "app/pictures/sph_frame.hpp"
#include "app/session/progress.hpp"
#include "app/session/run.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/io/csv.hpp"
#include "solver/io/hdf5_file.hpp"
#include "solver/io/particles_io.hpp"
#include "solver/io/quantities.hpp"
#include "solver/io/splash_io.hpp"
#include "solver/io/xdmf.hpp"
#include "solver/sph/sph_solver.hpp"

namespace {
using namespace adl;

// One row of sph_summary.csv (and of /summary in sph.h5) per output time.
struct Row {
  double t, t_yr, steps, dt, mass, flux, flux_carried, flux_escaped, bared, escaped, envelope,
      com, rho_c, B_c, wall;
  std::string limiter;
};
const char* const kSummaryNames[] = {"t_tilde", "t_yr", "steps", "dt_tilde", "neutral_mass", "flux",
                                     "flux_carried", "flux_escaped", "bared", "escaped", "envelope",
                                     "com_z_tilde", "rho_c_tilde", "B_c_tilde", "wall_s"};

void write_summary_csv(const std::string& summary_path, const std::vector<Row>& rows) {
  std::ostringstream f;  // written atomically at the end
  f.precision(10);
  for (const char* n : kSummaryNames) f << n << ",";
  f << "limiter\n";
  for (const Row& r : rows)
    f << r.t << "," << r.t_yr << "," << r.steps << "," << r.dt << "," << r.mass << "," << r.flux
      << "," << r.flux_carried << "," << r.flux_escaped << "," << r.bared << "," << r.escaped
      << "," << r.envelope << "," << r.com << "," << r.rho_c << "," << r.B_c << "," << r.wall
      << "," << r.limiter << "\n";
  io::write_file_atomically(summary_path, f.str());
}

void write_summary_h5(io::H5Writer& h5, const std::vector<Row>& rows, const TildeUnits& u, double a) {
  const double Row::*cols[] = {&Row::t, &Row::t_yr, &Row::steps, &Row::dt, &Row::mass,
                               &Row::flux, &Row::flux_carried, &Row::flux_escaped, &Row::bared,
                               &Row::escaped, &Row::envelope, &Row::com, &Row::rho_c, &Row::B_c,
                               &Row::wall};
  h5.group("/summary");
  for (size_t c = 0; c < sizeof(cols) / sizeof(cols[0]); ++c) {
    std::vector<double> col;
    for (const Row& r : rows) col.push_back(r.*(cols[c]));
    h5.dataset(std::string("/summary/") + kSummaryNames[c], col, io::summary_quantity(kSummaryNames[c], u, a));
  }
}

void write_bared_events_h5(io::H5Writer& h5, const std::vector<sph::BaredEvent>& events,
                           const TildeUnits& u) {
  if (events.empty()) return;
  h5.group("/bared_events");
  std::vector<double> bt, bz;
  std::vector<long long> bid;
  for (const auto& e : events) bt.push_back(e.t_tilde), bz.push_back(e.z_tilde), bid.push_back(e.id);
  h5.dataset("/bared_events/t_tilde", bt,
             io::Quantity{"1 (tilde units, eq. 15)", "s", u.time, "time an ion was found bared"});
  h5.dataset("/bared_events/z_tilde", bz,
             io::Quantity{"1 (tilde units, eq. 15)", "m", u.length, "where the ion was"});
  h5.dataset_int64("/bared_events/id", bid, io::number("ion identity"));
}

int run_sph(app::RunOptions& o, const std::string& command_line) {
  app::finish_run_options(o);
  if (o.time_specs.empty()) throw app::UsageError("--times T1,T2,... is required");
  app::prepare_out_dir(o.out_dir);
  const TildeUnits u = o.params.tilde_units();
  const auto wall0 = std::chrono::steady_clock::now();
  sph::SphSolver solver(o.params);
  std::printf("sph: N = %ld, %s, time step %s, integrator %s; relaxed the initial layer in %ld "
              "steps\n", o.params.integer("sph_particles"),
              o.params.choice("sph_drift_formula").c_str(), o.params.choice("sph_timestep").c_str(),
              o.params.choice("sph_integrator").c_str(), solver.relax_steps());
  solver.check_reachable(o.times().back());  // beyond sph_max_steps: refused before a step
  // Frames: evenly spaced in t~ (the solver lands on each frame time), or every
  // --frame-every steps (from the per-step hook), with the quasi-static fd solution at the
  // same time as the reference line.
  app::PictureOutput pictures(o.render, "sph", solver.time(), o.times().back(), u.time / si::yr);
  const std::unique_ptr<Solver> reference = app::make_solver("fd", o.params);
  const Profile initial = solver.profile();
  const Diagnostics first = solver.diagnostics();
  app::IonTracker trails;
  const long follow = o.render.follow_ion;
  if (follow >= 0) {
    bool known = false;
    for (long id : solver.ions().id) known = known || id == follow;
    if (!known)
      throw app::UsageError("--follow: no ion has id " + std::to_string(follow) + " (ids 0 to " +
                            std::to_string(solver.ions().size() - 1) + ")");
    trails.follow(follow);
  }
  auto follow_sample = [&] {  // the followed ion, every step: its state changes printed
    if (follow < 0) return;
    trails.sample(solver);
    for (const auto& m : trails.take_messages()) std::printf("sph: %s\n", m.c_str());
  };
  follow_sample();
  std::vector<std::string> log;
  auto frame = [&] {
    reference->advance_to(solver.time());
    return app::sph_frame(solver, o.params, u, o.render.physical_units,
                          {{"fd (quasi-static)", reference->profile()}}, initial, first, log, &trails);
  };
  auto advance = [&](double t) { solver.advance_to(t); };
  long steps_seen = 0;
  app::ProgressBar bar(o.quiet, o.warn_wall);  // on stderr, on a terminal
  bar.start(solver.time(), o.times().back(), "sph");
  const bool step_frames = pictures.wanted() && o.render.frame_every > 0;
  solver.set_progress_hook([&](double now) {
    bar.update(now);
    follow_sample();
    if (step_frames && ++steps_seen % o.render.frame_every == 0) pictures.add(frame(), now);
  });
  std::vector<Row> rows;
  const std::string splash_dir = o.out_dir + "/splash";  // docs/splash.md
  std::filesystem::create_directories(splash_dir);
  io::write_splash_defaults(splash_dir);
  io::H5Writer h5(o.out_dir + "/sph.h5");
  h5.provenance(o.params, command_line);
  h5.attribute("/provenance", "solver", std::string("sph"));
  h5.attribute("/provenance", "kind", std::string("particles"));
  h5.group("/particles");
  for (double t : o.times()) {
    pictures.advance_to(t, advance, frame);  // through the frame times before t
    bar.finish();
    const Diagnostics d = solver.diagnostics();
    const double t_yr = t * u.time / si::yr;
    const std::string label = io::time_label(t);
    const sph::ParticleTable ions = solver.ion_table(), neutrals = solver.neutral_table();
    io::write_particles_csv(o.out_dir + "/sph_ions_t" + label + ".csv", ions, t, t_yr, d.steps);
    io::write_particles_csv(o.out_dir + "/sph_neutrals_t" + label + ".csv", neutrals, t, t_yr, d.steps);
    io::write_splash_csv(splash_dir + "/sph_" + io::time_index(rows.size(), o.times().size()) + ".csv",
                         neutrals, ions, t, t_yr, d.steps);
    const std::string g = h5.time_group("/particles", rows.size(), o.times().size(), t, t_yr);
    h5.attribute_int(g, "step", d.steps);
    h5.attribute(g, "limiter", d.limiter);
    io::write_particles_h5(h5, g + "/ions", ions, u);
    io::write_particles_h5(h5, g + "/neutrals", neutrals, u);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    rows.push_back({t, t_yr, double(d.steps), d.dt, d.get("neutral_mass"), d.get("flux"),
                    d.get("flux_carried"), d.get("flux_escaped"), d.get("bared_events"),
                    d.get("escaped"), d.get("envelope"), d.get("com_z"), d.get("rho_c"),
                    d.get("B_c"), wall, d.limiter});
    std::printf("sph: t~ = %-8g (%.4g yr)  steps = %ld  dt~ = %.3g (%s)  rho_c~ = %.5f  B_c~ = "
                "%.5f  flux = %.7f  bared = %g  wall = %.1f s\n", t, t_yr, d.steps, d.dt,
                d.limiter.c_str(), d.get("rho_c"), d.get("B_c"), d.get("flux"),
                d.get("bared_events"), wall);
    char line[160];
    std::snprintf(line, sizeof line, "t~ = %g: %ld steps, B_c~ = %.5f, bared %g", t, d.steps,
                  d.get("B_c"), d.get("bared_events"));
    log.push_back(line);
  }
  if (follow >= 0) {
    const std::string path = o.out_dir + "/follow_ion_" + std::to_string(follow) + ".csv";
    trails.write_history(path);
    std::printf("sph: wrote the history of ion %ld (%zu samples) to %s\n", follow,
                trails.history().size(), path.c_str());
  }
  write_summary_csv(o.out_dir + "/sph_summary.csv", rows);
  write_summary_h5(h5, rows, u, o.params.real("sound_speed"));
  write_bared_events_h5(h5, solver.bared_events(), u);
  h5.commit();  // built in memory during the run, written atomically now
  io::write_xdmf_sidecar(o.out_dir + "/sph.h5");  // sph.xmf, for ParaView/VisIt
  std::printf("sph: wrote the particles at %zu output times, sph_summary.csv, sph.h5, sph.xmf "
              "and splash/sph_*.csv to %s\n", rows.size(), o.out_dir.c_str());
  solver.set_progress_hook(nullptr);
  pictures.finish(frame);
  return 0;
}

app::Runner define_sph(CLI::App& app) {
  auto o = std::make_shared<app::RunOptions>();
  app::add_run_options(app, *o);
  return [o](const std::string& command_line) { return run_sph(*o, command_line); };
}
}  // namespace

ADL_COMMAND("sph", "--times T1,T2,... --out DIR [--set NAME=VALUE]... [picture options]",
            "two-fluid SPH of the layer, isothermal (paper section 3, Fig. 3)",
            "  adlayer sph --times 0.5,1.05 --out out/sph                 # N = 1000, the paper's run\n"
            "  adlayer sph --times 1 --set sph_particles=4000 --set sph_timestep=rkl2 --out out/n4k\n"
            "  adlayer sph --times 1 --out out/m --movie out/m/m.mp4 --frame-count 300 --layout particles\n",
            define_sph);
