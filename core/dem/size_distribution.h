// Particle diameters. Kinds (scene particles.sizes.kind), bounds d_min = min_factor d,
// d_max = max_factor d:
//   "mono"    : d
//   "uniform" : d_min + (d_max - d_min) u
//   "paper"   : P(d) = (2/d^3) d_max^2 d_min^2 / (d_max^2 - d_min^2) on [d_min, d_max] (seed).
//               CDF F(d) = (d_min^-2 - d^-2) / (d_min^-2 - d_max^-2); inverse CDF sampling:
//               d = (d_min^-2 - u (d_min^-2 - d_max^-2))^(-1/2), u uniform in [0, 1).
// Each sample consumes exactly one random number (also for "mono"), so the draw sequence of a
// packing does not depend on the kind.
#pragma once
#include "dem/py_random.h"

namespace bedlab {
struct SizeDistribution;
}

namespace bedlab::dem {

struct DiameterBounds {
  double min_m, max_m;
};
// Validates kind and factors (InputError naming particles.sizes.*).
DiameterBounds diameter_bounds(const SizeDistribution& s, double nominal_m);
double sample_diameter(const SizeDistribution& s, double nominal_m, PyRandom& rng);

}  // namespace bedlab::dem
