#include "cfd/gidaspow_drag.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bedlab::cfd {

double GidaspowDrag::coefficient(const DragInput& in) const {
  const double eps = std::clamp(in.eps, 1e-6, 1.0);
  const double phi = 1.0 - eps;
  const double d = in.d;
  const double vp = std::numbers::pi * d * d * d / 6.0;
  if (eps <= 0.8) return vp * (150.0 * phi * in.mu / (eps * d * d) + 1.75 * in.rho * in.slip / d);
  const double re = in.rho * eps * in.slip * d / in.mu;
  const double cd_re = re < 1000.0 ? 24.0 * (1.0 + 0.15 * std::pow(re, 0.687)) : 0.44 * re;
  return vp * 0.75 * cd_re * in.mu * std::pow(eps, -2.65) / (d * d);
}

}  // namespace bedlab::cfd
