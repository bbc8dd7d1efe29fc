#pragma once
// Shared by the measurement commands `adlayer bench` and `adlayer stability` (issue 7):
// timed solver runs with a wall-time and a step budget (through the solver's per-step
// progress hook, never by killing threads), list options, number formatting and the
// B(z) error norm against a reference profile.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "app/session/run.hpp"
#include "solver/core/norms.hpp"
#include "solver/core/params.hpp"
#include "solver/physics/layer.hpp"
#include "solver/core/solver.hpp"

namespace adl::app::bench {

// Thrown by the progress hook when a run meets its budget; caught by timed_run.
struct BudgetReached : std::runtime_error {
  enum Kind { Wall, Steps } kind;
  BudgetReached(Kind k, const std::string& what) : std::runtime_error(what), kind(k) {}
};

using Clock = std::chrono::steady_clock;
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct RunLimits {
  double max_wall = 0;  // seconds of construction + advance; 0 = none
  long max_steps = 0;   // steps counted by the progress hook; 0 = none
};

enum class Outcome { Finished, StepBudget, WallBudget, Refused, Stopped };

struct TimedRun {
  Outcome outcome = Outcome::Finished;
  std::string message;          // the solver's message (Refused, Stopped) or the budget's
  double construct_s = 0, advance_s = 0;
  long steps = 0;
  double t_reached = 0;
  Diagnostics first, last;      // after construction, at the end
  Profile profile;              // at the end (empty unless Finished)
  double wall() const { return construct_s + advance_s; }
  bool finished() const { return outcome == Outcome::Finished; }
};

// make_solver(name, params), then advance_to(t), timed with steady_clock. A solver that throws
// gives Refused (in construction, or before its first step) or Stopped; never propagates.
inline TimedRun timed_run(const std::string& solver_name, const Params& params, double t,
                          const RunLimits& limits) {
  TimedRun r;
  const auto t0 = Clock::now();
  std::unique_ptr<Solver> solver;
  try {
    solver = make_solver(solver_name, params);
  } catch (const std::exception& e) {
    r.construct_s = seconds_since(t0);
    r.outcome = Outcome::Refused;
    r.message = e.what();
    return r;
  }
  r.construct_s = seconds_since(t0);
  r.first = solver->diagnostics();
  long hook_steps = 0;
  solver->set_progress_hook([&](double t_now) {
    ++hook_steps;
    if (limits.max_steps > 0 && hook_steps >= limits.max_steps)
      throw BudgetReached(BudgetReached::Steps, "step budget of " + std::to_string(limits.max_steps) +
                                                    " steps reached at t~ = " + std::to_string(t_now));
    if (limits.max_wall > 0 && (hook_steps & 15) == 0 && seconds_since(t0) > limits.max_wall) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "not run to the end (cost): t~ = %.3g of %.3g after %ld steps "
                    "in %.0f s (--max-wall %g)", t_now, t, hook_steps, seconds_since(t0),
                    limits.max_wall);
      throw BudgetReached(BudgetReached::Wall, buf);
    }
  });
  const auto t1 = Clock::now();
  try {
    solver->advance_to(t);
    r.advance_s = seconds_since(t1);
    r.profile = solver->profile();
  } catch (const BudgetReached& b) {
    r.advance_s = seconds_since(t1);
    r.outcome = b.kind == BudgetReached::Steps ? Outcome::StepBudget : Outcome::WallBudget;
    r.message = b.what();
  } catch (const std::exception& e) {
    r.advance_s = seconds_since(t1);
    r.message = e.what();
    r.outcome = solver->diagnostics().steps == r.first.steps ? Outcome::Refused : Outcome::Stopped;
  }
  solver->set_progress_hook(nullptr);
  r.last = solver->diagnostics();
  r.steps = r.last.steps - r.first.steps;
  r.t_reached = solver->time();
  if (r.finished()) {
    for (const auto* a : {&r.profile.z, &r.profile.B})
      for (double v : *a)
        if (!std::isfinite(v)) {
          r.outcome = Outcome::Stopped;
          r.message = "non-finite values in the final profile";
          break;
        }
  }
  return r;
}

// The profile sorted by z (SPH particles come in solver order).
inline Profile sorted_by_z(const Profile& p) {
  std::vector<size_t> order(p.z.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return p.z[a] < p.z[b]; });
  Profile s;
  s.t_tilde = p.t_tilde;
  for (size_t k : order) {
    s.z.push_back(p.z[k]);
    s.B.push_back(p.B[k]);
    if (k < p.rho.size()) s.rho.push_back(p.rho[k]);
  }
  return s;
}

// L1_rel of B(z) over |z~| <= z_max against the reference (mirrored when given for z >= 0).
inline double b_error(const Profile& sample, const Profile& reference, double z_max) {
  const Profile s = sorted_by_z(sample), r = sorted_by_z(reference);
  if (s.z.size() < 2 || r.z.size() < 2) return std::nan("");
  return error_norms(s.z, s.B, r.z, r.B, NormWindow{z_max, Parity::Symmetric}).L1_rel;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "1.23 s", "45.6 ms", "7.8 us"
inline std::string format_seconds(double s) {
  if (!std::isfinite(s)) return "-";
  char buf[48];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%.3g h", s / 3600);
  else if (s >= 1) std::snprintf(buf, sizeof buf, "%.3g s", s);
  else if (s >= 1e-3) std::snprintf(buf, sizeof buf, "%.3g ms", s * 1e3);
  else if (s >= 1e-6) std::snprintf(buf, sizeof buf, "%.3g us", s * 1e6);
  else std::snprintf(buf, sizeof buf, "%.3g ns", s * 1e9);
  return buf;
}

inline std::string format_g(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// "1 234 567"
inline std::string format_count(double v) {
  if (!std::isfinite(v)) return "-";
  std::string digits = std::to_string((long long)std::llround(v));
  std::string out;
  const size_t n = digits.size();
  for (size_t i = 0; i < n; ++i) {
    out += digits[i];
    if (digits[i] != '-' && (n - 1 - i) % 3 == 0 && i + 1 < n) out += ' ';
  }
  return out;
}

// A message in one markdown table cell: no '|' or newlines, bounded length.
inline std::string table_cell(std::string s, size_t max_len = 220) {
  for (char& c : s)
    if (c == '|') c = '/';
    else if (c == '\n' || c == '\r') c = ' ';
  if (s.size() > max_len) s = s.substr(0, max_len - 3) + "...";
  return s;
}

// z_inf in tilde units for the parameters (1 + alpha0 in Shu's units).
inline double z_inf_tilde(const Params& p) { return layer::z_inf_tilde(p.real("alpha0")); }

inline void write_text(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw std::runtime_error("error while writing '" + path + "'");
}

}  // namespace adl::app::bench
