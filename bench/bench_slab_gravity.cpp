// Google Benchmark: one call of the slab self-gravity (solver/sph2d/slab_gravity) for 65536
// particles sampling a perturbed sech^2 sheet (x uniform in [0, lx), z at random mass
// quantiles within 99.9 % of the column), on meshes 256 x 256 and 512 x 256, 1 and 2 OpenMP
// threads (particles in random order; sorting them by z changed the time by ~5 %).
// Results in docs/layer2d.md ("Self-gravity").
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "solver/sph2d/slab_gravity.hpp"

namespace {
using namespace adl::sph2d;

constexpr double kPi = 3.14159265358979323846;

void BM_SlabGravity(benchmark::State& state) {
  const std::size_t n = 65536;
  SlabGravityConfig cfg;
  cfg.lx = 4 * kPi;  // two wavelengths of the k z_inf = 1 mode for alpha0 = 1
  cfg.nx = int(state.range(0));
  cfg.nz = int(state.range(1));
  cfg.threads = int(state.range(2));
  std::vector<double> x(n), z(n), m(n, 2.0 * cfg.lx / double(n)), ax(n), az(n), phi(n);
  unsigned seed = 12345u;
  auto uniform = [&]() {  // LCG in (0, 1)
    seed = seed * 1664525u + 1013904223u;
    return ((seed >> 8) + 0.5) / double(1u << 24);
  };
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = cfg.lx * uniform();
    // alpha0 = 1 (z_inf = 2) sheet cut at 99.9 % of its column (|z| < 3.8 z_inf), perturbed
    const double bend = 1.0 + 0.1 * std::cos(2 * kPi * x[i] / cfg.lx);
    z[i] = 2.0 * std::atanh(0.999 * (2.0 * uniform() - 1.0)) * bend;
  }
  SlabGravity gravity(cfg);
  for (auto _ : state) {
    gravity.accelerations(x.data(), z.data(), m.data(), n, ax.data(), az.data(), phi.data());
    benchmark::DoNotOptimize(az.data());
    benchmark::ClobberMemory();
  }
  state.counters["particles"] = double(n);
  state.counters["z_half"] = gravity.mesh().z_half;
}
BENCHMARK(BM_SlabGravity)
    ->ArgNames({"nx", "nz", "threads"})
    ->Args({256, 256, 1})
    ->Args({512, 256, 1})
    ->Args({256, 256, 2})
    ->Args({512, 256, 2})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
