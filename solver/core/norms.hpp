#pragma once
// Error norms of a sampled profile (grid nodes or particles) against a
// reference profile interpolated in z. Two families:
//  - discrete, as splash and ndspmhd define them (normalised by the peak of the reference):
//      L1 = sum|e_i| / (N max|ref|),  L2 = sqrt(sum e_i^2 / N) / max|ref|,  Linf = max|e_i| / max|ref|
//  - relative integral form used by grid codes (trapezoidal rule over the samples in z):
//      L1_rel = int|e| dz / int|ref| dz,  L2_rel = sqrt(int e^2 dz / int ref^2 dz)
// A reference given only for z >= 0 is mirrored: symmetric fields (rho, B) as f(-z) = f(z),
// antisymmetric ones (v_d, v) as f(-z) = -f(z).
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace adl {

enum class Parity { Symmetric, Antisymmetric };

struct NormWindow {
  double z_max = std::numeric_limits<double>::infinity();  // use samples with |z| <= z_max
  Parity parity = Parity::Symmetric;
};

struct ErrorNorms {
  double L1 = 0, L2 = 0, Linf = 0;  // discrete (splash / ndspmhd)
  double L1_rel = 0, L2_rel = 0;    // relative integral form
  size_t count = 0;                 // samples used
};

// Linear interpolation in a table with ascending x, clamped at the ends.
double interpolate_linear(const std::vector<double>& x, const std::vector<double>& y, double xq);

// Reference (z_ref ascending, z_ref[0] >= 0 means a half profile to be mirrored).
ErrorNorms error_norms(const std::vector<double>& z, const std::vector<double>& f,
                       const std::vector<double>& z_ref, const std::vector<double>& f_ref,
                       const NormWindow& window = {});

// Parity of a profile column by its name: v_d and v (vd_tilde, v_tilde, vd_m_s, v_m_s, ...)
// are antisymmetric about the mid-plane, everything else (rho, B, ...) symmetric.
Parity field_parity(const std::string& column);

// Names of the norms, in the order of ErrorNorms: L1, L2, Linf, L1_rel, L2_rel.
const std::vector<std::string>& norm_names();
// A norm by name; throws std::invalid_argument listing norm_names() if unknown.
double norm_value(const ErrorNorms& norms, const std::string& name);

}  // namespace adl
