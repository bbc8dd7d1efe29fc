#include "solver/solver.hpp"

#include <stdexcept>

#include "solver/params.hpp"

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

std::vector<std::string> Solver::update_parameters(const Params&,
                                                   const std::vector<std::string>& changed) {
  return changed;  // nothing applied mid-run
}

}  // namespace adl
