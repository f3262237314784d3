#include "dem/time_step.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/damping.h"
#include "scene/scene.h"

namespace bedlab::dem {

double normal_damping_rate_per_s(const ParticleSpec& p) {
  // c_n / m_ij = 2 eta_n omega_0 for the smallest pair (damping mass "pair"); with the nominal
  // damping mass c_n is that of the nominal pair, so the rate of a smaller pair is higher by
  // (d_nominal / d_min)^1.5.
  const double dmin = p.sizes.kind == "mono" ? 1.0 : p.sizes.min_factor;
  const double omega0 = std::numbers::pi / collision_time_s(p);
  const double nominal = p.material.damping_mass == "nominal" ? std::pow(dmin, -1.5) : 1.0;
  return 2 * eta_normal(p.material) * omega0 * nominal;
}

double time_step_s(const Scene& s) {
  if (s.run.dt_s > 0) return s.run.dt_s;
  const double dt = s.run.dt_fraction_of_collision_time * collision_time_s(s.particles);
  if (s.run.dt_fraction_given) return dt;  // a fraction the scene sets is used as it is
  // The default also resolves the normal dashpot: dt <= kDampingStepFraction / (2 eta_n omega_0).
  // Velocity Verlet evaluates the dashpot with the half-step velocity and the contact starts at
  // an unresolved moment inside a step; both errors scale with 2 eta_n omega_0 dt, and the
  // restitution obtained in a binary collision is off by up to ~0.9 x that (worst onset phase,
  // measured by integrating the discrete map for e = 0.05 ... 0.9: bench/dem/restitution_vs_dt.py,
  // docs/models/dem.md "Time step and stable range"). At 0.04 the error stays below ~4 %.
  // e = 0.05 (eta_n = 1.95 with the cut-off): dt = t_c/306; e >= 0.7 (eta_n <= 0.12): t_c/20 unchanged.
  constexpr double kDampingStepFraction = 0.04;
  const double rate = normal_damping_rate_per_s(s.particles);
  return rate > 0 ? std::min(dt, kDampingStepFraction / rate) : dt;
}

double pair_stable_dt_limit_s(const Scene& s) {
  // The explicit dashpot (half-step velocity) is stable for (c_n / m_ij) dt < 2; allow half of that.
  const double rate = normal_damping_rate_per_s(s.particles);
  const double t = stable_dt_limit_s(s.particles);
  return rate > 0 ? std::min(t, 1.0 / rate) : t;
}

}  // namespace bedlab::dem
