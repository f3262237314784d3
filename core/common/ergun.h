// Ergun (1952) packed-bed pressure gradient, the seed's validation curve:
//   dP/L = 150 mu (1 - eps)^2 U / (eps^3 d^2) + 1.75 (1 - eps) rho U^2 / (eps^3 d)
#pragma once

namespace bedlab {

inline double ergun_pressure_gradient_Pa_per_m(double u, double eps, double d, double mu, double rho) {
  double e3 = eps * eps * eps;
  return 150 * mu * (1 - eps) * (1 - eps) * u / (e3 * d * d) + 1.75 * (1 - eps) * rho * u * u / (e3 * d);
}

}  // namespace bedlab
