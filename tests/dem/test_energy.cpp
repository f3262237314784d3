// Energy conservation: e = 1, mu = 0, a dilute gas of 200 spheres in a walled box, no gravity.
// Velocity Verlet is symplectic and the linear spring is continuous at delta = 0, so the total
// energy (kinetic + normal springs of pair and wall contacts) fluctuates without drift, by
// O((omega dt)^2). Two independent numbers are checked, over 3 packings (seeds 7, 8, 9) and the
// same simulated time (1e5 steps at dt = t_c/20):
//  - bound: the worst relative deviation stays below (omega dt)^2 / 4 = (pi f)^2 / 4 (f = dt/t_c),
//    the energy-fluctuation amplitude of velocity Verlet on one harmonic contact;
//  - order: halving dt lowers the seeds' mean worst deviation at least 2.5x (second order: 4x).
// Measured (dt = f x the collision time of the smallest pair, dem/time_step.h time_step_s): f = 0.05:
// 6.6e-4 / 3.5e-4 / 5.0e-4 (bound 6.2e-3); f = 0.025: 1.8e-4 / 1.6e-4 / 2.2e-4 (bound 1.5e-3);
// mean ratio 2.7. The worst deviation is an extreme over a run, so single seeds scatter by 3x
// (with dt from the nominal pair, 8 % longer, the same seeds gave a ratio of 7.8).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "engine/simulation.h"
#include "dem_test_util.h"

using namespace bedlab;
using namespace bedlab::dem;

namespace {
double worst_energy_deviation(double dt_fraction, int seed) {
  Scene s = test::small_scene(1.0, 0.0);
  s.box_m = {0.01, 0.01, 0.01};
  s.effects.walls = true;
  s.particles.count = 200;
  s.particles.sizes.kind = "paper";
  s.packing.kind = "random_fill";
  s.packing.seed = seed;
  s.packing.initial_speed_m_per_s = 0.1;
  s.run.dt_fraction_of_collision_time = dt_fraction;
  s.run.dt_fraction_given = true;
  Simulation d(s);
  const double e0 = test::kinetic_energy_J(d) + test::elastic_energy_J(d);
  const long steps = std::lround(1e5 * 0.05 / dt_fraction);
  double worst = 0;
  for (long k = 0; k < steps; k += 1000) {
    test::run(d, 1000);
    const double e = test::kinetic_energy_J(d) + test::elastic_energy_J(d);
    worst = std::max(worst, std::abs(e / e0 - 1));
  }
  return worst;
}
}  // namespace

TEST(Energy, ElasticFrictionlessGasConservesEnergy) {
  double mean[2] = {0, 0};
  const double fractions[2] = {0.05, 0.025};
  for (int k = 0; k < 2; ++k) {
    const double bound = std::pow(std::numbers::pi * fractions[k], 2) / 4;
    for (int seed : {7, 8, 9}) {
      const double w = worst_energy_deviation(fractions[k], seed);
      std::printf("energy: dt = %.3f t_c, seed %d: worst relative deviation %.3e (bound %.3e)\n", fractions[k], seed, w, bound);
      EXPECT_LT(w, bound) << "dt = " << fractions[k] << " t_c, seed " << seed;
      mean[k] += w / 3;
    }
  }
  std::printf("energy: mean worst deviation %.3e -> %.3e when dt halves (ratio %.2f)\n", mean[0], mean[1], mean[0] / mean[1]);
  EXPECT_GT(mean[0] / mean[1], 2.5);
}

TEST(Energy, DampedContactsOnlyLoseEnergy) {
  // e = 0.9 with gravity in a closed box: total energy (incl. potential) never increases
  // beyond the O(dt^2) integration fluctuation (1e-4 relative).
  Scene s = test::small_scene(0.9, 0.1);
  s.box_m = {0.01, 0.01, 0.01};
  s.effects.walls = true;
  s.effects.gravity = true;
  s.gravity_m_per_s2 = {0, -9.81, 0};
  s.particles.count = 200;
  s.packing.kind = "random_fill";
  s.packing.initial_speed_m_per_s = 0.1;
  Simulation d(s);
  auto total = [&] { return test::kinetic_energy_J(d) + test::elastic_energy_J(d) + test::potential_energy_J(d); };
  const double scale = test::kinetic_energy_J(d) + std::abs(test::potential_energy_J(d));
  double prev = total();
  for (int block = 0; block < 50; ++block) {
    test::run(d, 1000);
    const double e = total();
    EXPECT_LT(e, prev + 1e-4 * scale);
    prev = std::min(prev, e);
  }
}
