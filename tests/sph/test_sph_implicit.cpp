// The implicit drift (solver/sph/implicit_drift.hpp) on the Barenblatt problem of the
// ambipolar term alone (tests/sph/barenblatt.hpp): its Jacobian against finite differences
// of the SPH drift, its banded solve against a dense LU, and its time integration (SBDF2)
// against the exact solution: stable far beyond the explicit limit and second order in dt.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <utility>

#include "solver/core/norms.hpp"
#include "solver/sph/implicit_drift.hpp"
#include "solver/sph/ions.hpp"
#include "tests/sph/barenblatt.hpp"

using namespace adl::sph;

namespace {

constexpr double kC = 1.0, kT0 = 1.0, kT1 = 2.0, kEta = 1.2;

DriftInputs inputs(DriftFormula formula, bool corrected) {
  DriftInputs in;
  in.gamma_ad = 1.0 / 3.0;  // with mu0 = rho_i = rho_n = 1: k = 1
  in.mu0 = 1.0;
  in.formula = formula;
  in.viscosity = {0.0, 0.0};
  in.gradient_correction = corrected;
  return in;
}

// the drift of the ions at positions z: frozen field (adaptive h), masses held (as J holds
// them) or updated by eq. (22)
struct Drift {
  Drift(barenblatt::Ions i, DriftInputs d) : ions(std::move(i)), in(d) {}
  barenblatt::Ions ions;
  DriftInputs in;
  std::vector<double> number, B, rho_sum, v, vd;
  bool update_masses = true;
  std::vector<long> field_from;  // k >= 0: B_k = B of ion k (the closed edge's mirror ions)
  void evaluate() {
    frozen_field(ions.z, ions.flux, ions.h, number, B, kEta, 1e-12);
    for (size_t k = 0; k < field_from.size(); ++k)
      if (field_from[k] >= 0) B[k] = B[size_t(field_from[k])];
    if (update_masses) update_ion_masses(ions.z, ions.h, ions.rho_i, ions.mass, rho_sum);
    v.assign(ions.z.size(), 0.0);
    drift_velocity(ions.z, ions.h, ions.mass, ions.rho_i, B, v, ions.rho_n, in, vd);
  }
  ImplicitDriftState state(const std::vector<std::uint8_t>& active) const {
    return {&ions.z, &ions.h, &ions.flux, &B, &ions.mass, &ions.rho_i, &ions.rho_n, &active};
  }
};

struct JacobianCheck {
  double frobenius = 0.0;     // ||J - J_fd||_F / ||J_fd||_F over the interior rows
  double radius = 0.0;        // spectral radius of J ...
  double radius_fd = 0.0;     // ... and of the finite-difference Jacobian
  double dilation = 0.0;      // relative L2 of J dz - J_fd dz for the smooth dz = z
};

// J against the central-difference Jacobian of the SPH drift (frozen field with adaptive h,
// eq. 24/23), rows inside 70% of the front (away from the degenerate edge B -> 0)
JacobianCheck check_jacobian(DriftFormula formula, bool corrected) {
  const int n = 100;
  Drift d(barenblatt::initial(n, kT0, kC, kEta, 1.0, 1.0), inputs(formula, corrected));
  d.update_masses = false;
  d.evaluate();
  const std::vector<std::uint8_t> active(size_t(n), 1);
  ImplicitDrift imp;
  imp.assemble(d.state(active), d.in);
  const std::vector<double> Jv = imp.jacobian_dense();
  Eigen::MatrixXd J(n, n), F(n, n);
  for (int a = 0; a < n; ++a)
    for (int c = 0; c < n; ++c) J(a, c) = Jv[size_t(a * n + c)];
  const barenblatt::Ions base = d.ions;
  const double eps = 1e-7 * (base.z[1] - base.z[0]);
  for (int c = 0; c < n; ++c) {
    std::vector<double> vp;
    for (double sgn : {1.0, -1.0}) {
      d.ions = base;
      d.ions.z[size_t(c)] += sgn * eps;
      d.evaluate();
      if (sgn > 0) vp = d.vd;
      else
        for (int a = 0; a < n; ++a) F(a, c) = (vp[size_t(a)] - d.vd[size_t(a)]) / (2.0 * eps);
    }
  }
  const double zf = barenblatt::front(kT0, kC);
  Eigen::VectorXd interior(n), z(n);
  for (int a = 0; a < n; ++a) {
    interior(a) = std::abs(base.z[size_t(a)]) < 0.7 * zf ? 1.0 : 0.0;
    z(a) = base.z[size_t(a)];
  }
  JacobianCheck r;
  r.frobenius = (interior.asDiagonal() * (J - F)).norm() / (interior.asDiagonal() * F).norm();
  r.radius = J.eigenvalues().cwiseAbs().maxCoeff();
  r.radius_fd = F.eigenvalues().cwiseAbs().maxCoeff();
  r.dilation = (interior.asDiagonal() * ((J - F) * z)).norm() / (interior.asDiagonal() * (F * z)).norm();
  return r;
}

}  // namespace

