#include "cfd/beetstra_drag.h"

#include <algorithm>
#include <cmath>

namespace bedlab::cfd {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double BeetstraDrag::normalised(double eps, double re) {
  eps = std::clamp(eps, 1e-6, 1.0);
  re = std::max(re, 0.0);
  const double phi = 1.0 - eps;
  const double e2 = eps * eps;
  const double low = 10.0 * phi / e2 + e2 * (1.0 + 1.5 * std::sqrt(phi));
  if (re <= 0) return low;
  // The inertial term with numerator and denominator multiplied by Re^((1+4 phi)/2) so it stays
  // finite as Re -> 0: Re [..] / (1 + c Re^-k) = Re [..] Re^k / (Re^k + c).
  const double k = 0.5 * (1.0 + 4.0 * phi);
  const double rk = std::pow(re, k);
  const double bracket = 1.0 / eps + 3.0 * phi * eps + 8.4 * std::pow(re, -0.343);
  const double high = 0.413 * re / (24.0 * e2) * bracket * rk / (rk + std::pow(10.0, 3.0 * phi));
  return low + high;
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
  return 3.0 * kPi * in.mu * in.d * eps * F;
}

}  // namespace bedlab::cfd
