#include "cfd/difelice_drag.h"

#include <algorithm>
#include <cmath>

namespace bedlab::cfd {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double DiFeliceDrag::coefficient(const DragInput& in) const {
  const double eps = std::clamp(in.eps, 1e-6, 1.0);
  const double re = in.rho * eps * in.slip * in.d / in.mu;
  const double chi = re > 0 ? 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(re), 2)) : 3.7;
  const double a = 0.63 * std::sqrt(re) + 4.8;
  return kPi * in.d * in.mu / 8.0 * a * a * std::pow(eps, 2.0 - chi);
}

}  // namespace bedlab::cfd
