#include "dem/size_distribution.h"

#include <cmath>

#include "common/errors.h"
#include "scene/scene.h"

namespace bedlab::dem {

DiameterBounds diameter_bounds(const SizeDistribution& s, double nominal_m) {
  if (s.kind == "mono") return {nominal_m, nominal_m};
  if (s.kind != "paper" && s.kind != "uniform")
    throw InputError("particles.sizes.kind", "must be \"mono\", \"paper\" or \"uniform\"");
  if (!(s.min_factor > 0 && s.min_factor <= 1))
    throw InputError("particles.sizes.min_factor", "must be in (0, 1]");
  if (!(s.max_factor >= 1 && s.max_factor <= 10))
    throw InputError("particles.sizes.max_factor", "must be in [1, 10]");
  return {s.min_factor * nominal_m, s.max_factor * nominal_m};
}

double sample_diameter(const SizeDistribution& s, double nominal_m, PyRandom& rng) {
  const DiameterBounds b = diameter_bounds(s, nominal_m);
  const double u = rng.random();
  if (s.kind == "mono" || b.max_m == b.min_m) return nominal_m;
  if (s.kind == "uniform") return b.min_m + (b.max_m - b.min_m) * u;
  const double a = 1.0 / (b.min_m * b.min_m), c = 1.0 / (b.max_m * b.max_m);
  return 1.0 / std::sqrt(a - u * (a - c));  // inverse of F(d) above
}

}  // namespace bedlab::dem
