#pragma once
// Shared by the translation units of SphSolver (not part of its interface): the constants of
// the code units and the number format of the solver's messages.
#include <sstream>
#include <string>

namespace adl::sph {

inline constexpr double kG = 1.0;    // code units
inline constexpr double kMu0 = 1.0;  // code units

// 4 significant digits, as the messages quote numbers
inline std::string fmt(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

}  // namespace adl::sph
