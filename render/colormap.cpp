#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace adl::render {
namespace {
const std::vector<ColourMap>& maps() {
  static const std::vector<ColourMap> all = {
#include "colormap_data.inc"
  };
  return all;
}
}  // namespace

const std::uint8_t* ColourMap::at(double f) const {
  if (!(f > 0.0)) f = 0.0;  // NaN too
  const int i = std::min(255, int(std::lround(std::min(f, 1.0) * 255.0)));
  return &rgb[size_t(i) * 3];
}

const ColourMap& colour_map(const std::string& name) {
  for (const ColourMap& m : maps())
    if (m.name == name) return m;
  std::string known;
  for (const auto& n : colour_map_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown colour map '" + name + "'; known: " + known);
}

std::vector<std::string> colour_map_names() {
  std::vector<std::string> n;
  for (const ColourMap& m : maps()) n.push_back(m.name);
  return n;
}

}  // namespace adl::render
