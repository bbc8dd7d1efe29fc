#include "solver/core/solver.hpp"

#include <cmath>
#include <cstdio>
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

void SolverState::refuse(const std::string& field, const std::string& why) const {
  throw std::runtime_error(solver + " snapshot: '" + field + "' " + why + " (corrupt or forged file?)");
}

bool is_integer_in(double x, long lo, long hi) {
  return std::isfinite(x) && x == std::floor(x) && x >= double(lo) && x <= double(hi);
}

namespace {
std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
}  // namespace

double SolverState::real(const std::string& name, double lo, double hi) const {
  const double x = scalar(name);
  if (!std::isfinite(x)) refuse(name, "is not finite");
  if (!(x >= lo && x <= hi))
    refuse(name, "= " + number(x) + " is outside [" + number(lo) + ", " + number(hi) + "]");
  return x;
}

long SolverState::integer(const std::string& name, long lo, long hi) const {
  const double x = scalar(name);
  if (!is_integer_in(x, lo, hi))
    refuse(name, "= " + number(x) + " is not a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return long(x);
}

bool SolverState::flag(const std::string& name) const {
  const double x = scalar(name);
  if (x != 0.0 && x != 1.0) refuse(name, "= " + number(x) + " is not 0 or 1");
  return x != 0.0;
}

const std::vector<double>& SolverState::finite_array(const std::string& name, size_t size) const {
  const std::vector<double>& a = array(name);
  if (size != size_t(-1) && a.size() != size)
    refuse(name, "has " + std::to_string(a.size()) + " values, not " + std::to_string(size));
  for (size_t k = 0; k < a.size(); ++k)
    if (!std::isfinite(a[k])) refuse(name, "holds a non-finite value at " + std::to_string(k));
  return a;
}

std::vector<long> SolverState::integer_array(const std::string& name, long lo, long hi,
                                             size_t size) const {
  const std::vector<double>& a = finite_array(name, size);
  std::vector<long> out(a.size());
  for (size_t k = 0; k < a.size(); ++k) {
    if (!is_integer_in(a[k], lo, hi))
      refuse(name, "[" + std::to_string(k) + "] = " + number(a[k]) + " is not a whole number in [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out[k] = long(a[k]);
  }
  return out;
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
