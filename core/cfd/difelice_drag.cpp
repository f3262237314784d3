#include "cfd/difelice_drag.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/correlations.h"

namespace bedlab::cfd {

double DiFeliceDrag::coefficient(const DragInput& in) const {
  const double eps = std::clamp(in.eps, 1e-6, 1.0);
  const double re = in.rho * eps * in.slip * in.d / in.mu;
  const double chi = difelice_exponent(re);
  const double a = 0.63 * std::sqrt(re) + 4.8;
  return std::numbers::pi * in.d * in.mu / 8.0 * a * a * std::pow(eps, 2.0 - chi);
}

}  // namespace bedlab::cfd
