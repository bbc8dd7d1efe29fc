#pragma once
// The heads-up lines in physical units (`--units physical`, the window's units switch):
// the time and the time steps in years, and each diagnostic the file table knows
// (solver/io/quantities.hpp) in the axes' units (AU, kg/m^3, nT, km/s); counts, drifts and
// the set parameters are left as they are.
#include <vector>

#include "render/frame_data.hpp"
#include "solver/core/units.hpp"

namespace adl::app {

// `clock` converts the solver's t~ (app::Run::clock_units()) and its tilde quantities.
void hud_in_physical_units(std::vector<render::HudLine>& lines, const TildeUnits& clock);

}  // namespace adl::app