TEST(ImplicitDrift, JacobianIsTheDriftsDerivativeWithTheMassesHeld) {
  // The SBDF2 step is consistent for any J but stable only if J holds the stiff part. J is
  // the full derivative of the SPH drift (frozen field with adaptive h, kernel gradients,
  // gradient-correction norm) with the masses held: it must match the central-difference
  // Jacobian to the differences' own error (measured 3.4e-9), for every displacement,
  // a smooth dilation included.
  constexpr double kFrobeniusTol = 1e-6;  // ||J - J_fd||_F / ||J_fd||_F, interior rows
  constexpr double kRadiusTol = 1e-6;     // relative difference of the spectral radii
  constexpr double kDilationTol = 1e-5;   // relative L2 of (J - J_fd) z
  for (const auto& [formula, corrected, name] :
       {std::tuple{DriftFormula::Eq24, true, "eq. (24) corrected"},
        std::tuple{DriftFormula::Eq24, false, "eq. (24) as printed"},
        std::tuple{DriftFormula::Eq23, false, "eq. (23)"}}) {
    const JacobianCheck c = check_jacobian(formula, corrected);
    std::printf("%s: J vs finite differences: Frobenius %.2e, spectral radius %.6g vs %.6g, "
                "dilation %.2e\n", name, c.frobenius, c.radius, c.radius_fd, c.dilation);
    EXPECT_LT(c.frobenius, kFrobeniusTol) << name;
    EXPECT_NEAR(c.radius, c.radius_fd, kRadiusTol * c.radius_fd) << name;
    EXPECT_LT(c.dilation, kDilationTol) << name;
  }
}

