// Google Benchmark: the Fig. 2 computation with the quasi-static FD solver
// (t~ = 0 -> 20, output at t~ = 0, 1, 3, 5, 10, 20) at several resolutions, with the
// L1 relative error of B(z) at t~ = 20 against a 16000-point reference as a counter.
#include <benchmark/benchmark.h>

#include "solver/fd/fd_solver.hpp"
#include "solver/core/norms.hpp"

namespace {
using namespace adl;

const Profile& reference_t20() {
  static const Profile ref = [] {
    FdConfig c = FdConfig::from(Params());
    c.points = 16000;
    c.dt_max /= 8;
    FdSolver s(c);
    s.advance_to(20.0);
    return s.profile();
  }();
  return ref;
}

void BM_Fig2(benchmark::State& state) {
  FdConfig c = FdConfig::from(Params());
  c.points = int(state.range(0));
  c.dt_max *= 2000.0 / double(c.points);  // time step refined with the grid
  Profile last;
  long steps = 0;
  for (auto _ : state) {
    FdSolver s(c);
    for (double t : {0.0, 1.0, 3.0, 5.0, 10.0, 20.0}) {
      s.advance_to(t);
      last = s.profile();
      benchmark::DoNotOptimize(last.B.data());
    }
    steps = s.diagnostics().steps;
  }
  NormWindow w;
  w.z_max = 4.5 * (1.0 + c.alpha0);
  state.counters["steps"] = double(steps);
  state.counters["L1_B_t20"] =
      error_norms(last.z, last.B, reference_t20().z, reference_t20().B, w).L1_rel;
}
BENCHMARK(BM_Fig2)->Arg(500)->Arg(1000)->Arg(2000)->Arg(4000)->Unit(benchmark::kMillisecond);

// The default configuration exactly as `adlayer fd` runs it (dt_max not refined).
void BM_Fig2Default(benchmark::State& state) {
  const FdConfig c = FdConfig::from(Params());
  Profile last;
  for (auto _ : state) {
    FdSolver s(c);
    for (double t : {0.0, 1.0, 3.0, 5.0, 10.0, 20.0}) {
      s.advance_to(t);
      last = s.profile();
    }
  }
  NormWindow w;
  w.z_max = 4.5 * (1.0 + c.alpha0);
  state.counters["points"] = c.points;
  state.counters["L1_B_t20"] =
      error_norms(last.z, last.B, reference_t20().z, reference_t20().B, w).L1_rel;
}
BENCHMARK(BM_Fig2Default)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
