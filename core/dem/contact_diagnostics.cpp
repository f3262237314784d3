// The contacts' diagnostics (ContactEffect, contact_effect.h): stored elastic energy and the
// touching pairs, from the particle arrays.
#include "dem/contact_effect.h"

namespace bedlab::dem {

double ContactEffect::elastic_energy_J(const Particles& p) const {
  double e = 0;
  for (std::size_t a = 0; a < nl_.size(); ++a)
    for (int k = nl_.row_start[a]; k < nl_.row_start[a + 1]; ++k) {
      const int i = nl_.perm[a], j = nl_.perm[nl_.nbr[k]];
      const Vec3 d = p.pos[i] - p.pos[j];
      const double delta = p.radius[i] + p.radius[j] - norm(d);
      if (delta > 0) e += 0.5 * params_.kn * delta * delta;
      if (friction_) e += 0.5 * params_.kt * dot(nl_.shear[k], nl_.shear[k]);
    }
  return e;
}

long ContactEffect::touching_pairs(const Particles& p) const {
  long n = 0;
  for (std::size_t a = 0; a < nl_.size(); ++a)
    for (int k = nl_.row_start[a]; k < nl_.row_start[a + 1]; ++k) {
      const int i = nl_.perm[a], j = nl_.perm[nl_.nbr[k]];
      const Vec3 d = p.pos[i] - p.pos[j];
      const double cut = p.radius[i] + p.radius[j];
      n += dot(d, d) < cut * cut;
    }
  return n;
}

}  // namespace bedlab::dem
