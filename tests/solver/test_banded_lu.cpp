// The band solver of the grid solver's Newton systems against dense elimination.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "solver/numerics/banded_lu.hpp"

using namespace adl;

namespace {
// Dense Gaussian elimination with partial pivoting (reference).
std::vector<double> dense_solve(std::vector<std::vector<double>> A, std::vector<double> b) {
  const size_t n = b.size();
  for (size_t k = 0; k < n; ++k) {
    size_t p = k;
    for (size_t r = k + 1; r < n; ++r)
      if (std::abs(A[r][k]) > std::abs(A[p][k])) p = r;
    std::swap(A[k], A[p]);
    std::swap(b[k], b[p]);
    for (size_t r = k + 1; r < n; ++r) {
      const double f = A[r][k] / A[k][k];
      for (size_t c = k; c < n; ++c) A[r][c] -= f * A[k][c];
      b[r] -= f * b[k];
    }
  }
  for (size_t k = n; k-- > 0;) {
    for (size_t c = k + 1; c < n; ++c) b[k] -= A[k][c] * b[c];
    b[k] /= A[k][k];
  }
  return b;
}

void check_random_band(size_t n, int kl, int ku, bool zero_diagonal, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<std::vector<double>> dense(n, std::vector<double>(n, 0.0));
  BandedMatrix band;
  band.resize(n, kl, ku);
  for (size_t r = 0; r < n; ++r)
    for (size_t c = (r >= size_t(kl) ? r - kl : 0); c <= std::min(n - 1, r + ku); ++c) {
      const double v = (zero_diagonal && r == c) ? 0.0 : u(gen);
      dense[r][c] = v;
      band.at(r, c) = v;
    }
  std::vector<double> b(n);
  for (auto& x : b) x = u(gen);
  const std::vector<double> expected = dense_solve(dense, b);
  ASSERT_TRUE(band.solve_in_place(b));
  for (size_t i = 0; i < n; ++i) EXPECT_NEAR(b[i], expected[i], 1e-9 * (1 + std::abs(expected[i])));
}
}  // namespace

TEST(BandedMatrix, MatchesDenseEliminationOnRandomBands) {
  check_random_band(40, 3, 3, false, 1);
  check_random_band(57, 2, 1, false, 2);
  check_random_band(30, 1, 4, false, 3);
}

TEST(BandedMatrix, PivotsPastAZeroDiagonal) {
  // Without row exchanges the elimination would divide by zero at the first row.
  check_random_band(25, 3, 3, true, 4);
}

TEST(BandedMatrix, ReportsASingularMatrix) {
  // Identity with its middle row zeroed: no pivot exists for column 2.
  BandedMatrix band;
  band.resize(5, 1, 1);
  for (size_t i = 0; i < 5; ++i)
    if (i != 2) band.at(i, i) = 1.0;
  std::vector<double> b(5, 1.0);
  EXPECT_FALSE(band.solve_in_place(b));
}
