#pragma once
// Self-gravity of particles in a slab periodic in x (period lx) and isolated in z:
//   laplacian Phi = four_pi_G rho in (x, z), Phi -> (four_pi_G / 2) Sigma |z| for |z| -> inf,
// with m the particle mass per unit length in y. Particle-mesh (Hockney & Eastwood 1988,
// "Computer Simulation Using Particles", ch. 5-6):
// 1. Masses go to an nx x nz mesh of cells (centres x_i = (i + 1/2) dx, z_j = -Z + (j + 1/2) dz)
//    by triangular-shaped-cloud (TSC) assignment. TSC rather than CIC: its force is C1 in
//    the particle position and its aliasing is lower, so the SPH particles see a smooth
//    field; the stencil is 3 x 3 cells.
// 2. FFTW r2c per z-row: rho(x, z) -> rho_k(z), k = 2 pi m / lx.
// 3. Per mode, d2Phi_k/dz2 - k^2 Phi_k = four_pi_G rho_k is solved exactly for isolated z
//    with the free-space Green's function (no z-periodicity, no images):
//      Phi_k(z) = -(four_pi_G / 2k) int exp(-k|z - z'|) rho_k(z') dz'    (k > 0)
//      Phi_0(z) =  (four_pi_G / 2)  int |z - z'| rho_0(z') dz'           (k = 0, the 1D sheet)
//    with rho_k piecewise constant in each z cell and the kernel integrated exactly over the
//    cell; exp(-k|z - z'|) separates, so forward and backward recursive sums give every cell
//    in O(nz) per mode (the separable Green's function of two-point problems, cf. Greengard
//    & Rokhlin 1991, Comm. Pure Appl. Math. 44, 419). dPhi_k/dz comes from the same sums with the sign(z - z') kernel, not by
//    differencing. d/dx is the 4th-order centred difference
//    [8 (Phi_{i+1} - Phi_{i-1}) - (Phi_{i+2} - Phi_{i-2})] / (12 dx), applied per mode as
//    i [8 sin(k dx) - sin(2k dx)] / (6 dx). Unlike the spectral i k it vanishes at the
//    Nyquist mode, which removes the alternating (Gibbs) error i k leaves along the row of a
//    mass (point-mass pair force at 16 cells: 5 % with i k, 0.07 % with the difference).
// 4. FFTW c2r back to the mesh, then TSC interpolation of -grad Phi (and Phi) to the
//    particles. The mesh's gradient operator is antisymmetric and assignment equals
//    interpolation, so sum_p m_p a_p = 0 to round-off and a lone particle feels no force of its own.
// Accuracy: second order in dz (midpoint rule of the cell profiles), fourth order in dx for
// mesh densities; the TSC smoothing adds errors of order dx^2, dz^2 to the particle fields;
// the pair force is softened over ~2-4 cells. docs/layer2d.md "Self-gravity" has the
// measured errors.
#include <cstddef>
#include <memory>

namespace adl::sph2d {

struct SlabGravityConfig {
  double lx = 1.0;         // period in x; particles have x in [0, lx) (others are wrapped)
  int nx = 128, nz = 128;  // mesh cells in x and in z (each >= 4)
  double four_pi_G = 2.0;  // 2 in the tilde units (laplacian Phi = 2 rho)
  // The mesh spans |z| <= Z, Z = (1 + z_margin) max|z_p| + 1.25 dz (the TSC stencil plus a
  // quarter cell), symmetric about 0, set on every call of accelerations().
  double z_margin = 0.05;
  int threads = 1;  // OpenMP threads (results bit-identical for any count)
};

// The mesh of the last solve: cell (i, j) is element j * nx + i of the mesh arrays.
struct SlabMeshGeometry {
  double lx = 1.0, z_half = 1.0;  // x in [0, lx), z in [-z_half, z_half]
  int nx = 4, nz = 4;
  double dx() const { return lx / nx; }
  double dz() const { return 2.0 * z_half / nz; }
  double x_centre(int i) const { return (i + 0.5) * dx(); }
  double z_centre(int j) const { return -z_half + (j + 0.5) * dz(); }
};

class SlabGravity {
 public:
  // Refuses (std::invalid_argument naming the field) nx or nz < 4, lx <= 0, a non-finite
  // four_pi_G, z_margin < 0 or non-finite, threads < 1. Plans FFTW once (FFTW_ESTIMATE:
  // deterministic plans) and allocates every mesh array.
  explicit SlabGravity(const SlabGravityConfig& cfg);
  ~SlabGravity();
  SlabGravity(SlabGravity&&) noexcept;
  SlabGravity& operator=(SlabGravity&&) noexcept;
  SlabGravity(const SlabGravity&) = delete;
  SlabGravity& operator=(const SlabGravity&) = delete;

  // Accelerations -grad Phi at n particles (x, z, mass): writes ax, az (and phi if non-null).
  // A non-finite x, z or m is refused with std::runtime_error naming it (e.g. "z[12]").
  // No heap allocation; one object is not to be called from several threads at once.
  void accelerations(const double* x, const double* z, const double* m, std::size_t n,
                     double* ax, double* az, double* phi = nullptr);

  // The same fields from a density given at the cell centres (row-major, nz rows of nx;
  // row j at z = -z_half + (j + 1/2) dz) on a mesh of half-height z_half, TSC-interpolated to
  // n arbitrary points (n may be 0: the fields stay on the mesh, see mesh_gx()). Points need
  // |z| <= z_half - 1.25 dz (the stencil inside the mesh, as in accelerations()), else
  // std::out_of_range.
  void accelerations_from_mesh_density(const double* rho_cells, double z_half, const double* x,
                                       const double* z, std::size_t n, double* ax, double* az,
                                       double* phi = nullptr);

  // The half-height accelerations() uses for particles with max|z_p| = z_max (> 0; for
  // z_max = 0, all particles in the mid-plane, it takes z_max = lx / 2).
  double mesh_half_height(double z_max) const;

  const SlabGravityConfig& config() const;
  // The last solve's mesh and fields at the cell centres (nz * nx values each).
  const SlabMeshGeometry& mesh() const;
  const double* mesh_density() const;
  const double* mesh_phi() const;
  const double* mesh_gx() const;
  const double* mesh_gz() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace adl::sph2d
