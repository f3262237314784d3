// The contacts' diagnostics (ContactEffect, contact_effect.h): stored elastic energy and the
// touching pairs, from the particle arrays.
#include "dem/contact_effect.h"

namespace bedlab::dem {

namespace {
// f(k, overlap r_i + r_j - |x_i - x_j|) for every listed pair k.
template <class F>
void each_listed_pair(const NeighborList& nl, const Particles& p, F f) {
  for (std::size_t a = 0; a < nl.size(); ++a)
    for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
      const int i = nl.perm[a], j = nl.perm[nl.nbr[k]];
      f(k, p.radius[i] + p.radius[j] - norm(p.pos[i] - p.pos[j]));
    }
}
}  // namespace

double ContactEffect::elastic_energy_J(const Particles& p) const {
  double e = 0;
  each_listed_pair(nl_, p, [&](int k, double delta) {
    if (delta > 0) e += 0.5 * params_.kn * delta * delta;
    if (friction_) e += 0.5 * params_.kt * dot(nl_.shear[k], nl_.shear[k]);
  });
  return e;
}

long ContactEffect::touching_pairs(const Particles& p) const {
  long n = 0;
  each_listed_pair(nl_, p, [&](int, double delta) { n += delta > 0; });
  return n;
}

}  // namespace bedlab::dem
