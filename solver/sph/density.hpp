#pragma once
// SPH density by summation and the adaptive smoothing length (paper section 3).
// Gather form: rho_a = sum_b m_b W(z_a - z_b, h_a), with h_a = eta m_a / rho_a in 1D, solved
// per particle by Newton's method on f(h) = rho(h) - eta m / h (Price 2012, sec. 3.1).
// The symmetrised kernel of Hernquist & Katz (1989) is used in the pair forces (forces.hpp).
#include <cstddef>
#include <vector>

namespace adl::sph {

struct SmoothingIteration {
  int iterations = 0;         // sweeps until every particle met the tolerance
  double max_rel_change = 0;  // of h in the last sweep
  bool converged = false;
};

// z sorted; h holds the initial guess and returns the converged lengths.
SmoothingIteration density_and_smoothing_length(const std::vector<double>& z,
                                                const std::vector<double>& mass,
                                                std::vector<double>& h, std::vector<double>& rho,
                                                double eta, double tolerance = 1e-8,
                                                int max_iterations = 60);

// Summation of one species (z_src sorted) at other positions x with lengths h_x:
// out_k = sum_b m_b W(x_k - z_b, h_x,k).
void density_at(const std::vector<double>& x, const std::vector<double>& h_x,
                const std::vector<double>& z_src, const std::vector<double>& m_src,
                std::vector<double>& out);

// Smoothing length of the source species at positions x: linear interpolation of h_src in z
// (the "other species" smoothing length of each particle, paper section 3).
void interpolate_smoothing_length(const std::vector<double>& x, const std::vector<double>& z_src,
                                  const std::vector<double>& h_src, std::vector<double>& h_x);

}  // namespace adl::sph
