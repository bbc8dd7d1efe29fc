// Parameters of the grid solver: this module's section of the one parameter table.
#include "solver/params.hpp"

namespace adl {

std::vector<ParamSpec> grid_param_specs() {
  // using K = ParamKind;  (add this module's parameters here)
  return {
  };
}

}  // namespace adl
