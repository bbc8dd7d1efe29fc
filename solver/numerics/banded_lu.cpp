#include "solver/numerics/banded_lu.hpp"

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

bool BandedMatrix::factor() {
  const size_t kl = size_t(kl_);
  pivot_.resize(n_);
  last_.resize(n_);
  for (size_t r = 0; r < n_; ++r) {  // each row's last nonzero (at least its diagonal)
    size_t c = std::min(n_ - 1, r + size_t(ku_));
    while (c > r && at(r, c) == 0.0) --c;
    last_[r] = c;
  }
  for (size_t k = 0; k < n_; ++k) {
    const size_t last_row = std::min(n_ - 1, k + kl);
    size_t p = k;
    for (size_t r = k + 1; r <= last_row; ++r)
      if (std::abs(at(r, k)) > std::abs(at(p, k))) p = r;
    pivot_[k] = p;
    if (at(p, k) == 0.0 || !std::isfinite(at(p, k))) return false;
    if (p != k) {
      const size_t end = std::max(last_[k], last_[p]);
      for (size_t c = k; c <= end; ++c) std::swap(at(k, c), at(p, c));
      std::swap(last_[k], last_[p]);
    }
    const double inv = 1.0 / at(k, k);
    const size_t end = last_[k];
    for (size_t r = k + 1; r <= last_row; ++r) {
      double& m = at(r, k);
      if (m == 0.0) continue;
      m *= inv;  // the multiplier, kept for solve()
      for (size_t c = k + 1; c <= end; ++c) at(r, c) -= m * at(k, c);
      last_[r] = std::max(last_[r], end);
    }
  }
  return true;
}

void BandedMatrix::solve(std::vector<double>& b) const {
  const size_t kl = size_t(kl_);
  for (size_t k = 0; k < n_; ++k) {  // L y = P b
    if (pivot_[k] != k) std::swap(b[k], b[pivot_[k]]);
    const size_t last_row = std::min(n_ - 1, k + kl);
    for (size_t r = k + 1; r <= last_row; ++r) b[r] -= at(r, k) * b[k];
  }
  for (size_t k = n_; k-- > 0;) {  // U x = y
    double x = b[k];
    for (size_t c = k + 1; c <= last_[k]; ++c) x -= at(k, c) * b[c];
    b[k] = x / at(k, k);
  }
}

}  // namespace adl
