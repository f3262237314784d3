// A CFD-DEM bed above U_mf keeps moving. A narrow, thin bed (16 d x 6 d cross-section, 5 x 2
// gas cells of ~3 d, 1200 particles, 1.4 U_mf) is the case in which the gas used to freeze the
// bed: with each particle's drag taken at its fixed cell's void fraction, sub-cell gaps under
// packed slabs are averaged away and the slabs sit motionless, pinned to the cell faces
// (kinetic energy ~1e-22 J, dP constant to 1e-5 of its mean; docs/models/cfd-dem.md).
//
// Independent numbers: the bed's buoyant weight per area (W - B)/A, the plateau a fluidised bed
// carries (10 %); pressure fluctuations, the signature of bubbling (Bi 2007, Chem. Eng. Sci.
// 62:3473; asserted: standard deviation > 1 % of (W - B)/A); and a
// moving bed: the mean particle speed stays above 1 % of U at every sample, i.e. the kinetic
// energy above M (0.01 U)^2 / 2 (a frozen bed is ~13 orders of magnitude below).
//
// Reduced for test time as cfd_dem_util.h (k_n = 100 N/m, DEM step 0.1 t_c); poured by random
// fill and settled 0.2 s without gas, then U = 0.42 m/s (U_mf ~ 0.30 m/s for this bed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd_dem_util.h"

namespace bedlab::cfd {
namespace {

TEST(KeepsMoving, NarrowBedAboveUmfKeepsBubbling) {
  Json j = test::cfd_dem_bed(0.0144, 1200, {0, 0.2}, {0, 0.42});
  j["domain"]["size_m"] = {0.0144, 0.0288, 0.0054};
  j["packing"]["fill_height_m"] = 0.028;
  j["run"]["dt_fraction_of_collision_time"] = 0.1;
  Simulation sim(parse_scene(j));
  RunRecorder rec(sim.scene());
  const double t0 = 0.5, t1 = 0.7, U = 0.42;
  test::run_sampled(sim, rec, t1, 1e-3);
  double mass = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) mass += sim.particles().mass[i];
  const double ke_floor = 0.5 * mass * (0.01 * U) * (0.01 * U);
  double n = 0, s = 0, s2 = 0, ke_min = 1e300;
  for (const auto& x : rec.samples()) {
    if (x.time_s < t0 || x.time_s >= t1) continue;
    const double dp = x.values.at("pressure_drop_Pa");
    n += 1;
    s += dp;
    s2 += dp * dp;
    ke_min = std::min(ke_min, x.values.at("kinetic_energy_J"));
  }
  ASSERT_GT(n, 100);
  const double mean = s / n, sd = std::sqrt(std::max(0.0, (s2 - s * s / n) / (n - 1)));
  const double w = test::buoyant_weight_per_area(sim);
  std::printf("  window %.1f-%.1f s: <dP> = %.2f Pa (W - B)/A = %.2f Pa, sd(dP) = %.3f Pa (%.1f %%), KE min = %.3g J "
              "(floor %.3g J)\n",
              t0, t1, mean, w, sd, 100 * sd / w, ke_min, ke_floor);
  EXPECT_NEAR(mean / w, 1.0, 0.10);
  EXPECT_GT(sd, 0.01 * w) << "dP does not fluctuate: the bed is frozen";
  EXPECT_GT(ke_min, ke_floor) << "the bed stopped moving";
}

}  // namespace
}  // namespace bedlab::cfd
