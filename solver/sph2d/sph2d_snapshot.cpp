// Exact restarts of the 2D layer: every particle array, derived fields included, the ions'
// neighbour lists and the counters, so a restored run continues bit for bit.
#include <stdexcept>
#include <string>

#include "solver/sph2d/sph2d_solver.hpp"

namespace adl::sph2d {
namespace {

template <class F>
void for_each_array(Neutrals2d& n, Ions2d& i, F&& f) {
  f("n_x", n.x), f("n_z", n.z), f("n_vx", n.vx), f("n_vz", n.vz), f("n_ax", n.ax);
  f("n_az", n.az), f("n_m", n.m), f("n_rho", n.rho), f("n_h", n.h), f("n_omega", n.omega);
  f("n_p", n.p), f("n_gx", n.gx), f("n_gz", n.gz), f("n_dragx", n.dragx);
  f("n_dragz", n.dragz), f("n_vsig", n.vsig);
  f("i_x", i.x), f("i_z", i.z), f("i_flux", i.flux), f("i_B", i.B), f("i_h", i.h);
  f("i_omega", i.omega), f("i_rho_n", i.rho_n), f("i_rho_i", i.rho_i), f("i_vnx", i.vnx);
  f("i_vnz", i.vnz), f("i_fx", i.fx), f("i_fz", i.fz), f("i_vdx", i.vdx), f("i_vdz", i.vdz);
  f("i_shepard", i.shepard), f("i_covering", i.covering);
}

template <class T>
std::vector<double> as_doubles(const std::vector<T>& v) {
  return std::vector<double>(v.begin(), v.end());
}

}  // namespace

SolverState Sph2dSolver::snapshot() const {
  SolverState st;
  st.solver = name();
  st.units = "layer units: z~, rho~, B~, t_dyn = tau t_AD (n_: neutrals, i_: ions)";
  auto& self = const_cast<Sph2dSolver&>(*this);  // for_each_array only reads here
  for_each_array(self.n_, self.i_, [&](const char* key, std::vector<double>& v) {
    st.arrays.emplace_back(key, v);
  });
  st.arrays.emplace_back("i_id", as_doubles(i_.id));
  st.arrays.emplace_back("nb_start", as_doubles(nb_start_));
  st.arrays.emplace_back("nb_count", as_doubles(nb_count_));
  st.arrays.emplace_back("nb_index", as_doubles(nb_index_));
  st.arrays.emplace_back("nb_weight", nb_weight_);
  st.scalars = {{"t_dyn", t_},
                {"steps", double(steps_)},
                {"dt_last", dt_last_},
                {"flux_initial", flux_initial_},
                {"flux_escaped", flux_escaped_},
                {"ions_escaped", double(ions_escaped_)},
                {"p_surface", p_surface_},
                {"pb_surface", pb_surface_},
                {"grid_cell", grid_cell_},
                {"particles", double(cfg_.particles)},
                {"alpha0", cfg_.alpha0}};
  return st;
}

void Sph2dSolver::restore(const SolverState& st) {
  if (st.solver != name())
    throw std::runtime_error("snapshot is of solver '" + st.solver + "', not 'sph2d'");
  if (st.scalar("particles") != double(cfg_.particles) || st.scalar("alpha0") != cfg_.alpha0)
    throw std::runtime_error("sph2d snapshot was made with another sph2d_particles or alpha0");
  // checked into locals first: a refused snapshot leaves the solver as it was
  Neutrals2d n = n_;
  Ions2d i = i_;
  for_each_array(n, i, [&](const char* key, std::vector<double>& v) { v = st.finite_array(key); });
  const size_t nn = n.x.size(), ni = i.x.size();
  for_each_array(n, i, [&](const char* key, std::vector<double>& v) {
    const size_t want = key[0] == 'n' ? nn : ni;
    if (v.size() != want)
      st.refuse(key, "has " + std::to_string(v.size()) + " values, not " + std::to_string(want));
  });
  const auto ids = st.integer_array("i_id", 0, kMaxRestoredCount, ni);
  const auto count = st.integer_array("nb_count", 0, long(nn), ni);
  const auto start = st.integer_array("nb_start", 0, kMaxRestoredCount, ni + 1);
  const auto& weight = st.finite_array("nb_weight");
  const auto index = st.integer_array("nb_index", 0, long(nn) - 1, weight.size());
  for (size_t a = 0; a < ni; ++a)
    if (size_t(start[a] + count[a]) > index.size())
      st.refuse("nb_start", "ion " + std::to_string(a) + "'s neighbours run past the list");
  const double t = st.real("t_dyn", 0.0, kMaxRestoredTime);
  const long steps = st.integer("steps", 0, kMaxRestoredCount);
  const double dt_last = st.real("dt_last", 0.0, kMaxRestoredTime);
  const double flux_initial = st.real("flux_initial", 0.0, kMaxRestoredReal);
  const double flux_escaped = st.real("flux_escaped", 0.0, kMaxRestoredReal);
  const long ions_escaped = st.integer("ions_escaped", 0, kMaxRestoredCount);
  const double p_surface = st.real("p_surface", 0.0, kMaxRestoredReal);
  const double pb_surface = st.real("pb_surface", 0.0, kMaxRestoredReal);
  const double grid_cell = st.real("grid_cell", cfg_.lx / 4096.0, cfg_.lx);
  i.id.assign(ids.begin(), ids.end());
  n_ = std::move(n);
  i_ = std::move(i);
  nb_count_.assign(count.begin(), count.end());
  nb_start_.assign(start.begin(), start.end());
  nb_index_.assign(index.begin(), index.end());
  nb_weight_ = weight;
  t_ = t;
  steps_ = steps;
  dt_last_ = dt_last;
  flux_initial_ = flux_initial;
  flux_escaped_ = flux_escaped;
  ions_escaped_ = ions_escaped;
  p_surface_ = p_surface;
  pb_surface_ = pb_surface;
  rebuild_grids(grid_cell);
}

}  // namespace adl::sph2d
