#pragma once
// The stretched node coordinate of the fd and grid solvers: x(xi), xi in [0, 1] uniform.

namespace adl {

// Smooth stretching x(xi): spacing A for the first kFineFraction of the points (out to
// x ~ kFineEdge, where the diffusion barrier of the eps' term sits for the paper's case),
// r A beyond, blended by a tanh of width kBlendWidth (closed form).
class GridMap {
 public:
  static constexpr double kFineEdge = 6.0;
  static constexpr double kFineFraction = 0.8;
  static constexpr double kBlendWidth = 0.03;
  explicit GridMap(double x_max);
  double x(double xi) const;
  double dx_dxi(double xi) const;
  double ratio() const { return r_; }

 private:
  double x_max_, A_, r_;
};

}  // namespace adl
