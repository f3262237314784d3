#include "dem/contact_law.h"

#include <algorithm>
#include <numbers>

#include "common/errors.h"
#include "scene/scene.h"

namespace bedlab::dem {

double ContactParams::max_stable_dt_s() const {
  // Lightest pair: two spheres of the smallest diameter, m_ij = m_min / 2; t_c = pi / omega_0.
  const double m_min = density_kg_per_m3 * std::numbers::pi * std::pow(min_diameter_m, 3) / 6.0;
  const double t_c = std::numbers::pi * std::sqrt(0.5 * m_min / kn);
  // The explicit dashpot (half-step velocity) is stable for (c_n / m_ij) dt < 2; allow half of
  // that. c_n / m_ij of the lightest pair: damp / sqrt(m_ij) ("pair") or damp sqrt(m_nom/2) / m_ij.
  const double m_ij = 0.5 * m_min;
  const double rate = nominal_mass ? damp_n_per_sqrt_kg * std::sqrt(0.5 * m_nominal) / m_ij
                                   : damp_n_per_sqrt_kg / std::sqrt(m_ij);
  return rate > 0 ? std::min(t_c / 5.0, 1.0 / rate) : t_c / 5.0;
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
  c.m_nominal = ps.density_kg_per_m3 * std::numbers::pi * std::pow(ps.diameter_m, 3) / 6.0;
  c.damp_n_per_sqrt_kg = 2 * c.eta_n * std::sqrt(c.kn);   // c_n = 2 eta_n sqrt(m k_n)
  c.damp_t_per_sqrt_kg = 2 * c.eta_t * std::sqrt(c.kt);
  const bool mono = ps.sizes.kind == "mono";
  c.min_diameter_m = ps.diameter_m * (mono ? 1.0 : ps.sizes.min_factor);
  c.max_diameter_m = ps.diameter_m * (mono ? 1.0 : ps.sizes.max_factor);
  return c;
}

}  // namespace bedlab::dem
