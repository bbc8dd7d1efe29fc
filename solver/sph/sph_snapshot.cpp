#include "solver/sph/sph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "solver/sph/ion_stepper.hpp"

namespace adl::sph {

namespace {
// Every array of the two species, by name: the state a bit-identical restart needs.
template <class F>
void for_each_array(Neutrals& n, Ions& i, F&& f) {
  f("n_z", n.z), f("n_v", n.v), f("n_v_half", n.v_half), f("n_mass", n.mass), f("n_h", n.h);
  f("n_rho", n.rho), f("n_acc", n.acc), f("n_acc_pressure", n.acc_pressure);
  f("n_acc_drag", n.acc_drag), f("n_acc_gravity", n.acc_gravity), f("n_sigma", n.sigma);
  f("n_vd", n.vd), f("n_rho_i", n.rho_i), f("n_B", n.B);
  f("i_z", i.z), f("i_v", i.v), f("i_v_prev", i.v_prev), f("i_mass", i.mass), f("i_h", i.h);
  f("i_number", i.number), f("i_flux", i.flux), f("i_B", i.B), f("i_h_cross", i.h_cross);
  f("i_rho_n", i.rho_n), f("i_rho_i", i.rho_i), f("i_rho_sum", i.rho_sum);
  f("i_v_neutral", i.v_neutral), f("i_vd", i.vd), f("i_dz_prev", i.dz_prev);
}
template <class T>
std::vector<double> as_doubles(const std::vector<T>& v) {
  return std::vector<double>(v.begin(), v.end());
}
template <class T>
void from_doubles(const std::vector<double>& d, std::vector<T>& v) {
  v.assign(d.size(), T{});
  for (size_t k = 0; k < d.size(); ++k) v[k] = T(d[k]);
}
}  // namespace

SolverState SphSolver::snapshot() const {
  SolverState st;
  st.solver = name();
  st.units = "code units: [l] = 200 AU, [t] = 1e3 yr, G = mu0 = 1 (n_: neutrals, i_: ions)";
  auto& self = const_cast<SphSolver&>(*this);  // for_each_array only reads here
  for_each_array(self.n_, self.i_, [&](const char* key, std::vector<double>& v) {
    st.arrays.emplace_back(key, v);
  });
  st.arrays.emplace_back("n_flag", as_doubles(n_.flag));
  st.arrays.emplace_back("n_id", as_doubles(n_.id));
  st.arrays.emplace_back("i_flag", as_doubles(i_.flag));
  st.arrays.emplace_back("i_id", as_doubles(i_.id));
  stepper_->save_arrays(st);  // the implicit drift's kept J and its ions
  std::vector<double> bared;
  for (const auto& e : bared_) bared.insert(bared.end(), {e.t_tilde, double(e.step), double(e.id), e.z_tilde});
  st.arrays.emplace_back("bared_events", bared);
  std::vector<double> exits;  // the exit velocity and flux of each event
  for (const auto& e : bared_) exits.insert(exits.end(), {e.v_tilde, e.flux_tilde});
  st.arrays.emplace_back("bared_events_exit", exits);
  energy_->save(n_, st);  // energy equation: u, its rate, the boundary's force accelerations
  st.scalars = {{"t_code", t_},
                {"dt_prev", dt_prev_},
                {"steps", double(steps_)},
                {"relax_steps", double(relax_steps_)},
                {"dt_first", dt_first_},
                {"rho_c_first", rho_c_first_},
                {"to_tilde_time", to_tilde_time_},
                {"escaped", double(escaped_)},
                {"entered_envelope", double(entered_envelope_)},
                {"escaped_flux", escaped_flux_},
                {"boundary_field", double(int(cfg_.boundary_field))},
                {"reflected", double(reflected_)},
                {"rho_floor", rho_floor_},
                {"particles", double(cfg_.particles)},
                {"alpha0", cfg_.alpha0},
                {"term_velocity", terms_.velocity},
                {"term_alfven_ion", terms_.alfven_ion},
                {"term_sound", terms_.sound},
                {"term_magnetosonic", terms_.magnetosonic},
                {"term_diffusion", terms_.diffusion},
                {"term_paper_mode", terms_.paper_mode ? 1.0 : 0.0}};
  stepper_->save_scalars(st);  // implicit_history
  return st;
}

void SphSolver::restore(const SolverState& st) {
  if (st.solver != name())
    throw std::runtime_error("snapshot is of solver '" + st.solver + "', not 'sph'");
  if (st.scalar("particles") != double(cfg_.particles) || st.scalar("alpha0") != cfg_.alpha0)
    throw std::runtime_error("sph snapshot was made with sph_particles = " +
                             std::to_string(st.scalar("particles")) +
                             " and another alpha0; set them to match");
  // the edge's kind (snapshots before the closed edge carry none: an open edge)
  const bool has_field = std::any_of(st.scalars.begin(), st.scalars.end(),
                                     [](const auto& kv) { return kv.first == "boundary_field"; });
  const long field = has_field ? st.integer("boundary_field", 0, 3) : -1;
  const bool closed_file = field == long(SphConfig::BoundaryField::Closed);
  if (closed_file != cfg_.closed() || (has_field && field != long(cfg_.boundary_field))) {
    static const char* const kNames[] = {"constant", "alpha", "envelope", "closed"};
    const std::string in_file = has_field ? kNames[field] : "absent (an older snapshot: open)";
    st.refuse("boundary_field", "is " + in_file + " but the solver's sph_boundary_field is " +
                                    kNames[int(cfg_.boundary_field)] + "; set it to match");
  }
  // Everything is checked into locals first: a refused snapshot leaves the solver as it was.
  Neutrals n = n_;
  Ions i = i_;
  for_each_array(n, i, [&](const char* key, std::vector<double>& v) { v = st.finite_array(key); });
  const size_t nn = n.z.size(), ni = i.z.size();
  for_each_array(n, i, [&](const char* key, std::vector<double>& v) {
    const size_t want = key[0] == 'n' ? nn : ni;
    if (v.size() != want)
      st.refuse(key, "has " + std::to_string(v.size()) + " values, not " + std::to_string(want));
  });
  constexpr long kMaxId = 1L << 40;
  from_doubles(as_doubles(st.integer_array("n_flag", 0, 3, nn)), n.flag);
  from_doubles(as_doubles(st.integer_array("n_id", -1, kMaxId, nn)), n.id);
  from_doubles(as_doubles(st.integer_array("i_flag", 0, 3, ni)), i.flag);
  from_doubles(as_doubles(st.integer_array("i_id", -1, kMaxId, ni)), i.id);
  const auto& bared = st.finite_array("bared_events");
  if (bared.size() % 4 != 0)
    st.refuse("bared_events", "has " + std::to_string(bared.size()) +
                                  " values, not a whole number of (t, step, id, z) events");
  std::vector<BaredEvent> bared_events;
  for (size_t k = 0; k + 4 <= bared.size(); k += 4) {
    if (!is_integer_in(bared[k + 1], 0, kMaxRestoredCount) || !is_integer_in(bared[k + 2], -1, kMaxId))
      st.refuse("bared_events", "event " + std::to_string(k / 4) + " has a step or id that is not a whole number in range");
    bared_events.push_back({bared[k], long(bared[k + 1]), long(bared[k + 2]), bared[k + 3]});
  }
  // Snapshots made before the exit velocity was kept have no bared_events_exit: zeros.
  const bool has_exits = std::any_of(st.arrays.begin(), st.arrays.end(),
                                     [](const auto& a) { return a.first == "bared_events_exit"; });
  if (has_exits) {
    const auto& exits = st.finite_array("bared_events_exit", 2 * bared_events.size());
    for (size_t k = 0; k < bared_events.size(); ++k)
      bared_events[k].v_tilde = exits[2 * k], bared_events[k].flux_tilde = exits[2 * k + 1];
  }
  const double t = st.real("t_code", 0.0, kMaxRestoredTime);
  const double dt_prev = st.real("dt_prev", 0.0, kMaxRestoredTime);
  const long steps = st.integer("steps", 0, kMaxRestoredCount);
  const long relax_steps = st.integer("relax_steps", 0, kMaxRestoredCount);
  const double dt_first = st.real("dt_first", 0.0, kMaxRestoredTime);
  const double rho_c_first = st.real("rho_c_first", 0.0, kMaxRestoredReal);
  const double to_tilde_time = st.real("to_tilde_time", 0.0, kMaxRestoredReal);
  const long escaped = st.integer("escaped", 0, kMaxRestoredCount);
  const long entered_envelope = st.integer("entered_envelope", 0, kMaxRestoredCount);
  const double escaped_flux = st.real("escaped_flux", -kMaxRestoredReal, kMaxRestoredReal);
  const double rho_floor = st.real("rho_floor", 0.0, kMaxRestoredReal);
  const long reflected = has_field ? st.integer("reflected", 0, kMaxRestoredCount) : 0;
  auto term = [&](const char* key) {  // a time-step term may be infinite (no such limit)
    const double x = st.scalar(key);
    if (std::isnan(x)) st.refuse(key, "is NaN");
    return x;
  };
  TimestepTerms terms = terms_;
  terms.velocity = term("term_velocity");
  terms.alfven_ion = term("term_alfven_ion");
  terms.sound = term("term_sound");
  terms.magnetosonic = term("term_magnetosonic");
  terms.diffusion = term("term_diffusion");
  terms.paper_mode = st.flag("term_paper_mode");
  energy_->restore(st, n);  // checks its own arrays
  stepper_->restore(st);    // the implicit drift's fields; checks them (band within the matrix)
  n_ = std::move(n);
  i_ = std::move(i);
  bared_ = std::move(bared_events);
  t_ = t;
  dt_prev_ = dt_prev;
  steps_ = steps;
  relax_steps_ = relax_steps;
  dt_first_ = dt_first;
  rho_c_first_ = rho_c_first;
  to_tilde_time_ = to_tilde_time;
  escaped_ = escaped;
  entered_envelope_ = entered_envelope;
  escaped_flux_ = escaped_flux;
  reflected_ = reflected;
  rho_floor_ = rho_floor;
  terms_ = terms;
}

}  // namespace adl::sph
