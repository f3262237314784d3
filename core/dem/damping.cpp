#include "dem/damping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/errors.h"
#include "scene/scene.h"

namespace bedlab::dem {

double eta_textbook(double e) {
  if (e >= 1) return 0;
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

double restitution_with_cutoff(double eta) {
  if (eta <= 0) return 1.0;
  // Nondimensional: x = overlap, time in units of 1/omega_0 (omega_0^2 = k/m), x'(0) = 1.
  // Force ~ g = x + 2 eta x'; the contact force is max(0, g). RK4 with h = 1e-4 of a period
  // fraction, end located by linear interpolation of g between two steps (error ~ h^2 ~ 1e-8).
  const double h = std::min(1e-4, 1e-3 / (1.0 + eta));
  auto acc = [eta](double x, double v) { return -(x + 2 * eta * v); };
  double x = 0, v = 1;
  for (long step = 0; step < 100000000L; ++step) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    const double g0 = x + 2 * eta * v, g1 = xn + 2 * eta * vn;
    if (g1 <= 0) {  // force reached zero: free separation from here on
      const double s = g0 / (g0 - g1);
      return -(v + s * (vn - v));
    }
    if (xn <= 0) return -vn;  // (not reached for eta > 0, kept for safety)
    x = xn;
    v = vn;
  }
  throw NumericalError("restitution_with_cutoff: contact ODE did not end");
}

double eta_exact(double e) {
  if (!(e > 0 && e <= 1))
    throw InputError("particles.material.restitution", "must be in (0, 1]");
  if (e >= 1) return 0;
  // The bisection integrates ~60 contacts (~10 ms); scenes ask for the same e again and again.
  thread_local double last_e = -1, last_eta = 0;
  if (e == last_e) return last_eta;
  double lo = 0, hi = 1;
  while (restitution_with_cutoff(hi) > e) {
    hi *= 2;
    if (hi > 1e4) throw InputError("particles.material.restitution", "too small to invert (need e > 1e-6)");
  }
  for (int it = 0; it < 60 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_with_cutoff(mid) > e ? lo : hi) = mid;
  }
  last_e = e;
  last_eta = 0.5 * (lo + hi);
  return last_eta;
}

double eta_normal(const Material& m) {
  if (!(m.restitution > 0 && m.restitution <= 1))
    throw InputError("particles.material.restitution", "must be in (0, 1]");
  if (m.normal_damping == "textbook") return eta_textbook(m.restitution);
  if (m.normal_damping == "exact") return eta_exact(m.restitution);
  throw InputError("particles.material.normal_damping", "must be \"exact\" or \"textbook\"");
}

}  // namespace bedlab::dem
