// The Table 1 bed (6144 spheres, box 28.8 x 57.6 x 5.4 mm, y up) settled under gravity.
// 1) Scene defaults (exact eta_n, pair damping mass, tangential dashpot eta_t = eta_n, paper
//    size distribution) from a random loose fill of the whole box (solid fraction 0.26; the
//    thin 5.4 mm box does not take 6144 random spheres below 50 mm), settled to t = 0.3 s:
//    void fraction of the settled bed in
//    [0.40, 0.43] (the seed's static bed: 26.1 mm, about 0.42).
// 2) The peers' case (gen_data.py lattice, uniform d, textbook eta, nominal damping mass, no
//    tangential dashpot, dt = 2e-6 s, to t = 0.2 s): top particle centre within 2 % of
//    LAMMPS's 26.386 mm (LIGGGHTS: 26.403 mm). About 1e5 steps each: about 1 min per test on
//    2 quiet cores (the benchmark, bench/dem, reports the same top height for the full case).
#include <gtest/gtest.h>

#include <algorithm>

#include "metrics/bed_metrics.h"
#include "dem_test_util.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::dem;

namespace {
Scene table1() {
  Scene s;
  s.box_m = {28.8e-3, 57.6e-3, 5.4e-3};
  s.particles.count = 6144;
  s.particles.diameter_m = 0.9e-3;
  s.particles.density_kg_per_m3 = 1000;
  s.packing.kind = "random_fill";
  s.packing.seed = 1;
  return s;
}

Scene peers() {
  Scene s = table1();
  s.particles.sizes.kind = "uniform";
  s.particles.material.normal_damping = "textbook";
  s.particles.material.damping_mass = "nominal";
  s.particles.material.tangential_damping = 0;
  s.packing.kind = "lattice";
  s.packing.seed = 20240607;
  s.packing.lattice_spacing_m = {0.96e-3, 0.96e-3, 1.08e-3};
  s.packing.initial_speed_m_per_s = 0.05;
  s.run.dt_s = 2e-6;
  s.run.neighbour_skin_m = 1.35e-4;
  return s;
}
}  // namespace

TEST(Settle, Table1BedVoidFraction) {
  Simulation d(table1());
  // The top of the fill lands after ~0.11 s; settled (KE < 1e-4 of its peak) by t = 0.3 s.
  double ke_peak = 0;
  while (d.time_s() < 0.3) {
    test::run(d, 1000);
    ke_peak = std::max(ke_peak, test::kinetic_energy_J(d));
  }
  const BedMetrics m = bed_metrics(d.particles(), d.scene().box_m);
  std::printf("Table 1 settle: t = %.3f s, KE/KE_peak = %.2e, bed height %.3f mm, void fraction %.4f, top centre %.3f mm\n",
              d.time_s(), test::kinetic_energy_J(d) / ke_peak, m.bed_height_m * 1e3, m.bed_void_fraction,
              m.top_centre_m * 1e3);
  EXPECT_LT(test::kinetic_energy_J(d), 1e-4 * ke_peak);
  EXPECT_GE(m.bed_void_fraction, 0.40);
  EXPECT_LE(m.bed_void_fraction, 0.43);
}

TEST(Settle, PeersLatticeTopMatchesLammps) {
  Simulation d(peers());
  d.advance_to(0.2);
  const BedMetrics m = bed_metrics(d.particles(), d.scene().box_m);
  std::printf("peers' case at t = %.3f s: top particle centre %.3f mm (LAMMPS 26.386, LIGGGHTS 26.403), "
              "bed height %.3f mm, void fraction %.4f\n",
              d.time_s(), m.top_centre_m * 1e3, m.bed_height_m * 1e3, m.bed_void_fraction);
  EXPECT_NEAR(m.top_centre_m, 26.386e-3, 0.02 * 26.386e-3);
}
