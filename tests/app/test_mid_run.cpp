// The parameter table's mid-run column against the solvers: every parameter it marks as
// changing mid-run in a solver is applied by that solver's update_parameters (a mismatch is a
// std::logic_error), the run goes on from the changed state, and a parameter that acts on
// restart is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "solver/fd/fd_solver.hpp"
#include "solver/fd/fd_thermal.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/core/params.hpp"
#include "solver/sph/sph_solver.hpp"

using namespace adl;

namespace {

// A valid value other than the default (the table's range and choices).
double another_value(const ParamSpec& s) {
  switch (s.kind) {
    case ParamKind::Boolean: return s.default_value != 0.0 ? 0.0 : 1.0;
    case ParamKind::Choice: return std::fmod(s.default_value + 1.0, double(s.choices.size()));
    case ParamKind::Integer: return s.default_value < s.max ? s.default_value + 1 : s.default_value - 1;
    case ParamKind::Real:
      return s.default_value < s.max ? 0.5 * (s.default_value + std::min(s.max, 2.0 * s.default_value + 1.0))
                                     : 0.5 * (s.min + s.default_value);
  }
  return s.default_value;
}

Params small_case(bool energy) {
  Params p;
  p.set("fd_points", 200.0);
  p.set("grid_points", 200.0);
  p.set("sph_particles", 200.0);
  p.set("energy_equation", energy ? 1.0 : 0.0);
  return p;
}

std::unique_ptr<Solver> make(const std::string& solver, const Params& p) {
  if (solver == "fd" && p.boolean("energy_equation")) return std::make_unique<FdThermalSolver>(p);
  if (solver == "fd") return std::make_unique<FdSolver>(FdConfig::from(p));
  if (solver == "grid") return std::make_unique<GridSolver>(GridConfig::from(p));
  return std::make_unique<sph::SphSolver>(p);
}

void every_mid_run_parameter_is_applied(const std::string& solver, bool energy) {
  const Params start = small_case(energy);
  std::unique_ptr<Solver> s = make(solver, start);
  s->advance_to(0.01);
  int applied = 0;
  for (const ParamSpec& spec : param_table()) {
    if (!spec.acts_mid_run_in(solver)) continue;
    Params changed = start;
    changed.set(spec.name, another_value(spec));
    EXPECT_NO_THROW(s->update_parameters(changed, {spec.name})) << solver << ": " << spec.name;
    EXPECT_NO_THROW(s->update_parameters(start, {spec.name})) << solver << ": " << spec.name;
    ++applied;
  }
  EXPECT_GT(applied, 0) << solver;
  s->advance_to(0.02);  // the run goes on after every change and its undoing
  EXPECT_TRUE(std::isfinite(s->diagnostics().values.front().second)) << solver;
  EXPECT_THROW(s->update_parameters(start, {"alpha0"}), std::logic_error) << solver;
}

}  // namespace

TEST(MidRun, FdAppliesEveryParameterTheTableMarks) { every_mid_run_parameter_is_applied("fd", false); }
TEST(MidRun, FdWithTheEnergyEquationAppliesEveryParameterTheTableMarks) {
  every_mid_run_parameter_is_applied("fd", true);
}
TEST(MidRun, GridAppliesEveryParameterTheTableMarks) { every_mid_run_parameter_is_applied("grid", false); }
TEST(MidRun, SphAppliesEveryParameterTheTableMarks) { every_mid_run_parameter_is_applied("sph", false); }
TEST(MidRun, SphWithTheEnergyEquationAppliesEveryParameterTheTableMarks) {
  every_mid_run_parameter_is_applied("sph", true);
}

TEST(MidRun, OnlyTheMarkedNamesReachASolver) {
  const std::vector<std::string> changed{"alpha0", "ion_c", "fd_dt_max", "sph_courant", "ion_c_prime"};
  EXPECT_EQ(mid_run_names(changed, "fd"), (std::vector<std::string>{"fd_dt_max", "ion_c_prime"}));
  EXPECT_EQ(mid_run_names(changed, "sph"),
            (std::vector<std::string>{"ion_c", "sph_courant", "ion_c_prime"}));
  EXPECT_EQ(mid_run_names(changed, "grid"), (std::vector<std::string>{"ion_c_prime"}));
}
