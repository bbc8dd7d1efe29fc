#pragma once
// Polynomial interpolation through a few points (the SPH's drift at the neutrals).

namespace adl {

// Neville's algorithm (Press et al. 1992, sec. 3.1): the polynomial through (x_k, y_k),
// k < n, at xq, starting from the y of the nearest point and adding corrections of
// decreasing size. n <= 16.
double neville(const double* x, const double* y, int n, double xq);

// The cubic through four points (x_k, y_k) at xq in Lagrange form: the same polynomial as
// neville(x, y, 4, xq), with four independent divisions instead of a chain of six (the
// interpolation of v_d at the neutrals was 11 % of a run). The x_k distinct.
inline double lagrange4(const double* x, const double* y, double xq) {
  const double d0 = xq - x[0], d1 = xq - x[1], d2 = xq - x[2], d3 = xq - x[3];
  const double x01 = x[0] - x[1], x02 = x[0] - x[2], x03 = x[0] - x[3];
  const double x12 = x[1] - x[2], x13 = x[1] - x[3], x23 = x[2] - x[3];
  return y[0] * (d1 * d2 * d3) / (x01 * x02 * x03) - y[1] * (d0 * d2 * d3) / (x01 * x12 * x13) +
         y[2] * (d0 * d1 * d3) / (x02 * x12 * x23) - y[3] * (d0 * d1 * d2) / (x03 * x13 * x23);
}

}  // namespace adl
