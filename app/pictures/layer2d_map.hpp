#pragma once
// Maps of the 2D layer (docs/maps2d.md): one quantity interpolated exactly onto the map's
// pixels (solver/sph2d/layer_maps.hpp), in a perceptually uniform colour map with a labelled
// colour bar, x and z axes (z_inf units or AU), optional particles (the 1D palette: ions
// vermillion, neutrals blue) and velocity or drift arrows, and beside it the x-average of the
// map against z next to the 1D solution (the equilibrium at t~ = 0 and any reference runs).
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "render/frame.hpp"
#include "render/scalar_map.hpp"
#include "solver/core/params.hpp"
#include "solver/core/solver.hpp"

namespace adl::sph2d {
class Sph2dSolver;
}

namespace adl::app {

struct Layer2dMapOptions {
  std::string quantity = "density";  // sph2d::map_quantity_names()
  std::string colour_map;            // empty: the quantity's own (render::colour_map_names())
  std::string overlay = "none";      // layer2d_overlays()
  std::string arrows = "none";       // layer2d_arrow_fields()
  bool physical = false;             // AU and SI-derived units instead of z_inf and tilde units
  double min = std::numeric_limits<double>::quiet_NaN();  // colour bar range, as drawn
  double max = std::numeric_limits<double>::quiet_NaN();
  int threads = 1;
};

const std::vector<std::string>& layer2d_overlays();      // none, particles, ions, neutrals
const std::vector<std::string>& layer2d_arrow_fields();  // none, velocity, drift
// Throws std::invalid_argument naming the option, its value and the allowed ones.
void check_layer2d_map_options(const Layer2dMapOptions& o);

// A map named in one string, as a scene's frame() and movie_start() layout takes it:
// "map:QUANTITY[:OVERLAY[:ARROWS[:COLORMAP]]]", e.g. "map:B:ions:drift"; a 1D layout name
// ("profiles", "full", ...) or "" gives the density map. Throws std::invalid_argument naming
// the part that is not allowed.
Layer2dMapOptions parse_layer2d_map_spec(const std::string& spec);

// 1D solutions drawn beside the map (label, profile at the map's time).
using Layer2dReferences = std::vector<std::pair<std::string, Profile>>;

// What the map picture draws, for a width x height frame drawn with fonts f.
render::ScalarMap layer2d_scalar_map(const sph2d::Sph2dSolver& s, const Params& params,
                                     const Layer2dMapOptions& o, const Layer2dReferences& refs,
                                     const render::Fonts& f, int width, int height);

render::Image layer2d_map_picture(render::Renderer& r, const sph2d::Sph2dSolver& s,
                                  const Params& params, const Layer2dMapOptions& o,
                                  const Layer2dReferences& refs = {});

}  // namespace adl::app
