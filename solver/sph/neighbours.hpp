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

// The same ranges and bounds for a sequence of queries, found by walking from the previous
// answer instead of by binary search: O(1) amortised per query when the queries come in
// sorted order (as the particles do), correct (only slower) in any order.
class SortedWalker {
 public:
  explicit SortedWalker(const std::vector<double>& z_sorted) : z_(z_sorted) {}
  // as range_within(z_sorted, x, r)
  std::pair<size_t, size_t> range_within(double x, double r) {
    const size_t n = z_.size();
    const double a = x - r, b = x + r;
    while (lo_ > 0 && z_[lo_ - 1] > a) --lo_;
    while (lo_ < n && z_[lo_] <= a) ++lo_;
    if (hi_ < lo_) hi_ = lo_;
    while (hi_ > lo_ && z_[hi_ - 1] >= b) --hi_;
    while (hi_ < n && z_[hi_] < b) ++hi_;
    return {lo_, hi_};
  }
  // first index with z >= x (std::lower_bound)
  size_t lower_bound(double x) {
    const size_t n = z_.size();
    while (at_ > 0 && z_[at_ - 1] >= x) --at_;
    while (at_ < n && z_[at_] < x) ++at_;
    return at_;
  }
  // as nearest_index(z_sorted, x)
  size_t nearest(double x) {
    const size_t j = lower_bound(x);
    if (j == 0) return 0;
    if (j >= z_.size()) return z_.size() - 1;
    return (x - z_[j - 1] <= z_[j] - x) ? j - 1 : j;
  }

 private:
  const std::vector<double>& z_;
  size_t lo_ = 0, hi_ = 0, at_ = 0;
};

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
