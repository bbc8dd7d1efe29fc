#include "solver/grid/banded_lu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace adl {

void BandedMatrix::resize(size_t n, int kl, int ku) {
  n_ = n;
  kl_ = kl;
  ku_ = ku;
  width_ = size_t(2 * kl + ku + 1);
  a_.assign(n_ * width_, 0.0);
}

void BandedMatrix::set_zero() { std::fill(a_.begin(), a_.end(), 0.0); }

bool BandedMatrix::solve_in_place(std::vector<double>& b) {
  const size_t kl = size_t(kl_), reach = size_t(kl_ + ku_);  // fill-in reaches col k + kl + ku
  for (size_t k = 0; k < n_; ++k) {
    const size_t last_row = std::min(n_ - 1, k + kl);
    const size_t last_col = std::min(n_ - 1, k + reach);
    size_t pivot = k;
    for (size_t r = k + 1; r <= last_row; ++r)
      if (std::abs(at(r, k)) > std::abs(at(pivot, k))) pivot = r;
    if (at(pivot, k) == 0.0 || !std::isfinite(at(pivot, k))) return false;
    if (pivot != k) {
      for (size_t c = k; c <= last_col; ++c) std::swap(at(k, c), at(pivot, c));
      std::swap(b[k], b[pivot]);
    }
    const double inv = 1.0 / at(k, k);
    for (size_t r = k + 1; r <= last_row; ++r) {
      const double f = at(r, k) * inv;
      if (f == 0.0) continue;
      at(r, k) = 0.0;
      for (size_t c = k + 1; c <= last_col; ++c) at(r, c) -= f * at(k, c);
      b[r] -= f * b[k];
    }
  }
  for (size_t k = n_; k-- > 0;) {
    const size_t last_col = std::min(n_ - 1, k + reach);
    double x = b[k];
    for (size_t c = k + 1; c <= last_col; ++c) x -= at(k, c) * b[c];
    b[k] = x / at(k, k);
  }
  return true;
}

}  // namespace adl
