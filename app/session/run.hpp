#pragma once
// A Run owns what a session works on: the parameters, the active solver, the
// reference solvers drawn beside it, the callbacks, and the log of mid-run
// changes. The Lua API (app/session/lua_api.cpp), `adlayer run` and the console drive it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/session/progress.hpp"
#include "solver/io/snapshot_h5.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl::app {

// The solvers the program knows, by name ("fd", and those built in: see solver_names()).
std::vector<std::string> solver_names();
std::unique_ptr<Solver> make_solver(const std::string& name, const Params& params);

class Run {
 public:
  explicit Run(Params params = Params(), std::string scene = "");

  const Params& params() const { return params_; }
  // Validated; takes effect at the next step; logged with the time it takes effect.
  void set(const std::string& name, const std::string& value);
  void set(const std::string& name, double value);

  // Starts the named solver at t~ = 0 from the current parameters.
  void use_solver(const std::string& name);
  bool has_solver() const { return bool(solver_); }
  Solver& solver();
  const Solver& solver() const;
  // Reference solutions run alongside (same parameters, started with the main solver).
  void add_reference(const std::string& name);
  std::vector<Solver*> references();

  double time() const;  // t~ (0 before a solver is chosen)
  // The units of the solver's t~ clock: those of the parameters when it started, so that a
  // mid-run change of gamma_ad or ion_c changes the physics, not the meaning of t~ or years.
  // Every time shown or written (frames, HUD, window, CSV t_yr, time_yr(), snapshots) uses
  // it: physical time = t~ x clock_units().time, the integral of dt over the t_AD of each step.
  TildeUnits clock_units() const { return solver_ ? clock_units_ : params_.tilde_units(); }
  double time_yr() const { return time() * clock_units().time / si::yr; }
  // The main solver's state when it started (or was restored): drawn under the current one.
  const Profile& initial_profile() const { return initial_profile_; }
  const Diagnostics& first_diagnostics() const { return first_diagnostics_; }
  // Time arguments (docs/scripting.md, "Time arguments"): t~ must be finite and >= 0; a
  // time the solvers' step budgets cannot reach, or one the callbacks could not keep up with,
  // is refused before the first step (std::runtime_error naming the argument).
  void advance_to(double t_tilde);
  // Calls fn every `interval` of t~ during advance_to (first call at the next multiple).
  // A scene's callbacks (every(), a timed movie) end with the solver they were made for: a
  // new solver (use_solver) and cancel_all() remove them; the host's (the window's) stay.
  enum class Owner { Scene, Host };
  // The interval must be finite and at least kMinInterval x max(1, t~) (see check_interval).
  // The calls fall on first + k interval (k = 0, 1, ...; a product, no drift); first < 0:
  // on the multiples of interval after now.
  int every(double interval, std::function<void()> fn, Owner owner = Owner::Scene,
            double first = -1);
  // The smallest interval of callbacks (and of advance_until's checks), relative to
  // max(1, t~): far above the 1e-12 (relative) within which Run takes a time as reached and
  // the solvers land on it, so that every call falls on a time of its own.
  static constexpr double kMinInterval = 1e-9;
  // The most callbacks (or checks) one advance may make: more could never keep up.
  static constexpr double kMaxCalls = 1e7;
  // Throws std::runtime_error "<what>: ..." unless interval is a positive finite t~ of at
  // least kMinInterval x max(1, t~) and (until - now) / interval calls are at most kMaxCalls.
  void check_interval(const std::string& what, double interval, double until) const;
  // Throws std::runtime_error "<what>: ..." unless t is a finite t~ >= 0.
  static void check_time_value(const std::string& what, double t);
  void cancel(int id);
  void cancel_all();  // the scene's callbacks

  void note(const std::string& text);  // a log line with the current time
  const std::vector<io::LogEntry>& log() const { return log_; }
  const std::string& scene() const { return scene_; }
  std::string command_line;
  std::string out_dir;  // where a failure snapshot goes ("" = current folder)
  bool quiet = false;   // no progress bar
  // Continue from a snapshot: the next solver(name) of the same solver keeps the restored
  // state, and advance_to a past time does nothing (so the scene can be run again as is).
  void restart_from(const std::string& path);

  void save_snapshot(const std::string& path) const;
  void load_snapshot(const std::string& path);  // replaces solver, parameters and log

 private:
  void apply_pending();
  void check_finite();  // NaN/Inf: names the quantity and point, writes a last snapshot
  struct Callback {
    int id;
    double interval, next;
    std::function<void()> fn;
    Owner owner;
    double origin = 0;  // next = origin + calls x interval
    long calls = 0;
    void schedule(double from, long k) { origin = from, calls = k, next = from + double(k) * interval; }
  };
  Params params_;
  std::string scene_;
  std::unique_ptr<Solver> solver_;
  Profile initial_profile_;
  TildeUnits clock_units_{};
  Diagnostics first_diagnostics_;
  void remember_start();
  std::vector<std::unique_ptr<Solver>> references_;
  std::vector<std::string> pending_;  // parameter names changed since the last step
  std::vector<Callback> callbacks_;
  int next_id_ = 1;
  bool restarted_ = false;
  std::vector<io::LogEntry> log_;
};

}  // namespace adl::app
