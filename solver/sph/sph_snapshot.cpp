#include "solver/sph/sph_solver.hpp"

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
                             std::to_string(long(st.scalar("particles"))) +
                             " and another alpha0; set them to match");
  for_each_array(n_, i_, [&](const char* key, std::vector<double>& v) { v = st.array(key); });
  from_doubles(st.array("n_flag"), n_.flag);
  from_doubles(st.array("n_id"), n_.id);
  from_doubles(st.array("i_flag"), i_.flag);
  from_doubles(st.array("i_id"), i_.id);
  const size_t nn = n_.z.size(), ni = i_.z.size();
  bool sizes_ok = n_.flag.size() == nn && n_.id.size() == nn && i_.flag.size() == ni && i_.id.size() == ni;
  for_each_array(n_, i_, [&](const char* key, std::vector<double>& v) {
    sizes_ok = sizes_ok && v.size() == (key[0] == 'n' ? nn : ni);
    for (double x : v)
      if (!std::isfinite(x)) sizes_ok = false;
  });
  if (!sizes_ok)
    throw std::runtime_error("sph snapshot arrays have inconsistent sizes or non-finite values (corrupt file?)");
  energy_->restore(st, n_);
  const auto& bared = st.array("bared_events");
  bared_.clear();
  for (size_t k = 0; k + 4 <= bared.size(); k += 4)
    bared_.push_back({bared[k], long(bared[k + 1]), long(bared[k + 2]), bared[k + 3]});
  t_ = st.scalar("t_code");
  dt_prev_ = st.scalar("dt_prev");
  steps_ = long(st.scalar("steps"));
  relax_steps_ = long(st.scalar("relax_steps"));
  dt_first_ = st.scalar("dt_first");
  rho_c_first_ = st.scalar("rho_c_first");
  to_tilde_time_ = st.scalar("to_tilde_time");
  escaped_ = long(st.scalar("escaped"));
  entered_envelope_ = long(st.scalar("entered_envelope"));
  escaped_flux_ = st.scalar("escaped_flux");
  rho_floor_ = st.scalar("rho_floor");
  terms_.velocity = st.scalar("term_velocity");
  terms_.alfven_ion = st.scalar("term_alfven_ion");
  terms_.sound = st.scalar("term_sound");
  terms_.magnetosonic = st.scalar("term_magnetosonic");
  terms_.diffusion = st.scalar("term_diffusion");
  terms_.paper_mode = st.scalar("term_paper_mode") != 0.0;
  stepper_->restore(st);  // the implicit drift's fields
}

}  // namespace adl::sph
