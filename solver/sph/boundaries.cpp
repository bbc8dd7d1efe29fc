#include "solver/sph/boundaries.hpp"

#include "solver/sph/kernel.hpp"
#include "solver/sph/neighbours.hpp"
#include "solver/sph/particles.hpp"

namespace adl::sph {

bool extrapolate_from_cloud(const std::vector<double>& z, const std::vector<std::uint8_t>& flag,
                            std::vector<double>& f, int order) {
  const size_t n = z.size();
  // the two outermost cloud particles on each side
  size_t lo[2] = {n, n}, hi[2] = {n, n};
  for (size_t k = 0, found = 0; k < n && found < 2; ++k)
    if (is_cloud(flag[k])) lo[found++] = k;
  for (size_t k = n, found = 0; k-- > 0 && found < 2;)
    if (is_cloud(flag[k])) hi[found++] = k;
  bool ok = true;
  for (size_t k = 0; k < n; ++k) {
    if (is_cloud(flag[k])) continue;
    const size_t* pair = z[k] < 0.0 ? lo : hi;  // [outermost, next inward]
    if (pair[0] == n || pair[1] == n || z[pair[0]] == z[pair[1]]) {
      ok = false;
      continue;
    }
    const double slope =
        order == 0 ? 0.0 : (f[pair[0]] - f[pair[1]]) / (z[pair[0]] - z[pair[1]]);
    f[k] = f[pair[0]] + slope * (z[k] - z[pair[0]]);
  }
  return ok;
}

EdgeEvents classify_edge_ions(const std::vector<double>& z_ions,
                              const std::vector<double>& h_cross,
                              const std::vector<double>& z_neutrals,
                              const std::vector<std::uint8_t>& neutral_flag,
                              bool escape_beyond_edge, std::vector<std::uint8_t>& ion_flag) {
  EdgeEvents ev;
  double z_lo = 0.0, z_hi = 0.0;  // outermost cloud neutrals
  for (size_t k = 0; k < z_neutrals.size(); ++k)
    if (is_cloud(neutral_flag[k])) {
      z_lo = z_neutrals[k];
      break;
    }
  for (size_t k = z_neutrals.size(); k-- > 0;)
    if (is_cloud(neutral_flag[k])) {
      z_hi = z_neutrals[k];
      break;
    }
  SortedWalker walk(z_neutrals);
  for (size_t a = 0; a < z_ions.size(); ++a) {
    if (ion_flag[a] == std::uint8_t(Flag::Boundary) || ion_flag[a] == std::uint8_t(Flag::Bared))
      continue;
    const auto [lo, hi] = walk.range_within(z_ions[a], kKernelSupport * h_cross[a]);
    const bool beyond = z_ions[a] < z_lo || z_ions[a] > z_hi;
    if (lo == hi || (escape_beyond_edge && beyond)) {
      ion_flag[a] = std::uint8_t(Flag::Bared);
      ev.bared.push_back(a);
    } else if (is_cloud(ion_flag[a]) && beyond) {
      ion_flag[a] = std::uint8_t(Flag::Envelope);
      ++ev.envelope;
    }
  }
  return ev;
}

}  // namespace adl::sph
