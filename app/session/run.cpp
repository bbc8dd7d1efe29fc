#include "app/session/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "app/session/interrupt.hpp"
#include "solver/fd/fd_solver.hpp"
#include "solver/fd/fd_thermal.hpp"
#include "solver/grid/grid_solver.hpp"
#include "solver/sph/sph_solver.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::app {

std::vector<std::string> solver_names() { return {"fd", "grid", "sph", "sph2d"}; }

std::unique_ptr<Solver> make_solver(const std::string& name, const Params& params) {
  if (name == "fd") {
    if (params.boolean("energy_equation")) return std::make_unique<FdThermalSolver>(params);
    return std::make_unique<FdSolver>(FdConfig::from(params));
  }
  if (name == "grid") return std::make_unique<GridSolver>(GridConfig::from(params));
  if (name == "sph") return std::make_unique<sph::SphSolver>(params);
  if (name == "sph2d") return std::make_unique<sph2d::Sph2dSolver>(params);
  std::string known;
  for (const auto& n : solver_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::runtime_error("unknown solver '" + name + "'; known solvers: " + known);
}

Run::Run(Params params, std::string scene) : params_(std::move(params)), scene_(std::move(scene)) {}

Solver& Run::solver() {
  if (!solver_) throw std::runtime_error("no solver chosen yet: call solver(\"fd\") first");
  return *solver_;
}
const Solver& Run::solver() const {
  if (!solver_) throw std::runtime_error("no solver chosen yet: call solver(\"fd\") first");
  return *solver_;
}

double Run::time() const { return solver_ ? solver_->time() : 0.0; }

void Run::set(const std::string& name, const std::string& value) {
  const Params before = params_;
  params_.set(name, value);  // throws ParamError, nothing changed
  const auto& table = param_table();
  for (size_t i = 0; i < table.size(); ++i)
    if (table[i].name == name && before.value_at(i) == params_.value_at(i)) return;  // no change
  if (std::find(pending_.begin(), pending_.end(), name) == pending_.end()) pending_.push_back(name);
  const ParamSpec* spec = find_param(name);
  log_.push_back({time(), "set " + name + " = " + value + (spec->unit != "1" ? " " + spec->unit : "")});
}

void Run::set(const std::string& name, double value) {
  const ParamSpec* spec = find_param(name);
  if (!spec) params_.set(name, value);  // throws the unknown-name message
  set(name, format_param_value(*spec, value));
}

void Run::use_solver(const std::string& name) {
  if (restarted_ && solver_ && solver_->name() == name) {
    restarted_ = false;
    log_.push_back({time(), "solver " + name + " continues from the restart"});
    return;
  }
  restarted_ = false;
  const double t_before = time();
  solver_ = make_solver(name, params_);
  remember_start();
  for (auto& r : references_) r = make_solver(r->name(), params_);
  pending_.clear();
  const size_t before = callbacks_.size();
  cancel_all();
  if (callbacks_.size() < before) log_.push_back({t_before, "the previous solver's callbacks cancelled"});
  for (auto& c : callbacks_) c.schedule(0.0, 1);
  log_.push_back({0.0, "solver " + name + " started"});
}

void Run::remember_start() {
  clock_units_ = params_.tilde_units();
  initial_profile_ = solver_->profile();
  first_diagnostics_ = solver_->diagnostics();
}

void Run::add_reference(const std::string& name) {
  references_.push_back(make_solver(name, params_));
  if (solver_) references_.back()->advance_to(solver_->time());
  log_.push_back({time(), "reference " + name + " shown"});
}

std::vector<Solver*> Run::references() {
  std::vector<Solver*> out;
  for (auto& r : references_) out.push_back(r.get());
  return out;
}

void Run::apply_pending() {
  if (pending_.empty() || !solver_) return;
  // the parameter table's mid-run column says which changes act now in which solver
  solver_->update_parameters(params_, mid_run_names(pending_, solver_->name()));
  for (auto& r : references_) r->update_parameters(params_, mid_run_names(pending_, r->name()));
  for (const auto& name : pending_)
    if (!find_param(name)->acts_mid_run_in(solver_->name()))
      log_.push_back({time(), name + " cannot change mid-run in solver " + solver_->name() +
                                "; it acts when the solver is restarted"});
  pending_.clear();
}

void Run::check_time_value(const std::string& what, double t) {
  if (std::isfinite(t) && t >= 0.0) return;
  char buf[96];
  std::snprintf(buf, sizeof buf, "%g", t);
  throw std::runtime_error(what + " = " + buf + " is not allowed; allowed are finite times >= 0 "
                           "in t~ (or a string such as '5.65e4yr')");
}

void Run::check_interval(const std::string& what, double interval, double until) const {
  const double now = time();
  const double smallest = kMinInterval * std::max(1.0, std::max(now, std::isfinite(until) ? until : 0.0));
  char buf[512];
  if (!std::isfinite(interval) || !(interval >= smallest)) {
    std::snprintf(buf, sizeof buf,
                  " = %g is not allowed; allowed are finite intervals of at least %g t~ (%g x "
                  "max(1, t~)): closer calls would fall within the 1e-12 (relative) rounding of "
                  "the solvers' times and could never keep up",
                  interval, smallest, kMinInterval);
    throw std::runtime_error(what + buf);
  }
  const double calls = (until - now) / interval;
  if (calls > kMaxCalls) {
    std::snprintf(buf, sizeof buf,
                  ": an interval of %g t~ from t~ = %g to %g makes %.3g calls, more than the %.0f "
                  "one advance allows; give a larger interval or a nearer time",
                  interval, now, until, calls, kMaxCalls);
    throw std::runtime_error(what + buf);
  }
}

void Run::advance_to(double t) {
  check_time_value("advance_to: t", t);
  Solver& s = solver();
  if (t < s.time()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "advance_to(%g) skipped: already at t~ = %g", t, s.time());
    log_.push_back({s.time(), buf});
    return;
  }
  apply_pending();
  // refused before the first step: beyond the step budgets, or too many callbacks
  s.check_reachable(t);
  for (const auto& r : references_) r->check_reachable(t);
  for (const auto& c : callbacks_) check_interval("every: interval", c.interval, t);
  ProgressBar bar(quiet);
  if (bar.enabled()) bar.start(s.time(), t, s.name());
  s.set_progress_hook([&bar](double now) {  // after every step
    bar.update(now);
    if (!interrupt_requested()) return;
    clear_interrupt();
    char buf[128];
    std::snprintf(buf, sizeof buf, "interrupted at t~ = %.6g (the state is kept)", now);
    throw Interrupted(buf);
  });
  struct Unhook {
    Solver& s;
    ~Unhook() { s.set_progress_hook(nullptr); }
  } unhook{s};
  const auto reached = [&](double when) { return s.time() >= when - 1e-12 * std::max(1.0, when); };
  while (true) {
    double stop = t;
    for (const auto& c : callbacks_) stop = std::min(stop, c.next);
    if (stop > s.time()) {
      s.advance_to(stop);
      for (auto& r : references_) r->advance_to(stop);
      check_finite();
    }
    std::vector<int> due;  // ids: a callback may add or cancel callbacks
    for (const auto& c : callbacks_)
      if (reached(c.next)) due.push_back(c.id);
    for (int id : due) {
      auto it = std::find_if(callbacks_.begin(), callbacks_.end(),
                             [&](const Callback& c) { return c.id == id; });
      if (it == callbacks_.end()) continue;
      it->schedule(it->origin, it->calls + 1);
      const auto fn = it->fn;
      fn();
      apply_pending();
    }
    if (reached(t)) break;
  }
}

