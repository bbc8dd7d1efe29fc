#include "solver/numerics/tridiagonal.hpp"

namespace adl {
using std::size_t;

// Eigen has no banded LU; its SparseLU (natural ordering, pattern analysed once) on the fd
// solver's tridiagonal system was about 5x slower per time step at 1000 points
// (docs/benchmarks.md).
void solve_tridiagonal(const std::vector<double>& lower, const std::vector<double>& diag,
                       const std::vector<double>& upper, std::vector<double>& rhs,
                       std::vector<double>& work) {
  const size_t n = diag.size();
  double beta = diag[0];
  rhs[0] /= beta;
  for (size_t i = 1; i < n; ++i) {
    work[i] = upper[i - 1] / beta;
    beta = diag[i] - lower[i] * work[i];
    rhs[i] = (rhs[i] - lower[i] * rhs[i - 1]) / beta;
  }
  for (size_t i = n - 1; i-- > 0;) rhs[i] -= work[i + 1] * rhs[i + 1];
}

}  // namespace adl
