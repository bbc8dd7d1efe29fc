#include "solver/sph/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace adl::sph {

bool sorting_permutation(const std::vector<double>& z, std::vector<size_t>& perm) {
  perm.resize(z.size());
  std::iota(perm.begin(), perm.end(), size_t(0));
  bool moved = false;
  for (size_t i = 1; i < perm.size(); ++i) {
    const size_t p = perm[i];
    size_t k = i;
    while (k > 0 && z[perm[k - 1]] > z[p]) {
      perm[k] = perm[k - 1];
      --k;
      moved = true;
    }
    perm[k] = p;
  }
  return moved;
}

std::pair<size_t, size_t> range_within(const std::vector<double>& z, double x, double r) {
  const auto lo = std::upper_bound(z.begin(), z.end(), x - r);
  const auto hi = std::lower_bound(lo, z.end(), x + r);
  return {size_t(lo - z.begin()), size_t(hi - z.begin())};
}

size_t nearest_index(const std::vector<double>& z, double x) {
  const size_t j = size_t(std::lower_bound(z.begin(), z.end(), x) - z.begin());
  if (j == 0) return 0;
  if (j >= z.size()) return z.size() - 1;
  return (x - z[j - 1] <= z[j] - x) ? j - 1 : j;
}

}  // namespace adl::sph
