// Parameters of the sph solver: this module's section of the one parameter table.
#include "solver/params.hpp"

namespace adl {

std::vector<ParamSpec> sph_param_specs() {
  // using K = ParamKind;  (add this module's parameters here)
  return {
  };
}

}  // namespace adl
