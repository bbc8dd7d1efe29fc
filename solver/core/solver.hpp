#pragma once
// The one interface of adlayer's solvers (quasi-static finite differences,
// dynamic grid, two-fluid SPH). Profiles are plain arrays in tilde units
// (paper eq. 15); conversion to SI lives in solver/core/units.hpp.
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace adl {

// A profile from the mid-plane outward, tilde units (eq. 15).
struct Profile {
  double t_tilde = 0.0;
  std::vector<double> z;      // z~
  std::vector<double> sigma;  // sigma~ (Lagrangian coordinate), where defined
  std::vector<double> rho;    // rho~
  std::vector<double> B;      // B~
  std::vector<double> vd;     // v_d~ (drift, in the v_d unit of eq. 15)
  std::vector<double> v;      // neutral velocity, z~ per t~ (zero when quasi-static)
  // Further named fields at the same points, with their unit in the name
  // (e.g. "T_K", "Gamma_AD_W_m3"): written as extra CSV columns, drawn when asked.
  std::vector<std::pair<std::string, std::vector<double>>> extra;
  const std::vector<double>* field(const std::string& name) const {
    for (const auto& [k, v] : extra)
      if (k == name) return &v;
    return nullptr;
  }
  size_t size() const { return z.size(); }
};

// Named scalar facts about the state: conserved quantities, step counts, ...
struct Diagnostics {
  long steps = 0;
  double dt = 0.0;                 // last step, t~
  std::string limiter;             // what limited the last step
  std::vector<std::pair<std::string, double>> values;
  double get(const std::string& name) const {
    for (const auto& [k, v] : values)
      if (k == name) return v;
    return 0.0;
  }
};

// Everything a solver needs to continue bit-for-bit after a restart: named arrays and
// scalars (code or tilde units as the solver keeps them), written to HDF5 by io/snapshot_h5.
struct SolverState {
  std::string solver;
  std::string units = "solver-internal";  // written as each array's unit attribute
  std::vector<std::pair<std::string, std::vector<double>>> arrays;
  std::vector<std::pair<std::string, double>> scalars;
  const std::vector<double>& array(const std::string& name) const;  // throws naming it
  double scalar(const std::string& name) const;                     // throws naming it
  // Checked reads for restore(): a snapshot is outside input. Each throws std::runtime_error
  // naming the field when it is missing, non-finite, out of [lo, hi] or (integer, flag) not
  // a whole number (a flag: 0 or 1), so no undefined double-to-integer cast is reached.
  double real(const std::string& name, double lo, double hi) const;
  long integer(const std::string& name, long lo, long hi) const;
  bool flag(const std::string& name) const;
  // An array of `size` finite values (size npos: any length).
  const std::vector<double>& finite_array(const std::string& name, size_t size = size_t(-1)) const;
  // Whole numbers in [lo, hi], converted.
  std::vector<long> integer_array(const std::string& name, long lo, long hi,
                                  size_t size = size_t(-1)) const;
  [[noreturn]] void refuse(const std::string& field, const std::string& why) const;
};
// Sane bounds of restored times (t~, code time) and counts (steps, iterations, ids): a
// forged 1e300 is refused rather than carried into a run.
constexpr double kMaxRestoredTime = 1e15;
constexpr long kMaxRestoredCount = 1L << 53;
constexpr double kMaxRestoredReal = 1e300;
// x is finite, whole and in [lo, hi] (a double-to-integer cast of it is defined).
bool is_integer_in(double x, long lo, long hi);

class Solver {
 public:
  virtual ~Solver() = default;
  virtual std::string name() const = 0;
  virtual void advance_to(double t_tilde) = 0;
  // Refuses (std::runtime_error with the predicted step count and the parameter to change)
  // a target time the solver's step budget cannot reach; advance_to checks it too, and the
  // commands and Run call it for the last time of a run before the first step.
  virtual void check_reachable(double t_tilde) const { (void)t_tilde; }
  virtual double time() const = 0;  // t~
  virtual Profile profile() const = 0;
  virtual Diagnostics diagnostics() const = 0;
  // Exact restarts. The defaults throw std::runtime_error naming the solver.
  virtual SolverState snapshot() const;
  virtual void restore(const SolverState& state);
  // Parameters changed mid-run take effect from the next step. `names` are those whose
  // mid-run column in the parameter table lists this solver (mid_run_names); the others act
  // on restart. A listed name the solver does not apply is a table/solver mismatch:
  // std::logic_error (tests/app/test_mid_run.cpp tries every one).
  virtual void update_parameters(const class Params& params, const std::vector<std::string>& names);
  // Called with the current t~ after every step (progress display); empty = none.
  void set_progress_hook(std::function<void(double)> hook) { progress_ = std::move(hook); }

 protected:
  void report_progress(double t_tilde) const {
    if (progress_) progress_(t_tilde);
  }

 private:
  std::function<void(double)> progress_;
};

// The names in `changed` that act mid-run in `solver` (the parameter table's mid-run column).
std::vector<std::string> mid_run_names(const std::vector<std::string>& changed,
                                       const std::string& solver);
[[noreturn]] void throw_not_mid_run(const std::string& parameter, const std::string& solver);

}  // namespace adl
