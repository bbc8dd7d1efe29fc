// Particle-mesh self-gravity of a slab periodic in x, isolated in z (slab_gravity.hpp has
// the method and its references).
#include "solver/sph2d/slab_gravity.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace adl::sph2d {
namespace {

using Complex = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

// FFTW's planner (and plan destruction) is not thread-safe; execution is.
std::mutex& fftw_planner_mutex() {
  static std::mutex m;
  return m;
}

struct FftwFree {
  void operator()(void* p) const { fftw_free(p); }
};
using RealBuffer = std::unique_ptr<double[], FftwFree>;
using ComplexBuffer = std::unique_ptr<Complex[], FftwFree>;

RealBuffer real_buffer(std::size_t n) {
  double* p = fftw_alloc_real(n);
  if (!p) throw std::bad_alloc();
  std::fill(p, p + n, 0.0);
  return RealBuffer(p);
}

// std::complex<double> has fftw_complex's layout (FFTW manual, "Complex numbers").
ComplexBuffer complex_buffer(std::size_t n) {
  auto* p = reinterpret_cast<Complex*>(fftw_alloc_complex(n));
  if (!p) throw std::bad_alloc();
  std::fill(p, p + n, Complex(0.0, 0.0));
  return ComplexBuffer(p);
}

fftw_complex* as_fftw(Complex* p) { return reinterpret_cast<fftw_complex*>(p); }

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw std::invalid_argument(std::string("SlabGravityConfig.") + field + ": " + what);
}

