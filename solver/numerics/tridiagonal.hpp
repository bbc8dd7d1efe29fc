#pragma once
// Tridiagonal systems by the Thomas algorithm (no pivoting: for diagonally dominant
// matrices, such as the Jacobian of an implicit diffusion step).
#include <cstddef>
#include <vector>

namespace adl {

// Solves lower[i] x[i-1] + diag[i] x[i] + upper[i] x[i+1] = rhs[i] in place (x returned in
// rhs); work is scratch of the same size.
void solve_tridiagonal(const std::vector<double>& lower, const std::vector<double>& diag,
                       const std::vector<double>& upper, std::vector<double>& rhs,
                       std::vector<double>& work);

}  // namespace adl
