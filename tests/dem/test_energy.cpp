// Energy conservation: e = 1, mu = 0, a dilute gas of 200 spheres in a walled box, no gravity.
// Total energy (kinetic + normal springs of pair and wall contacts) must drift < 0.1 % over
// 1e5 steps of dt = t_c / 20 (velocity Verlet is symplectic; the linear spring is continuous at
// delta = 0, so no energy leaks at contact start/end beyond O(dt^2) fluctuations).
#include <gtest/gtest.h>

#include <cmath>

#include "dem/dem_driver.h"
#include "dem_test_util.h"

using namespace bedlab;
using namespace bedlab::dem;

TEST(Energy, ElasticFrictionlessGasConservesEnergy) {
  Scene s = test::small_scene(1.0, 0.0);
  s.box_m = {0.01, 0.01, 0.01};
  s.effects.walls = true;
  s.particles.count = 200;
  s.particles.sizes.kind = "paper";
  s.packing.kind = "random_fill";
  s.packing.seed = 7;
  s.packing.initial_speed_m_per_s = 0.1;
  DemDriver d(s);
  const double e0 = d.kinetic_energy_J() + d.elastic_energy_J();
  double worst = 0;
  for (int block = 0; block < 100; ++block) {
    d.run(1000);
    const double e = d.kinetic_energy_J() + d.elastic_energy_J();
    worst = std::max(worst, std::abs(e / e0 - 1));
  }
  std::printf("energy: worst relative deviation over 1e5 steps %.3e (E0 = %.6e J)\n", worst, e0);
  EXPECT_LT(worst, 1e-3);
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
  DemDriver d(s);
  auto total = [&] { return d.kinetic_energy_J() + d.elastic_energy_J() + d.potential_energy_J(); };
  const double scale = d.kinetic_energy_J() + std::abs(d.potential_energy_J());
  double prev = total();
  for (int block = 0; block < 50; ++block) {
    d.run(1000);
    const double e = total();
    EXPECT_LT(e, prev + 1e-4 * scale);
    prev = std::min(prev, e);
  }
}