std::string particle_name(const char* array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

// TSC (Hockney & Eastwood 1988, eq. 5-139) in one direction: u is the position in cell
// units measured from the first cell centre; the stencil is cells c - 1, c, c + 1.
struct TscWeights {
  int centre;
  double w[3];
};

inline TscWeights tsc(double u) {
  TscWeights t;
  t.centre = int(std::floor(u + 0.5));
  const double d = u - t.centre;  // in [-1/2, 1/2)
  t.w[0] = 0.5 * (0.5 - d) * (0.5 - d);
  t.w[1] = 0.75 - d * d;
  t.w[2] = 0.5 * (0.5 + d) * (0.5 + d);
  return t;
}

inline int wrap(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

}  // namespace

struct SlabGravity::Impl {
  SlabGravityConfig cfg;
  SlabMeshGeometry mesh;
  int modes = 0;                             // nx / 2 + 1 Fourier modes in x
  RealBuffer rho, phi, gx, gz;               // nz * nx, row-major
  RealBuffer packed;                         // (gx, gz, phi) per cell: one cache line per stencil row
  ComplexBuffer rho_k, phi_k, gx_k, gz_k;    // nz * modes
  ComplexBuffer left_sum;                    // the forward recursion's sums, nz * modes
  std::vector<Complex> right_sum;            // the backward recursion's running sums, modes
  std::vector<double> decay, link, self;     // per mode: exp(-k dz), cell coupling, cell self term
  std::vector<double> wave_x;                // per mode: d/dx = i wave_x (the x difference)
  std::vector<Complex> left_mass, left_moment;  // k = 0: mass and first moment below a cell
  fftw_plan forward = nullptr, backward = nullptr;

  explicit Impl(const SlabGravityConfig& c) : cfg(c) {
    require(std::isfinite(c.lx) && c.lx > 0.0, "lx", "must be finite and > 0");
    require(c.nx >= 4, "nx", "must be >= 4");
    require(c.nz >= 4, "nz", "must be >= 4");
    require(std::isfinite(c.four_pi_G), "four_pi_G", "must be finite");
    require(std::isfinite(c.z_margin) && c.z_margin >= 0.0, "z_margin", "must be finite and >= 0");
    require(c.threads >= 1, "threads", "must be >= 1");
    mesh.lx = c.lx;
    mesh.nx = c.nx;
    mesh.nz = c.nz;
    modes = c.nx / 2 + 1;
    const std::size_t cells = std::size_t(c.nx) * c.nz, spectrum = std::size_t(modes) * c.nz;
    rho = real_buffer(cells);
    phi = real_buffer(cells);
    gx = real_buffer(cells);
    gz = real_buffer(cells);
    packed = real_buffer(3 * cells);
    rho_k = complex_buffer(spectrum);
    phi_k = complex_buffer(spectrum);
    gx_k = complex_buffer(spectrum);
    gz_k = complex_buffer(spectrum);
    left_sum = complex_buffer(spectrum);
    right_sum.assign(modes, Complex(0.0, 0.0));
    decay.assign(modes, 0.0);
    link.assign(modes, 0.0);
    self.assign(modes, 0.0);
    wave_x.assign(modes, 0.0);
    const double dx = c.lx / c.nx;
    for (int m = 0; m < modes; ++m) {  // the 4th-order centred difference in Fourier space
      const double k = 2.0 * kPi * m / c.lx;
      wave_x[m] = (8.0 * std::sin(k * dx) - std::sin(2.0 * k * dx)) / (6.0 * dx);
    }
    left_mass.assign(c.nz, Complex(0.0, 0.0));
    left_moment.assign(c.nz, Complex(0.0, 0.0));
    // One transform along x per z-row, all rows in one plan. The backward plan runs on
    // phi_k, gx_k and gz_k in turn (fftw_execute_dft_c2r: same sizes, strides, alignment).
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    int n[1] = {c.nx};
    forward = fftw_plan_many_dft_r2c(1, n, c.nz, rho.get(), nullptr, 1, c.nx, as_fftw(rho_k.get()),
                                     nullptr, 1, modes, FFTW_ESTIMATE);
    backward = fftw_plan_many_dft_c2r(1, n, c.nz, as_fftw(phi_k.get()), nullptr, 1, modes,
                                      phi.get(), nullptr, 1, c.nx, FFTW_ESTIMATE);
    if (!forward || !backward) {
      destroy_plans();
      throw std::runtime_error("SlabGravity: FFTW could not plan the transforms");
    }
  }

  ~Impl() {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    destroy_plans();
  }

  void destroy_plans() {
    if (forward) fftw_destroy_plan(forward);
    if (backward) fftw_destroy_plan(backward);
    forward = backward = nullptr;
  }

  double half_height(double z_max) const {
    // Z = (1 + margin) z_max + 1.25 dz with dz = 2 Z / nz: then every particle's TSC stencil
    // (its cell and both neighbours) lies inside the mesh with a quarter cell to spare.
    const double z_eff = z_max > 0.0 ? z_max : 0.5 * cfg.lx;
    return (1.0 + cfg.z_margin) * z_eff / (1.0 - 2.5 / cfg.nz);
  }

  void set_mesh(double z_half) { mesh.z_half = z_half; }

  // Mass assignment (serial: the scatter's sums keep the particle order).
  void assign(const double* x, const double* z, const double* m, std::size_t n) {
    const int nx = cfg.nx;
    const double dx = mesh.dx(), dz = mesh.dz();
    const double inv_cell = 1.0 / (dx * dz);
    std::fill(rho.get(), rho.get() + std::size_t(nx) * cfg.nz, 0.0);
    for (std::size_t p = 0; p < n; ++p) {
      const double xw = x[p] - cfg.lx * std::floor(x[p] / cfg.lx);
      const TscWeights tx = tsc(xw / dx - 0.5);
      const TscWeights tz = tsc((z[p] + mesh.z_half) / dz - 0.5);
      const int ix[3] = {wrap(tx.centre - 1, nx), wrap(tx.centre, nx), wrap(tx.centre + 1, nx)};
      const double mass = m[p] * inv_cell;
      for (int b = 0; b < 3; ++b) {
        double* row = rho.get() + std::size_t(tz.centre - 1 + b) * nx;
        const double mz = mass * tz.w[b];
        for (int a = 0; a < 3; ++a) row[ix[a]] += mz * tx.w[a];
      }
    }
  }

  // The per-mode coefficients of the cell-integrated Green's function for the current dz:
  //   int_cell j exp(-k|z_i - z'|) dz' = exp(-k(|i - j| - 1/2) dz) (1 - exp(-k dz)) / k  (j != i)
  //                                    = 2 (1 - exp(-k dz / 2)) / k                      (j == i)
  void mode_coefficients() {
    const double dz = mesh.dz();
    for (int m = 1; m < modes; ++m) {
      const double k = 2.0 * kPi * m / cfg.lx;
      decay[m] = std::exp(-k * dz);
      link[m] = std::exp(-0.5 * k * dz) * -std::expm1(-k * dz) / k;
      self[m] = -2.0 * std::expm1(-0.5 * k * dz) / k;
    }
  }

  // Modes [begin, end) with k > 0: Phi_k at cell i is
  //   -(c / 2k) [self rho_i + link (L_i + R_i)],  L_i = sum_{j<i} q^(i-j-1) rho_j,
  //   R_i = sum_{j>i} q^(j-i-1) rho_j, q = exp(-k dz),
  // and dPhi_k/dz = (c / 2) link (L_i - R_i) (the sign(z - z') kernel; the cell's own
  // contribution vanishes by symmetry); g_x = -i wave_x Phi_k. Outputs carry the 1/nx of
  // the inverse DFT.
  void solve_modes(int begin, int end) {
    const int nz = cfg.nz;
    const double c = cfg.four_pi_G, norm = 1.0 / cfg.nx;
    for (int m = begin; m < end; ++m) right_sum[m] = Complex(0.0, 0.0);
    Complex* running = right_sum.data();
    // forward: left_sum(j) = L_j, L_{j+1} = q L_j + rho_j
    for (int m = begin; m < end; ++m) left_sum[m] = Complex(0.0, 0.0);
    for (int j = 1; j < nz; ++j) {
      const Complex* below = left_sum.get() + std::size_t(j - 1) * modes;
      const Complex* rho_below = rho_k.get() + std::size_t(j - 1) * modes;
      Complex* here = left_sum.get() + std::size_t(j) * modes;
      for (int m = begin; m < end; ++m) here[m] = decay[m] * below[m] + rho_below[m];
    }
    // backward: R_{j-1} = q R_j + rho_j, combined with L_j into the outputs
    for (int j = nz - 1; j >= 0; --j) {
      const std::size_t row = std::size_t(j) * modes;
      const Complex* r = rho_k.get() + row;
      const Complex* left = left_sum.get() + row;
      Complex *ph = phi_k.get() + row, *fx = gx_k.get() + row, *fz = gz_k.get() + row;
      for (int m = begin; m < end; ++m) {
        const double k = 2.0 * kPi * m / cfg.lx;
        const Complex potential = (-0.5 * c / k * norm) * (self[m] * r[m] + link[m] * (left[m] + running[m]));
        ph[m] = potential;
        fz[m] = (-0.5 * c * norm * link[m]) * (left[m] - running[m]);
        fx[m] = Complex(wave_x[m] * potential.imag(), -wave_x[m] * potential.real());
        running[m] = decay[m] * running[m] + r[m];
      }
    }
  }

  // k = 0, the x-averaged sheet: Phi_0(z_i) = (c/2) [sum_{j != i} |z_i - z_j| rho_j dz
  // + rho_i dz^2 / 4] and dPhi_0/dz = (c/2) (mass below - mass above), exact for the
  // piecewise-constant profile. The moments are accumulated cell by cell (no cancellation):
  //   T_{i+1} = T_i + dz M_{i+1},  M_{i+1} = M_i + rho_i dz.
  void solve_mean_mode() {
    const int nz = cfg.nz;
    const double c = cfg.four_pi_G, norm = 1.0 / cfg.nx, dz = mesh.dz();
    Complex mass(0.0, 0.0), moment(0.0, 0.0);
    for (int j = 0; j < nz; ++j) {
      left_mass[j] = mass;
      left_moment[j] = moment;
      mass += rho_k[std::size_t(j) * modes] * dz;
      moment += dz * mass;
    }
    mass = moment = Complex(0.0, 0.0);
    for (int j = nz - 1; j >= 0; --j) {
      const std::size_t at = std::size_t(j) * modes;
      const Complex r = rho_k[at];
      phi_k[at] = (0.5 * c * norm) * (left_moment[j] + moment + r * (0.25 * dz * dz));
      gz_k[at] = (-0.5 * c * norm) * (left_mass[j] - mass);
      gx_k[at] = Complex(0.0, 0.0);
      mass += r * dz;
      moment += dz * mass;
    }
  }

  // rho (on the mesh) -> phi, gx, gz (on the mesh)
  void solve() {
    fftw_execute(forward);
    mode_coefficients();
    solve_mean_mode();
    const int threads = cfg.threads;
    const int chunk = (modes - 1 + threads - 1) / threads;
#ifdef ADL_HAVE_OPENMP
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
#endif
    for (int t = 0; t < threads; ++t) {
      const int begin = 1 + t * chunk, end = std::min(modes, begin + chunk);
      if (begin < end) solve_modes(begin, end);
    }
    fftw_execute_dft_c2r(backward, as_fftw(phi_k.get()), phi.get());
    fftw_execute_dft_c2r(backward, as_fftw(gx_k.get()), gx.get());
    fftw_execute_dft_c2r(backward, as_fftw(gz_k.get()), gz.get());
    const std::size_t cells = std::size_t(cfg.nx) * cfg.nz;
    double* out = packed.get();
    for (std::size_t c = 0; c < cells; ++c) {
      out[3 * c] = gx[c];
      out[3 * c + 1] = gz[c];
      out[3 * c + 2] = phi[c];
    }
  }

  // TSC interpolation of the mesh fields to the points (the assignment's weights), a
  // gather per point, so any thread count gives the same bits.
  void interpolate(const double* x, const double* z, std::size_t n, double* ax, double* az,
                   double* potential) const {
    const int nx = cfg.nx;
    const double dx = mesh.dx(), dz = mesh.dz();
    const long count = long(n);
#ifdef ADL_HAVE_OPENMP
#pragma omp parallel for schedule(static) num_threads(cfg.threads) if (cfg.threads > 1)
#endif
    for (long p = 0; p < count; ++p) {
      const double xw = x[p] - cfg.lx * std::floor(x[p] / cfg.lx);
      const TscWeights tx = tsc(xw / dx - 0.5);
      const TscWeights tz = tsc((z[p] + mesh.z_half) / dz - 0.5);
      const int ix[3] = {wrap(tx.centre - 1, nx), wrap(tx.centre, nx), wrap(tx.centre + 1, nx)};
      double sx = 0.0, sz = 0.0, sp = 0.0;
      for (int b = 0; b < 3; ++b) {
        const std::size_t row = std::size_t(tz.centre - 1 + b) * nx;
        double rx = 0.0, rz = 0.0, rp = 0.0;
        for (int a = 0; a < 3; ++a) {
          const double* f = packed.get() + 3 * (row + ix[a]);
          rx += tx.w[a] * f[0];
          rz += tx.w[a] * f[1];
          rp += tx.w[a] * f[2];
        }
        sx += tz.w[b] * rx;
        sz += tz.w[b] * rz;
        sp += tz.w[b] * rp;
      }
      ax[p] = sx;
      az[p] = sz;
      if (potential) potential[p] = sp;
    }
  }
};

SlabGravity::SlabGravity(const SlabGravityConfig& cfg) : impl_(std::make_unique<Impl>(cfg)) {}
SlabGravity::~SlabGravity() = default;
SlabGravity::SlabGravity(SlabGravity&&) noexcept = default;
SlabGravity& SlabGravity::operator=(SlabGravity&&) noexcept = default;

void SlabGravity::accelerations(const double* x, const double* z, const double* m, std::size_t n,
                                double* ax, double* az, double* phi) {
  Impl& g = *impl_;
  double z_max = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    if (!std::isfinite(x[p]))
      throw std::runtime_error("SlabGravity: non-finite particle position " + particle_name("x", p));
    if (!std::isfinite(z[p]))
      throw std::runtime_error("SlabGravity: non-finite particle position " + particle_name("z", p));
    if (!std::isfinite(m[p]))
      throw std::runtime_error("SlabGravity: non-finite particle mass " + particle_name("m", p));
    z_max = std::max(z_max, std::abs(z[p]));
  }
  g.set_mesh(g.half_height(z_max));
  g.assign(x, z, m, n);
  g.solve();
  g.interpolate(x, z, n, ax, az, phi);
}

