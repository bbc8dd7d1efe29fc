#pragma once
// Growth rate of a mode from its amplitude against time (the 2D layer's check against the
// linear theory, docs/layer2d.md).
#include <cstddef>
#include <vector>

namespace adl::sph2d {

struct GrowthFit {
  double s = 0;             // growth rate, 1 / (unit of t)
  double amplitude0 = 0;    // a of the model at t = 0
  double rms_residual = 0;  // of log A about the model
  size_t points = 0;
};

// A = a exp(s t): least squares of log A over the samples with t >= t_start.
GrowthFit fit_exponential(const std::vector<double>& t, const std::vector<double>& amplitude,
                          double t_start);
// A = a cosh(s t): the growing and the decaying mode of a start at rest (s^2 real, frozen
// flux): golden-section search of s in (0, s_max] on the log residual; samples t >= t_start.
GrowthFit fit_cosh(const std::vector<double>& t, const std::vector<double>& amplitude,
                   double t_start, double s_max);

}  // namespace adl::sph2d
