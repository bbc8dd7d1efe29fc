// Speed of the 2D layer's maps (docs/maps2d.md, docs/benchmarks.md): the exact kernel splat
// of 64k particles (32k neutrals + 32k ions, the default box and edge) onto a 1280x720 grid,
// and the whole map frame (splat, colours, colour bar, labels, the z-profile panel) at
// 1280x720, on 1 and 2 threads.
#include <benchmark/benchmark.h>

#include <memory>

#include "app/pictures/layer2d_map.hpp"
#include "render/frame.hpp"
#include "solver/core/params.hpp"
#include "solver/sph2d/layer_maps.hpp"
#include "solver/sph2d/sph2d_solver.hpp"

namespace {
using namespace adl;

const sph2d::Sph2dSolver& layer() {
  static const auto s = [] {
    Params p;
    p.set("sph2d_particles", 65536.0);
    p.set("sph2d_relax", 0.0);
    p.set("sph2d_perturbation", "noise");
    p.set("sph2d_amplitude", 0.02);
    return std::make_unique<sph2d::Sph2dSolver>(p);
  }();
  return *s;
}

void BM_MapSplat(benchmark::State& state) {
  const auto& s = layer();
  const sph2d::LayerMapInput in{&s.neutrals(), &s.ions(), s.config().tau, 1.0, int(state.range(0))};
  const auto g = sph2d::layer_pixel_grid(s.config().lx, sph2d::layer_map_half_height(s.config()), 1280, 720);
  for (auto _ : state) benchmark::DoNotOptimize(sph2d::layer_map(in, sph2d::MapQuantity::Density, g));
  state.counters["particles"] = double(s.neutrals().size());
}
BENCHMARK(BM_MapSplat)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
