// The integer parameters' ranges are true: the minimum runs, minimum - 1 and maximum + 1 are
// refused when set, with the range in the message. Every integer parameter of the table
// needs its run here (a new one fails the test until it has one).
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

#include "solver/core/params.hpp"
#include "solver/fd/fd_solver.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/sph/sph_solver.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

using namespace adl;

namespace {

// A short run of the solver that reads the parameter (t~ and, for the SPH, a small layer).
std::function<void(const Params&)> run_of(const std::string& solver, double t) {
  return [solver, t](const Params& given) {
    Params p = given;
    std::unique_ptr<Solver> s;
    if (solver == "fd") {
      s = std::make_unique<FdSolver>(FdConfig::from(p));
    } else if (solver == "grid") {
      s = std::make_unique<GridSolver>(GridConfig::from(p));
    } else if (solver == "sph2d") {
      if (p.integer("sph2d_particles") == find_param("sph2d_particles")->default_value)
        p.set("sph2d_particles", 1024.0);
      p.set("sph2d_relax", 0.2);
      s = std::make_unique<sph2d::Sph2dSolver>(p);
    } else {
      if (p.integer("sph_particles") == find_param("sph_particles")->default_value)
        p.set("sph_particles", 200.0);
      s = std::make_unique<sph::SphSolver>(p);
    }
    s->advance_to(t);
    EXPECT_GE(s->time(), t * (1 - 1e-9));
  };
}

const std::map<std::string, std::function<void(const Params&)>>& runs() {
  static const std::map<std::string, std::function<void(const Params&)>> r = {
      {"fd_points", run_of("fd", 1.0)},
      {"grid_points", run_of("grid", 0.5)},
      {"sph_particles", run_of("sph", 1.0)},
      {"sph_jacobian_reuse", run_of("sph", 0.2)},
      {"sph_neville_points", run_of("sph", 0.2)},
      {"sph_threads", run_of("sph", 0.2)},
      {"sph_max_steps", run_of("sph", 1e-5)},  // one step
      {"sph2d_particles", run_of("sph2d", 0.05)},
      {"sph2d_mode", run_of("sph2d", 0.05)},
      {"sph2d_seed", run_of("sph2d", 0.05)},
      {"sph2d_mesh_x", run_of("sph2d", 0.05)},
      {"sph2d_mesh_z", run_of("sph2d", 0.05)},
      {"sph2d_max_steps", run_of("sph2d", 1e-5)},  // one step
  };
  return r;
}

}  // namespace

TEST(ParamBounds, EveryIntegerMinimumRunsAndOneBelowIsRefused) {
  int checked = 0;
  for (const ParamSpec& spec : param_table()) {
    if (spec.kind != ParamKind::Integer) continue;
    SCOPED_TRACE(spec.name);
    Params p;
    for (double outside : {spec.min - 1, spec.max + 1}) {
      try {
        p.set(spec.name, outside);
        ADD_FAILURE() << spec.name << " = " << outside << " accepted";
      } catch (const ParamError& e) {
        EXPECT_NE(std::string(e.what()).find("out of range"), std::string::npos) << e.what();
      }
    }
    const auto run = runs().find(spec.name);
    ASSERT_NE(run, runs().end()) << "no run of the minimum for " << spec.name;
    p.set(spec.name, spec.min);
    EXPECT_NO_THROW(run->second(p)) << spec.name << " = " << spec.min;
    ++checked;
  }
  EXPECT_EQ(checked, int(runs().size()));
}
