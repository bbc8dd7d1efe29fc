#pragma once
// A square band matrix (kl sub-, ku super-diagonals) and its solution by Gaussian
// elimination with partial pivoting; rows keep room for the kl extra super-diagonals
// that pivoting fills in (as LAPACK's dgbtrf/dgbtrs do). Each row's last nonzero column is
// tracked through the elimination, so a band wider than the rows' actual extent costs only
// the extent. Used for the Newton systems of the dynamic grid solver (unknowns B/rho at
// nodes, z at faces interleave into a band of half-width 3) and for the SPH's implicit drift
// (solver/sph/implicit_drift.hpp, half-width ~12). Eigen stores band matrices
// (Eigen::internal::BandMatrix) but has no band factorisation; its SparseLU would work but
// refactors a general pattern.
#include <cstddef>
#include <vector>

namespace adl {

class BandedMatrix {
 public:
  void resize(size_t n, int kl, int ku);
  void set_zero();
  size_t size() const { return n_; }
  int lower_bandwidth() const { return kl_; }
  int upper_bandwidth() const { return ku_; }
  // Entry (row, col); col must lie in [row - kl, row + ku] (the band).
  double& at(size_t row, size_t col) { return a_[row * width_ + (col + kl_ - row)]; }
  double at(size_t row, size_t col) const { return a_[row * width_ + (col + kl_ - row)]; }
  // LU factors in place (the multipliers below the diagonal, the row interchanges kept).
  // Returns false if A is singular to working precision.
  bool factor();
  // Solves A x = b in place with the factors of the last factor().
  void solve(std::vector<double>& b) const;
  // factor() then solve(b); A is overwritten by its factors.
  bool solve_in_place(std::vector<double>& b) { return factor() && (solve(b), true); }

 private:
  size_t n_ = 0;
  int kl_ = 0, ku_ = 0;
  size_t width_ = 0;           // 2 kl + ku + 1 columns per row
  std::vector<double> a_;
  std::vector<size_t> pivot_;  // row interchanged with row k at step k
  std::vector<size_t> last_;   // last nonzero column of each row (of U after factor())
};

}  // namespace adl
