#include "dem/contact_law.h"

#include "common/errors.h"
#include "dem/damping.h"
#include "scene/scene.h"

namespace bedlab::dem {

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
  c.m_nominal = nominal_mass_kg(ps);
  c.damp_n_per_sqrt_kg = 2 * c.eta_n * std::sqrt(c.kn);   // c_n = 2 eta_n sqrt(m k_n)
  c.damp_t_per_sqrt_kg = 2 * c.eta_t * std::sqrt(c.kt);
  const bool mono = ps.sizes.kind == "mono";
  c.min_diameter_m = ps.diameter_m * (mono ? 1.0 : ps.sizes.min_factor);
  c.max_diameter_m = ps.diameter_m * (mono ? 1.0 : ps.sizes.max_factor);
  return c;
}

}  // namespace bedlab::dem
