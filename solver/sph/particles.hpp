#pragma once
// Particle sets of the two-fluid SPH (paper section 3), structure of arrays: each field a
// contiguous std::vector<double>, all of one species' arrays in the same (z-sorted) order.
// Code units ([l] = 200 AU, [t] = 1e3 yr, G = mu0 = 1) throughout.
#include <cstddef>
#include <array>
#include <cstdint>
#include <vector>

namespace adl::sph {

// What a particle is. Boundary particles (4h beyond each edge of the cloud, paper section 3)
// and bared ions (ions left with no neutral neighbour) take part in the neighbour sums but
// get their rates by linear extrapolation from the inner (cloud) particles.
enum class Flag : std::uint8_t { Cloud = 0, Boundary = 1, Bared = 2, Envelope = 3 };
// Envelope: an ion that drifted beyond the outermost cloud neutral; it keeps its flux and is
// frozen into the boundary neutrals (no drift), as the eps' term freezes the real envelope.

inline bool is_cloud(std::uint8_t f) { return f == std::uint8_t(Flag::Cloud); }

struct Neutrals {
  std::vector<double> z, v, v_half, mass, h, rho;  // state (v_half: leapfrog) and density
  std::vector<double> acc;                 // total acceleration
  std::vector<double> acc_pressure;        // pressure + artificial viscosity
  std::vector<double> acc_drag;            // gamma_AD rho_i v_d (the Lorentz force)
  std::vector<double> acc_gravity;         // eq. (25)
  std::vector<double> sigma;               // surface density mid-plane .. particle
  std::vector<double> vd;                  // drift velocity interpolated from the ions
  std::vector<double> rho_i;               // ion density, eq. (2)
  std::vector<double> B;                   // field interpolated from the ions (output)
  std::vector<double> u;                   // specific internal energy (energy equation on)
  std::vector<double> dudt;                // its adiabatic rate, pressure_energy_rates
  std::vector<std::uint8_t> flag;
  std::vector<long> id;
  size_t size() const { return z.size(); }
  void resize(size_t n);
  // Applies the permutation (new position k holds old particle perm[k]) to every array.
  void permute(const std::vector<size_t>& perm, std::vector<double>& scratch);
};

struct Ions {
  std::vector<double> z, v, v_prev;        // position, velocity eq. (26), previous velocity
  std::vector<double> mass;                // ion mass, updated by eq. (22)
  std::vector<double> h;                   // same-species smoothing length
  std::vector<double> number;              // ion number density by summation, sum_b W_ab
  std::vector<double> flux;                // frozen flux per ion Phi_a (B_a = Phi_a n_a)
  std::vector<double> B;
  std::vector<double> h_cross;             // smoothing length for the neutral neighbours
  std::vector<double> rho_n;               // neutral density at the ion
  std::vector<double> rho_i;               // ion density, eq. (2)
  std::vector<double> rho_sum;             // ion density by summation (before eq. 22)
  std::vector<double> v_neutral;           // neutral velocity at the ion, eq. (26) first term
  std::vector<double> vd;                  // drift velocity, eq. (24) or (23)
  std::vector<double> dz_prev;             // last step's displacement (implicit mode, BDF2)
  std::vector<std::uint8_t> flag;
  std::vector<long> id;
  size_t size() const { return z.size(); }
  // every per-ion array of doubles (flag and id aside), for the bulk operations below
  std::array<std::vector<double>*, 15> fields() {
    return {&z,       &v,     &v_prev, &mass,    &h,         &number, &flux,   &B,
            &h_cross, &rho_n, &rho_i,  &rho_sum, &v_neutral, &vd,     &dz_prev};
  }
  void resize(size_t n);
  void permute(const std::vector<size_t>& perm, std::vector<double>& scratch);
  // Keeps the particles with keep[k] != 0, in order (no reallocation).
  void keep_only(const std::vector<char>& keep);
  // out := this with `below` empty slots (flag Boundary) before and `above` after.
  void padded(size_t below, size_t above, Ions& out) const;
};

}  // namespace adl::sph