int Run::every(double interval, std::function<void()> fn, Owner owner, double first) {
  const double now = time();
  check_interval("every: interval", interval, now);
  Callback c{next_id_, interval, 0.0, std::move(fn), owner};
  if (first >= 0) c.schedule(first, 0);
  else c.schedule(0.0, long(std::floor(now / interval + 1e-9)) + 1);
  callbacks_.push_back(std::move(c));
  return next_id_++;
}

void Run::cancel(int id) {
  callbacks_.erase(std::remove_if(callbacks_.begin(), callbacks_.end(),
                                  [&](const Callback& c) { return c.id == id; }),
                   callbacks_.end());
}

void Run::cancel_all() {
  callbacks_.erase(std::remove_if(callbacks_.begin(), callbacks_.end(),
                                  [](const Callback& c) { return c.owner == Owner::Scene; }),
                   callbacks_.end());
}

void Run::check_finite() {
  const Profile p = solver_->profile();
  const std::pair<const char*, const std::vector<double>*> fields[] = {
      {"z", &p.z}, {"rho", &p.rho}, {"B", &p.B}, {"v_d", &p.vd}, {"v", &p.v}};
  for (const auto& [name, data] : fields)
    for (size_t i = 0; i < data->size(); ++i) {
      if (std::isfinite((*data)[i])) continue;
      const std::string path = (out_dir.empty() ? std::string(".") : out_dir) + "/adlayer_failure.h5";
      std::string saved = "a last snapshot is in " + path;
      try {
        save_snapshot(path);
      } catch (const std::exception& e) {
        saved = std::string("no last snapshot could be written: ") + e.what();
      }
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s = %g at point %zu (z~ = %g) of solver %s at t~ = %g", name,
                    (*data)[i], i, p.z[i], solver_->name().c_str(), solver_->time());
      throw std::runtime_error(std::string("non-finite state: ") + buf + "; " + saved);
    }
}

void Run::restart_from(const std::string& path) {
  load_snapshot(path);
  restarted_ = true;
}

void Run::note(const std::string& text) { log_.push_back({time(), text}); }

void Run::save_snapshot(const std::string& path) const {
  io::write_snapshot(path, io::Snapshot{solver().snapshot(), params_, scene_, command_line, log_,
                                        clock_units(), time()});
}

void Run::load_snapshot(const std::string& path) {
  io::Snapshot snap = io::read_snapshot(path);
  auto s = make_solver(snap.state.solver, snap.params);
  s->restore(snap.state);
  if (!std::isfinite(s->time()) || s->time() < 0.0) {  // restore() takes t as stored
    char buf[64];
    std::snprintf(buf, sizeof buf, "%g", s->time());
    throw std::runtime_error("snapshot '" + path + "': its time t~ = " + buf +
                             " is not allowed; a snapshot's t must be a finite time >= 0 "
                             "(corrupt file?)");
  }
  params_ = snap.params;
  solver_ = std::move(s);
  remember_start();
  if (snap.clock) clock_units_ = *snap.clock;  // the run's clock, not the changed parameters
  for (auto& r : references_) {
    r = make_solver(r->name(), params_);
    r->advance_to(solver_->time());
  }
  log_ = snap.log;
  pending_.clear();
  for (auto& c : callbacks_)
    c.schedule(0.0, long(std::floor(solver_->time() / c.interval + 1e-9)) + 1);
  log_.push_back({solver_->time(), "restored from " + path});
}

}  // namespace adl::app