TEST(ImplicitDrift, JacobianFollowsTheBoundaryIonsPositionMap) {
  // The solver's boundary ions are held (no drift of their own) but placed from the edge ions
  // (SphSolver::boundary_rule): rigidly with the edge ion (edge_volume, {edge, edge}, {1, 0}),
  // at the edge pair's spacing (edge_pair, {edge, inner}, {1 + j, -j}) or, for the closed
  // edge, as the mirror images of the cloud ions about a held surface ({m, m}, {-1, 0}, with
  // B_k = B_m: field source m, factor Phi_m; measured 5.8e-9; on this line a mirror's own dn
  // equals its source's, so the position map is what is exercised there). J must carry that
  // map: every drifting row against central differences in which the boundary ions move by the
  // map, on a line with a smooth field (no degenerate front), masses held.
  constexpr double kMappedTol = 1e-6;  // ||J - J_fd||_F / ||J_fd||_F over the drifting rows
  const int n = 60, nb = 6;            // nb boundary ions each side
  const double dx = 0.1;
  enum class Rule { Rigid, EdgePair, Mirror };
  for (const Rule rule : {Rule::Rigid, Rule::EdgePair, Rule::Mirror}) {
    const bool rigid = rule == Rule::Rigid;
    barenblatt::Ions ions;
    for (int k = 0; k < n; ++k) {
      ions.z.push_back((k - 0.5 * (n - 1)) * dx);
      ions.flux.push_back(dx * (1.0 + 0.3 * std::sin(ions.z.back())));  // B = Phi n ~ 1 + 0.3 sin z
      ions.h.push_back(kEta * dx);
      ions.mass.push_back(dx);
    }
    ions.rho_i.assign(size_t(n), 1.0);
    ions.rho_n.assign(size_t(n), 1.0);
    std::vector<std::uint8_t> active(size_t(n), 1);
    std::vector<PositionMap> map(static_cast<size_t>(n));
    std::vector<long> source(static_cast<size_t>(n));
    std::vector<double> factor(ions.flux);
    for (int k = 0; k < n; ++k) map[size_t(k)] = {{k, k}, {1.0, 0.0}}, source[size_t(k)] = k;
    std::vector<long> field_from(size_t(n), -1);
    for (int j = 1; j <= nb; ++j) {
      for (const int side : {-1, 1}) {
        const int k = side < 0 ? nb - j : n - 1 - nb + j;
        const int edge = side < 0 ? nb : n - 1 - nb, inner = edge - side;
        active[size_t(k)] = 0;
        // the mirror of the cloud ion j - 1 places inward from the edge (the uniform line is
        // its own mirror about the mid-point between the edge ion and the first boundary ion)
        const int m = edge + side * (j - 1) * -1;
        if (rule == Rule::Mirror) {
          map[size_t(k)] = PositionMap{{m, m}, {-1.0, 0.0}};
          source[size_t(k)] = m, factor[size_t(k)] = ions.flux[size_t(m)];
          field_from[size_t(k)] = m;
        } else {
          map[size_t(k)] = rigid ? PositionMap{{edge, edge}, {1.0, 0.0}}
                                 : PositionMap{{edge, inner}, {1.0 + j, -double(j)}};
        }
      }
    }
    Drift d(ions, inputs(DriftFormula::Eq24, true));
    d.update_masses = false;
    d.field_from = field_from;
    d.evaluate();
    ImplicitDriftState st = d.state(active);
    st.position_map = &map;
    st.field_source = &source;
    st.field_factor = &factor;
    ImplicitDrift imp;
    imp.assemble(st, d.in);
    const std::vector<double> Jv = imp.jacobian_dense();
    const barenblatt::Ions base = d.ions;
    const double eps = 1e-7 * dx;
    double num = 0.0, den = 0.0, mapped = 0.0;
    for (int c = 0; c < n; ++c) {
      if (!active[size_t(c)]) continue;
      std::vector<double> vp;
      for (const double sgn : {1.0, -1.0}) {
        d.ions = base;
        for (int k = 0; k < n; ++k)
          for (int q = 0; q < 2; ++q)
            if (map[size_t(k)].source[q] == c && (k == c || !active[size_t(k)]))
              d.ions.z[size_t(k)] += sgn * eps * map[size_t(k)].weight[q];
        d.evaluate();
        if (sgn > 0) vp = d.vd;
      }
      for (int a = 0; a < n; ++a) {
        if (!active[size_t(a)]) continue;
        const double fd = (vp[size_t(a)] - d.vd[size_t(a)]) / (2.0 * eps);
        const double e = Jv[size_t(a * n + c)] - fd;
        num += e * e, den += fd * fd;
        if (c == nb || c == nb + 1) mapped += fd * fd;  // columns the boundary ions follow
      }
    }
    const double rel = std::sqrt(num / den);
    const char* name = rule == Rule::Rigid      ? "rigid (edge_volume)"
                       : rule == Rule::EdgePair ? "edge-pair (edge_pair)"
                                                : "mirror (closed)";
    std::printf("%s boundary ions: J vs finite differences over the drifting rows %.2e\n", name,
                rel);
    EXPECT_LT(rel, kMappedTol) << name;
    EXPECT_GT(mapped, 0.0);
  }
}

TEST(ImplicitDrift, BandedSolveMatchesDenseLu) {
  constexpr double kSolveTol = 1e-10;  // relative max difference against Eigen's dense LU
  const int n = 120;
  Drift d(barenblatt::initial(n, kT0, kC, kEta, 1.0, 1.0), inputs(DriftFormula::Eq24, true));
  d.evaluate();
  std::vector<std::uint8_t> active(size_t(n), 1);
  active[0] = active[size_t(n - 1)] = active[7] = 0;  // held ions: identity rows and columns
  ImplicitDrift imp;
  imp.assemble(d.state(active), d.in);
  const std::vector<double> J = imp.jacobian_dense();
  double dt_explicit = 1e30;
  for (int k = 0; k < n; ++k)
    dt_explicit = std::min(dt_explicit, d.ions.h[size_t(k)] * d.ions.h[size_t(k)] /
                                            (6.0 * d.B[size_t(k)] * d.B[size_t(k)]));
  const double dt = 200.0 * dt_explicit, c = 1.5;  // stiff: dt |J| ~ 100s
  Eigen::MatrixXd M(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) M(a, b) = (a == b ? c : 0.0) - dt * J[size_t(a * n + b)];
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> rhs(static_cast<size_t>(n));
  Eigen::VectorXd r(n);
  for (int k = 0; k < n; ++k) rhs[size_t(k)] = r(k) = u(rng);
  const Eigen::VectorXd x = M.partialPivLu().solve(r);
  ASSERT_TRUE(imp.solve(c, dt, rhs));
  double worst = 0.0;
  for (int k = 0; k < n; ++k) worst = std::max(worst, std::abs(rhs[size_t(k)] - x(k)));
  std::printf("banded solve, n = %d, half-width %d, dt = %.0f x explicit: max |x - x_dense| / "
              "max |x| = %.2e\n", n, imp.half_width(), dt / dt_explicit, worst / x.cwiseAbs().maxCoeff());
  EXPECT_LT(worst / x.cwiseAbs().maxCoeff(), kSolveTol);
  EXPECT_EQ(rhs[7], r(7) / c);  // a held ion moves by its explicit displacement
}

