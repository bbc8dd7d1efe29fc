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

const Params& layer_params() {
  static const Params p = [] {
    Params q;
    q.set("sph2d_particles", 65536.0);
    q.set("sph2d_relax", 0.0);
    q.set("sph2d_perturbation", "noise");
    q.set("sph2d_amplitude", 0.02);
    return q;
  }();
  return p;
}

const sph2d::Sph2dSolver& layer() {
  static const auto s = std::make_unique<sph2d::Sph2dSolver>(layer_params());
  return *s;
}

void BM_MapSplat(benchmark::State& state) {
  const auto& s = layer();
  const sph2d::LayerMapInput in{&s.neutrals(), &s.ions(), s.config().tau, 1.0, int(state.range(0))};
  const auto g = sph2d::layer_pixel_grid(s.config().lx, sph2d::layer_map_half_height(s.config()), 1280, 720);
  for (auto _ : state) benchmark::DoNotOptimize(sph2d::layer_map(in, sph2d::MapQuantity::Density, g));
  state.counters["particles"] = double(s.neutrals().size());
}
BENCHMARK(BM_MapSplat)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The whole 1280x720 frame: the density map (log, viridis) with its bar, axes, labels and
// the z-profile panel, as `adlayer sph2d --png` draws it; arg 1: with ions over the map and
// velocity arrows.
void BM_MapFrame(benchmark::State& state) {
  const auto& s = layer();
  render::Renderer r(1280, 720);
  app::Layer2dMapOptions o;
  o.threads = int(state.range(0));
  if (state.range(1)) o.overlay = "ions", o.arrows = "velocity";
  app::layer2d_map_picture(r, s, layer_params(), o);  // first frame: the font texture
  for (auto _ : state) benchmark::DoNotOptimize(app::layer2d_map_picture(r, s, layer_params(), o));
}
BENCHMARK(BM_MapFrame)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
