#include "solver/core/solver.hpp"

#include <stdexcept>

#include "solver/core/params.hpp"

namespace adl {

const std::vector<double>& SolverState::array(const std::string& name) const {
  for (const auto& [k, v] : arrays)
    if (k == name) return v;
  throw std::runtime_error("snapshot of solver '" + solver + "' has no array '" + name + "'");
}

double SolverState::scalar(const std::string& name) const {
  for (const auto& [k, v] : scalars)
    if (k == name) return v;
  throw std::runtime_error("snapshot of solver '" + solver + "' has no value '" + name + "'");
}

SolverState Solver::snapshot() const {
  throw std::runtime_error("solver '" + name() + "' cannot write snapshots yet");
}

void Solver::restore(const SolverState&) {
  throw std::runtime_error("solver '" + name() + "' cannot restore snapshots yet");
}

void Solver::update_parameters(const Params&, const std::vector<std::string>& names) {
  if (!names.empty()) throw_not_mid_run(names.front(), name());
}

std::vector<std::string> mid_run_names(const std::vector<std::string>& changed,
                                       const std::string& solver) {
  std::vector<std::string> out;
  for (const auto& name : changed) {
    const ParamSpec* spec = find_param(name);
    if (spec && spec->acts_mid_run_in(solver)) out.push_back(name);
  }
  return out;
}

void throw_not_mid_run(const std::string& parameter, const std::string& solver) {
  throw std::logic_error("parameter '" + parameter + "' is marked mid-run for solver '" +
                         solver + "' in the parameter table, but the solver does not apply it");
}

}  // namespace adl