namespace {

struct TimeRun {
  double L1 = 0.0;  // against the exact solution at t1
  std::vector<double> z, B;
  long steps = 0;
  double dt_over_explicit = 0.0;
  bool sorted = true;
};

// SBDF2 (the first step backward Euler) with `steps` equal steps from t0 to t1
TimeRun run_implicit(int n, long steps) {
  Drift d(barenblatt::initial(n, kT0, kC, kEta, 1.0, 1.0), inputs(DriftFormula::Eq24, true));
  d.evaluate();
  const std::vector<std::uint8_t> active(size_t(n), 1);
  ImplicitDrift imp;
  const double dt = (kT1 - kT0) / double(steps);
  double dt_explicit = 1e30;  // h^2 / 2D, D = B^2 / (mu0 gamma rho_i rho_n) = 3 B^2
  for (int k = 0; k < n; ++k)
    dt_explicit = std::min(dt_explicit, d.ions.h[size_t(k)] * d.ions.h[size_t(k)] /
                                            (6.0 * d.B[size_t(k)] * d.B[size_t(k)]));
  TimeRun r;
  r.dt_over_explicit = dt / dt_explicit;
  std::vector<double> f = d.vd, f_prev, dz_prev(size_t(n), 0.0), dz;
  for (long s = 0; s < steps; ++s) {
    EXPECT_TRUE(imp.step(d.state(active), d.in, dt, s == 0 ? 0.0 : 1.0, f, f_prev, dz_prev, dz));
    for (int k = 0; k < n; ++k) d.ions.z[size_t(k)] += dz[size_t(k)];
    if (!std::is_sorted(d.ions.z.begin(), d.ions.z.end())) r.sorted = false;
    dz_prev = dz, f_prev = f;
    d.evaluate();
    f = d.vd;
  }
  r.steps = steps;
  r.z = d.ions.z, r.B = d.B;
  std::vector<double> zr, br;
  for (int k = 0; k <= 4000; ++k) {
    const double x = -5.0 + 10.0 * k / 4000.0;
    zr.push_back(x), br.push_back(barenblatt::exact(x, kT1, kC));
  }
  r.L1 = adl::error_norms(r.z, r.B, zr, br).L1;
  return r;
}

}  // namespace

TEST(ImplicitDrift, BarenblattStableFarBeyondTheExplicitLimitAndSecondOrderInTime) {
  // N = 100: t = 1 -> 2 in 8 ... 64 equal steps, each tens to hundreds of explicit limits
  // h^2/2D. The time error, against a 1024-step run of the same N, falls as dt^2, and with
  // 8 steps the error against the exact solution is within 2.5x that of the explicit AB2 run of
  // test_sph_barenblatt (1.064e-3 at N = 100, 0.4 x the limit: the same SPH pieces).
  constexpr double kMinOrder = 1.7;            // observed order of the time error, 16 -> 32 -> 64
  constexpr double kExplicitL1 = 1.064e-3;     // test_sph_barenblatt, eq. (24) corrected, N = 100
  constexpr double kExactL1AtFewSteps = 2.5 * kExplicitL1;  // measured 1.94 x
  const int n = 100;
  const TimeRun ref = run_implicit(n, 1024);
  double previous = 0.0;
  for (long steps : {8L, 16L, 32L, 64L}) {
    const TimeRun r = run_implicit(n, steps);
    ASSERT_TRUE(r.sorted) << steps << " steps: the ions passed each other";
    double time_error = 0.0;
    for (int k = 0; k < n; ++k) time_error += std::abs(r.B[size_t(k)] - ref.B[size_t(k)]);
    time_error /= n;
    const double order = previous > 0.0 ? std::log2(previous / time_error) : 0.0;
    std::printf("Barenblatt SBDF2, N = %d: %3ld steps (dt = %.0f x explicit): time error %.3e "
                "(order %.2f), L1 vs exact %.3e (1024 steps: %.3e)\n", n, steps, r.dt_over_explicit,
                time_error, order, r.L1, ref.L1);
    if (steps == 8) {
      EXPECT_LT(r.L1, kExactL1AtFewSteps);
    }
    if (steps >= 32) {
      EXPECT_GT(order, kMinOrder) << steps << " steps";
    }
    previous = time_error;
  }
}
