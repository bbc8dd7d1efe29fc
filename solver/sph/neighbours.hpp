#pragma once
// Neighbour search in one dimension by sorted order.
// The paper finds neighbours with an octal tree (Barnes & Hut 1986). On a line a sorted array
// does the same job exactly and more cheaply: the particles within [x - r, x + r] form one
// contiguous run of the z-sorted array, found by binary search in O(log N) (or by walking out
// from a particle's own index in O(neighbours)). Particles move less than a smoothing length
// per step, so the order changes only locally and an insertion sort restores it in O(N) per
// step (O(N^2) worst case, never met with Courant-limited steps). The neighbour sets are the
// same as a tree search would return; there is no tree to build or walk.
#include <cstddef>
#include <utility>
#include <vector>

namespace adl::sph {

// Sorting permutation of z (stable insertion sort, fast for nearly sorted input). Returns
// false (and leaves perm as identity) when z is already sorted.
bool sorting_permutation(const std::vector<double>& z, std::vector<size_t>& perm);

// Half-open index range [first, last) of sorted z with |z - x| < r.
std::pair<size_t, size_t> range_within(const std::vector<double>& z_sorted, double x, double r);

// Index of the element of sorted z nearest to x.
size_t nearest_index(const std::vector<double>& z_sorted, double x);

// Visits every pair (i < j) of one sorted species closer than 2 max(h_i, h_j) exactly once,
// as f(i, j, z_i - z_j). A pair inside 2 h_i is visited from i walking right; a pair inside
// 2 h_j only is visited from j walking left. Both walks stop at the first particle beyond
// the walker's own support, so the cost is the gather neighbour count.
template <class F>
void for_each_pair(const std::vector<double>& z, const std::vector<double>& h, F&& f) {
  const size_t n = z.size();
  for (size_t i = 0; i < n; ++i) {
    const double ri = 2.0 * h[i];
    for (size_t j = i + 1; j < n && z[j] - z[i] < ri; ++j) f(i, j, z[i] - z[j]);
    for (size_t k = i; k-- > 0 && z[i] - z[k] < ri;)
      if (z[i] - z[k] >= 2.0 * h[k]) f(k, i, z[k] - z[i]);
  }
}

}  // namespace adl::sph
