// A CFD-DEM bed above U_mf keeps moving. A narrow, thin bed (16 d x 6 d cross-section, 5 x 10 x 2
// gas cells of ~3 d, 1200 particles, just above U_mf to 1.4 U_mf) is the case in which the gas used to freeze the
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

struct Window {
  double mean_dp = 0, sd_dp = 0, ke_min = 0, ke_floor = 0, w = 0;
};
// The narrow bed at inlet U from 0.2 s with gas.cfd.particle_void_fraction `peps`, statistics over [t0, t1).
Window narrow_bed(double U, double t0, double t1, const char* peps = "centred_box") {
  Json j = test::cfd_dem_bed(0.0144, 1200, {0, 0.2}, {0, U});
  j["gas"]["cfd"]["particle_void_fraction"] = peps;
  j["domain"]["size_m"] = {0.0144, 0.0288, 0.0054};
  j["packing"]["fill_height_m"] = 0.028;
  j["run"]["dt_fraction_of_collision_time"] = 0.1;
  Simulation sim(parse_scene(j));
  RunRecorder rec(sim.scene());
  test::run_sampled(sim, rec, t1, 1e-3);
  double mass = 0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i) mass += sim.particles().mass[i];
  Window r;
  r.ke_floor = 0.5 * mass * (0.01 * U) * (0.01 * U);
  double n = 0, s = 0, s2 = 0;
  r.ke_min = 1e300;
  for (const auto& x : rec.samples()) {
    if (x.time_s < t0 || x.time_s >= t1) continue;
    const double dp = x.values.at("pressure_drop_Pa");
    n += 1;
    s += dp;
    s2 += dp * dp;
    r.ke_min = std::min(r.ke_min, x.values.at("kinetic_energy_J"));
  }
  EXPECT_GT(n, 100);
  r.mean_dp = s / n;
  r.sd_dp = std::sqrt(std::max(0.0, (s2 - s * s / n) / (n - 1)));
  r.w = test::buoyant_weight_per_area(sim);
  std::printf("  U = %.2f m/s, window %.1f-%.1f s: <dP> = %.2f Pa (W - B)/A = %.2f Pa, sd(dP) = %.3f Pa (%.1f %%), "
              "KE min = %.3g J (floor %.3g J)\n",
              U, t0, t1, r.mean_dp, r.w, r.sd_dp, 100 * r.sd_dp / r.w, r.ke_min, r.ke_floor);
  return r;
}

TEST(KeepsMoving, NarrowBedAboveUmfKeepsBubbling) {
  const Window r = narrow_bed(0.42, 0.5, 0.7);
  EXPECT_NEAR(r.mean_dp / r.w, 1.0, 0.10);
  EXPECT_GT(r.sd_dp, 0.01 * r.w) << "dP does not fluctuate: the bed is frozen";
  EXPECT_GT(r.ke_min, r.ke_floor) << "the bed stopped moving";
}

// Just above U_mf (~0.30 m/s here) the same bed freezes into slabs with a gap pinned under a cell
// face with the default centred_box: at U = 0.31 and 0.36 m/s the kinetic energy over 0.8-1.0 s is
// 5e-23 and 9e-26 J and dP constant (sd 0.000 Pa), because the particles above the gap take their
// interstitial velocity from the gap's dilute cell. With paired_box (the interstitial velocity over
// the drag's void fraction) both keep moving (KE >= 3.7e-8 J, sd(dP) 8.4 and 10.3 % of (W - B)/A).
TEST(KeepsMoving, NarrowBedJustAboveUmfKeepsMovingWithPairedBox) {
  for (double U : {0.31, 0.36}) {
    const Window r = narrow_bed(U, 0.8, 1.0, "paired_box");
    EXPECT_NEAR(r.mean_dp / r.w, 1.0, 0.10) << "U = " << U;
    EXPECT_GT(r.sd_dp, 0.01 * r.w) << "U = " << U << ": dP does not fluctuate, the bed is frozen";
    EXPECT_GT(r.ke_min, r.ke_floor) << "U = " << U << ": the bed stopped moving";
  }
}

}  // namespace
}  // namespace bedlab::cfd

namespace bedlab::cfd {
// The guard for the case above: a bed fewer than 10 cells wide with the centred-box void fraction
// gets a warning naming the field (the one measured to freeze is 5 cells wide); the Table 1
// width (10 cells) and paired_box get none.
TEST(KeepsMoving, NarrowCentredBoxBedIsWarnedAbout) {
  auto warnings = [](double width_m, const char* peps) {
    Json j = test::cfd_dem_bed(width_m, 600, {0, 0.2}, {0, 0.42});
    j["gas"]["cfd"]["particle_void_fraction"] = peps;
    j["domain"]["size_m"] = {width_m, 0.0288, 0.0054};
    j["packing"]["fill_height_m"] = 0.028;
    return Simulation(parse_scene(j)).warnings();
  };
  const auto narrow = warnings(0.0144, "centred_box");  // 16 d / 3 d -> 5 cells
  ASSERT_EQ(narrow.size(), 1u);
  EXPECT_EQ(narrow[0].rfind("gas.cfd.particle_void_fraction:", 0), 0u) << narrow[0];
  EXPECT_NE(narrow[0].find("5 gas cells wide"), std::string::npos) << narrow[0];
  EXPECT_TRUE(warnings(0.0144, "paired_box").empty());
  EXPECT_TRUE(warnings(0.0288, "centred_box").empty());  // Table 1 width: 10 cells
}
}  // namespace bedlab::cfd
