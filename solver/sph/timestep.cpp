#include "solver/sph/timestep.hpp"

namespace adl::sph {

double TimestepTerms::smallest(std::string* name) const {
  double best = velocity;
  const char* which = "velocity h/|v|";
  const auto take = [&](double v, const char* n) {
    if (v < best) best = v, which = n;
  };
  take(alfven_ion, "ion Alfven h/v_A");
  take(sound, "sound h/a");
  if (!paper_mode) take(magnetosonic, "magnetosonic h/c_ms");
  take(diffusion, "diffusion h^2/2D");
  if (name) *name = which;
  return best;
}

double TimestepTerms::hydrodynamic(std::string* name) const {
  double best = velocity;
  const char* which = "velocity h/|v|";
  if (sound < best) best = sound, which = "sound h/a";
  if (magnetosonic < best) best = magnetosonic, which = "magnetosonic h/c_ms";
  if (name) *name = which;
  return best;
}

}  // namespace adl::sph
