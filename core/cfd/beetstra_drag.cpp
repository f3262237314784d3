#include "cfd/beetstra_drag.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/correlations.h"

namespace bedlab::cfd {

double BeetstraDrag::normalised(double eps, double re) {
  return beetstra_normalised_drag(std::clamp(eps, 1e-6, 1.0), std::max(re, 0.0));
}

double BeetstraDrag::size_factor(double eps, double y) {
  const double phi = 1.0 - eps;
  return (eps * y + phi * y * y + 0.064 * eps * y * y * y) / (1.0 + 0.064 * eps);
}

double BeetstraDrag::coefficient(const DragInput& in) const {
  const double eps = std::clamp(in.eps, 1e-6, 1.0);
  double F;
  if (poly_ && in.d_mean > 0) {
    DragInput m = in;
    m.eps = eps;
    F = normalised(eps, reynolds(m, in.d_mean)) * size_factor(eps, in.d / in.d_mean);
  } else {
    DragInput m = in;
    m.eps = eps;
    F = normalised(eps, reynolds(m, in.d));
  }
  return 3.0 * std::numbers::pi * in.mu * in.d * eps * F;
}

}  // namespace bedlab::cfd