void SlabGravity::accelerations_from_mesh_density(const double* rho_cells, double z_half,
                                                  const double* x, const double* z, std::size_t n,
                                                  double* ax, double* az, double* phi) {
  Impl& g = *impl_;
  if (!(std::isfinite(z_half) && z_half > 0.0))
    throw std::invalid_argument("SlabGravity: z_half must be finite and > 0");
  const double reach = z_half * (1.0 - 2.5 / g.cfg.nz);  // z_half - 1.25 dz: the stencil inside
  for (std::size_t p = 0; p < n; ++p) {
    if (!std::isfinite(x[p]))
      throw std::runtime_error("SlabGravity: non-finite point position " + particle_name("x", p));
    if (!std::isfinite(z[p]))
      throw std::runtime_error("SlabGravity: non-finite point position " + particle_name("z", p));
    if (std::abs(z[p]) > reach)
      throw std::out_of_range("SlabGravity: point " + particle_name("z", p) + " = " +
                              std::to_string(z[p]) + " beyond |z| <= z_half - 1.25 dz = " +
                              std::to_string(reach));
  }
  g.set_mesh(z_half);
  std::copy(rho_cells, rho_cells + std::size_t(g.cfg.nx) * g.cfg.nz, g.rho.get());
  g.solve();
  g.interpolate(x, z, n, ax, az, phi);
}

double SlabGravity::mesh_half_height(double z_max) const { return impl_->half_height(z_max); }
const SlabGravityConfig& SlabGravity::config() const { return impl_->cfg; }
const SlabMeshGeometry& SlabGravity::mesh() const { return impl_->mesh; }
const double* SlabGravity::mesh_density() const { return impl_->rho.get(); }
const double* SlabGravity::mesh_phi() const { return impl_->phi.get(); }
const double* SlabGravity::mesh_gx() const { return impl_->gx.get(); }
const double* SlabGravity::mesh_gz() const { return impl_->gz.get(); }

}  // namespace adl::sph2d
