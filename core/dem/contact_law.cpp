#include "dem/contact_law.h"

#include <algorithm>

#include "common/errors.h"
#include "scene/scene.h"

namespace bedlab::dem {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double eta_textbook(double e) {
  if (e >= 1) return 0;
  const double l = std::log(e);
  return -l / std::sqrt(kPi * kPi + l * l);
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
  double lo = 0, hi = 1;
  while (restitution_with_cutoff(hi) > e) {
    hi *= 2;
    if (hi > 1e4) throw InputError("particles.material.restitution", "too small to invert (need e > 1e-6)");
  }
  for (int it = 0; it < 60 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (restitution_with_cutoff(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double eta_normal(const Material& m) {
  if (!(m.restitution > 0 && m.restitution <= 1))
    throw InputError("particles.material.restitution", "must be in (0, 1]");
  if (m.normal_damping == "textbook") return eta_textbook(m.restitution);
  if (m.normal_damping == "exact") return eta_exact(m.restitution);
  throw InputError("particles.material.normal_damping", "must be \"exact\" or \"textbook\"");
}

double ContactParams::max_stable_dt_s() const {
  // Lightest pair: two spheres of the smallest diameter, m_ij = m_min / 2; t_c = pi / omega_0.
  const double m_min = density_kg_per_m3 * kPi * std::pow(min_diameter_m, 3) / 6.0;
  const double t_c = kPi * std::sqrt(0.5 * m_min / kn);
  return t_c / 5.0;
}

ContactParams make_contact_params(const Scene& s) {
  const ParticleSpec& ps = s.particles;
  const Material& m = ps.material;
  if (!(m.kn_N_per_m > 0)) throw InputError("particles.material.kn_N_per_m", "must be > 0");
  if (!(m.kt_N_per_m >= 0)) throw InputError("particles.material.kt_N_per_m", "must be >= 0");
  if (!(m.friction >= 0)) throw InputError("particles.material.friction", "must be >= 0");
  if (!(ps.diameter_m > 0)) throw InputError("particles.diameter_m", "must be > 0");
  if (!(ps.density_kg_per_m3 > 0)) throw InputError("particles.density_kg_per_m3", "must be > 0");
  ContactParams c;
  c.kn = m.kn_N_per_m;
  c.kt = m.kt_N_per_m;
  c.mu = m.friction;
  c.eta_n = eta_normal(m);
  c.eta_t = m.tangential_damping < 0 ? c.eta_n : m.tangential_damping;
  if (m.damping_mass == "nominal") c.nominal_mass = true;
  else if (m.damping_mass != "pair")
    throw InputError("particles.material.damping_mass", "must be \"pair\" or \"nominal\"");
  c.density_kg_per_m3 = ps.density_kg_per_m3;
  c.m_nominal = ps.density_kg_per_m3 * kPi * std::pow(ps.diameter_m, 3) / 6.0;
  c.damp_n_per_sqrt_kg = 2 * c.eta_n * std::sqrt(c.kn);   // c_n = 2 eta_n sqrt(m k_n)
  c.damp_t_per_sqrt_kg = 2 * c.eta_t * std::sqrt(c.kt);
  const bool mono = ps.sizes.kind == "mono";
  c.min_diameter_m = ps.diameter_m * (mono ? 1.0 : ps.sizes.min_factor);
  c.max_diameter_m = ps.diameter_m * (mono ? 1.0 : ps.sizes.max_factor);
  return c;
}

}  // namespace bedlab::dem
