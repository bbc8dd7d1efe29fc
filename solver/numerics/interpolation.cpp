#include "solver/numerics/interpolation.hpp"

#include <cmath>
#include <stdexcept>

namespace adl {

double neville(const double* x, const double* y, int n, double xq) {
  if (n < 1 || n > 16) throw std::invalid_argument("neville: 1..16 points");
  double c[16], d[16];
  int ns = 0;
  double dif = std::abs(xq - x[0]);
  for (int i = 0; i < n; ++i) {
    const double dift = std::abs(xq - x[i]);
    if (dift < dif) ns = i, dif = dift;
    c[i] = d[i] = y[i];
  }
  double result = y[ns--];  // start at the nearest point
  for (int m = 1; m < n; ++m) {
    for (int i = 0; i < n - m; ++i) {
      const double ho = x[i] - xq, hp = x[i + m] - xq;
      const double den = ho - hp;
      if (den == 0.0) throw std::invalid_argument("neville: two points at the same position");
      const double w = (c[i + 1] - d[i]) / den;
      d[i] = hp * w;
      c[i] = ho * w;
    }
    // take the correction that keeps the path through the table closest to xq
    result += (2 * (ns + 1) < (n - m)) ? c[ns + 1] : d[ns--];
  }
  return result;
}

}  // namespace adl
