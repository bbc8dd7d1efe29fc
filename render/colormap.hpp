#pragma once
// Colour maps for the maps of 2D fields: matplotlib's perceptually uniform viridis, inferno,
// cividis and the diverging RdBu (reversed: blue low, red high), 256 entries each, generated
// at configure time (cmake/colormaps.py).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace adl::render {

struct ColourMap {
  std::string name;
  std::array<std::uint8_t, 256 * 3> rgb;
  // Colour of f in [0, 1] (clamped): the entry nearest to f.
  const std::uint8_t* at(double f) const;
};

// Throws std::invalid_argument naming the map and the known ones.
const ColourMap& colour_map(const std::string& name);
std::vector<std::string> colour_map_names();

}  // namespace adl::render
