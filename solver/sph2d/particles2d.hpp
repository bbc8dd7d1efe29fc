#pragma once
// Particle data of the 2D layer, structure of arrays in layer units (sph2d_config.hpp).
// Neutrals carry mass; ions carry magnetic flux Phi (B along y, so B is the ions' "density":
// B_a = sum_b Phi_b W_ab and the flux sum_b Phi_b is conserved exactly, the induction
// equation dB/dt + div(B v_i) = 0 in Lagrangian form).
#include <cstddef>
#include <vector>

namespace adl::sph2d {

struct Neutrals2d {
  std::vector<double> x, z, vx, vz, ax, az, m;
  std::vector<double> rho, h, omega, p;  // density, smoothing length, grad-h factor, pressure
  std::vector<double> gx, gz;            // gravity (part of a)
  std::vector<double> dragx, dragz;      // drag of the ions, gamma rho rho_i v_d (part of a)
  std::vector<double> vsig;              // largest signal speed over the neighbours
  size_t size() const { return x.size(); }
  void resize(size_t n) {
    for (auto* v : {&x, &z, &vx, &vz, &ax, &az, &m, &rho, &h, &omega, &p, &gx, &gz, &dragx,
                    &dragz, &vsig})
      v->assign(n, 0.0);
  }
};

struct Ions2d {
  std::vector<double> x, z, flux;          // position, flux carried (Phi)
  std::vector<double> B, h, omega;         // field (summation), smoothing length, grad-h
  std::vector<double> rho_n, rho_i;        // neutral density at the ion, eq. (2) (drift denominator)
  std::vector<double> vnx, vnz;            // neutral velocity at the ion (eq. 26, first term)
  std::vector<double> fx, fz;              // magnetic force on the ion's volume, -grad B^2 V
  std::vector<double> vdx, vdz;            // drift, eq. (24) in vector form
  std::vector<double> shepard;             // sum of the neutral volumes' kernel weights
  std::vector<double> covering;            // neutrals whose own kernel (2 h_n) reaches the ion
  std::vector<long> id;
  size_t size() const { return x.size(); }
  // f(v) for every per-ion real array (id aside)
  template <class F>
  void for_each_real(F&& f) {
    for (auto* v : {&x, &z, &flux, &B, &h, &omega, &rho_n, &rho_i, &vnx, &vnz, &fx, &fz, &vdx,
                    &vdz, &shepard, &covering})
      f(*v);
  }
  void resize(size_t n) {
    for_each_real([n](std::vector<double>& v) { v.assign(n, 0.0); });
    id.assign(n, 0);
  }
};

}  // namespace adl::sph2d
