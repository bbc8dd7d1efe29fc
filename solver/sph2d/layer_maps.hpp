#pragma once
// Maps of the 2D layer's fields on pixels, by the exact kernel splat (map_splat.hpp), in
// tilde units (z~, rho~, B~, v~_d in the 1D profiles' unit):
//   density       rho~ = sum_b m_b W_b over the neutrals (their own summation)
//   B             B~ = sum_b Phi_b W_b over the ions (the solver's field: flux as mass)
//   drift         |v_d| = sum_b V_b |v_d,b| W_b / sum_b V_b W_b over the ions, V_b = Phi_b / B_b
//   ion_fraction  rho_i / rho_n, eq. (2) over rho_n at each ion, interpolated as the drift
//   speed         |v_n| = the neutrals' speed, sum_b V_b |v_b| W_b / sum_b V_b W_b, V_b = m_b / rho_b
//   vx, vz        the neutrals' velocity components (signed), interpolated as the speed
//   (velocities in z~ per t~)
// The interpolated (normalised) ones are NaN where the particles' volumes cover less than
// kMinCover of a pixel (outside the layer). T: the 2D solver has no energy equation yet.
#include <string>
#include <vector>

#include "solver/sph2d/map_splat.hpp"
#include "solver/sph2d/particles2d.hpp"

namespace adl::sph2d {

struct Sph2dConfig;

enum class MapQuantity { Density, Field, Drift, IonFraction, Speed, VelocityX, VelocityZ };

// "density", "B", "drift", "ion_fraction", "speed", "vx", "vz"
const std::vector<std::string>& map_quantity_names();
const std::string& map_quantity_name(MapQuantity q);
// Throws std::invalid_argument naming the quantity and the allowed ones.
MapQuantity parse_map_quantity(const std::string& name);

constexpr double kMinCover = 0.05;  // sum_b V_b W_b below which a normalised map has no value

// The layer's map grid: x over one period [0, L_x), z over [-Z, Z], Z = z_half.
PixelGrid layer_pixel_grid(double lx, double z_half, int nx, int nz);
// The z half-height that holds every neutral's kernel of a layer cut at z_edge: 1.25 z_edge.
double layer_map_half_height(const Sph2dConfig& c);

struct LayerMapInput {
  const Neutrals2d* neutrals = nullptr;
  const Ions2d* ions = nullptr;
  double tau = 1.0;              // t_dyn / t_AD: the drift in the 1D profiles' unit is 2 / tau
  double ion_fraction_factor = 1.0;  // C / sqrt(rho_unit): rho_i / rho_n = it * rho_i' / rho~
  int threads = 1;
};

// The map of q on grid g (row-major, row 0 at the top).
std::vector<double> layer_map(const LayerMapInput& in, MapQuantity q, const PixelGrid& g);

// A vector field averaged over the cells of a coarse grid g (one arrow per cell): the
// neutrals' velocity (z~ per t~) or the ions' drift (1D profiles' unit); NaN outside.
struct VectorMap {
  std::vector<double> ux, uz;
};
enum class ArrowField { Velocity, Drift };
VectorMap layer_vector_map(const LayerMapInput& in, ArrowField f, const PixelGrid& g);

}  // namespace adl::sph2d
