// The step budgets of fd and grid (issue 20, item 4): a target time that needs more than
// StepSchedule::kMaxSteps steps (at least (t - now) / dt_max) is refused before the first step,
// with the predicted count and the parameter to change; a non-finite target is refused too
// (it would loop without end: every comparison with NaN is false).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/core/params.hpp"
#include "solver/fd/fd_solver.hpp"
#include "solver/fd/fd_thermal.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/numerics/step_schedule.hpp"

using namespace adl;

namespace {
std::string refusal(const Solver& s, double t) {
  try {
    s.check_reachable(t);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

Params small() {
  Params p;
  p.set("fd_points", 64.0);
  p.set("grid_points", 32.0);
  return p;
}
}  // namespace

TEST(StepBudget, FdRefusesJustBeyondTheLimitAndAllowsItsEdge) {
  Params p = small();
  p.set("fd_dt_max", 0.5);
  const FdSolver fd(FdConfig::from(p));
  const double edge = StepSchedule::kMaxSteps * 0.5;  // exactly kMaxSteps steps of dt_max
  EXPECT_EQ(refusal(fd, edge), "");
  const std::string msg = refusal(fd, edge * 1.001);
  EXPECT_NE(msg.find("fd: reaching t~ = 5.005e+06 needs at least 1e+07 steps (fd_dt_max = 0.5)"),
            std::string::npos) << msg;
  EXPECT_NE(msg.find("a larger fd_dt_max"), std::string::npos) << msg;
}

TEST(StepBudget, FdAdvanceToRefusesBeforeAStep) {
  FdSolver fd(FdConfig::from(small()));
  EXPECT_THROW(fd.advance_to(1e300), std::runtime_error);
  EXPECT_THROW(fd.advance_to(NAN), std::runtime_error);
  EXPECT_THROW(fd.advance_to(INFINITY), std::runtime_error);
  EXPECT_EQ(fd.diagnostics().steps, 0);
  EXPECT_EQ(fd.time(), 0.0);
}

TEST(StepBudget, FdThermalUsesTheFdBudget) {
  Params p = small();
  p.set("energy_equation", "true");
  FdThermalSolver s(p);
  EXPECT_NE(refusal(s, 1e300).find("fd_dt_max"), std::string::npos);
  EXPECT_THROW(s.advance_to(NAN), std::runtime_error);
  EXPECT_EQ(s.time(), 0.0);
}

TEST(StepBudget, GridRefusesBeyondTheLimitAndNonFiniteTimes) {
  GridSolver g(GridConfig::from(small()));
  const std::string msg = refusal(g, 1e300);
  EXPECT_NE(msg.find("grid: reaching t~ = 1e+300 needs at least 2e+302 steps (grid_dt_max = 0.005)"),
            std::string::npos) << msg;
  EXPECT_EQ(refusal(g, StepSchedule::kMaxSteps * 0.005), "");
  EXPECT_NE(refusal(g, NAN).find("is not a time to advance to"), std::string::npos);
  EXPECT_THROW(g.advance_to(NAN), std::runtime_error);
  EXPECT_EQ(g.time(), 0.0);
}

TEST(StepBudget, CountsTheStepsAlreadyTaken) {
  EXPECT_EQ(StepSchedule::predicted_steps(1.0, 2.0, 10, 0.25), 14.0);
  EXPECT_EQ(StepSchedule::predicted_steps(2.0, 1.0, 10, 0.25), 10.0);  // a past target
}
