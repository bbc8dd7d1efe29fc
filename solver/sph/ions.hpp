#pragma once
// The ion fluid of the two-fluid SPH (paper section 3): ionisation law eq. (2), ion masses
// eq. (22), drift velocity eqs. (24) / (23), ion velocity eq. (26), the drift at the neutrals
// by Neville's polynomial interpolation, and the frozen-in field. Code units, mu0 = 1.
#include <cstddef>
#include <cmath>
#include <vector>

#include "solver/numerics/interpolation.hpp"
#include "solver/physics/layer.hpp"
#include "solver/sph/forces.hpp"

namespace adl::sph {

// Eq. (2), the ion density law (stated once, in physics/layer.hpp; code units here).
using layer::ion_density;

// Frozen-in field. Each ion carries a fixed flux Phi_a, and B_a = Phi_a n_a with the ion
// number density n_a = sum_b W(z_a - z_b, h_a), h_a = eta / n_a. This is the induction
// equation dB/dt = -B dv_i/dz (field frozen into the ions, physics.md eq. 4) in summation
// form, exactly as density summation is the continuity equation in SPH: the total flux
// sum_a Phi_a = int B dz is conserved to round-off while no ion leaves.
// (z sorted; h holds the guess and returns the converged lengths.)
int frozen_field(const std::vector<double>& z, const std::vector<double>& flux,
                 std::vector<double>& h, std::vector<double>& number, std::vector<double>& B,
                 double eta, double tolerance);

// Eq. (22): m_a <- m_a rho_i,a(new) / rho_i,a(old), rho_i(old) the summation density of the
// ions with their current masses, rho_i(new) eq. (2): afterwards the summation law for the ion
// density holds again (to the smoothing error). rho_sum returns the old summation density.
void update_ion_masses(const std::vector<double>& z, const std::vector<double>& h,
                       const std::vector<double>& rho_i, std::vector<double>& mass,
                       std::vector<double>& rho_sum);

// Eq. (26), first term, and the neutral density at the ions, in one pass over the neutral
// neighbours: rho_out as density_at (density.hpp); v_out = sum_beta m_beta / rho_beta v_beta W
// divided by the Shepard sum sum_beta m_beta / rho_beta W (exact for a uniform velocity, also
// at the edges where the neighbour set is one-sided).
void neutral_density_and_velocity_at(const std::vector<double>& x, const std::vector<double>& h_x,
                                     const std::vector<double>& z_n, const std::vector<double>& m_n,
                                     const std::vector<double>& rho_n,
                                     const std::vector<double>& v_n, std::vector<double>& rho_out,
                                     std::vector<double>& v_out);

enum class DriftFormula { Eq24, Eq23 };

struct DriftInputs {
  double gamma_ad = 0;  // code units
  double mu0 = 1.0;
  DriftFormula formula = DriftFormula::Eq24;
  Viscosity viscosity;  // ion artificial viscosity Pi_ab
  double signal_speed = 0;  // c in Pi_ab (the neutral sound speed)
  // Divide the field sum by sum_b m_b/rho_i,b (z_b - z_a) dW_ab/dz_a, the SPH estimate of
  // dz/dz (first-order consistent gradient, Bonet & Lok 1999; Price 2012 sec. 2.6): exact for a
  // linear B^2, also at a free edge where the plain sum is one-sided (half the gradient) and
  // in the interior where the lattice error of M4 at h = 1.2 spacing is +2%.
  bool gradient_correction = false;
};

// Drift velocity of every ion (z sorted), symmetrised kernel gradient:
//  eq. (24): v_d,a = 1/(gamma rho_n,a) [ -1/(2 mu0 rho_i,a) sum_b m_b/rho_i,b (B_b^2 - B_a^2) dW_ab/dz_a
//                                        - rho_i,a sum_b m_b/rho_i,b Pi_ab dW_ab/dz_a ]
//  eq. (23): v_d,a = 1/(gamma rho_n,a) [ -1/(mu0 rho_i,a) sum_b m_b/rho_i,b B_b B_a dW_ab/dz_a
//                                        - sum_b m_b Pi_ab dW_ab/dz_a ]   (Hosking & Whitworth 2004)
// Pi_ab uses the ion velocities v (of the previous step: the ions carry no inertia).
void drift_velocity(const std::vector<double>& z, const std::vector<double>& h,
                    const std::vector<double>& mass, const std::vector<double>& rho_i,
                    const std::vector<double>& B, const std::vector<double>& v,
                    const std::vector<double>& rho_n, const DriftInputs& in,
                    std::vector<double>& vd);

// Value of an ion field at the neutral positions: the polynomial through the `points` ions
// nearest to each neutral (z_ions sorted): lagrange4 for 4 points, Neville otherwise.
void interpolate_from_nearest(const std::vector<double>& x, const std::vector<double>& z_ions,
                              const std::vector<double>& f_ions, int points,
                              std::vector<double>& out);

}  // namespace adl::sph
