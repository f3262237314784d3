// Fluidised plateau: above U_mf the time-averaged pressure drop equals the bed's weight minus
// buoyancy over the cross-section, (sum m_p - rho_g sum V_p) g / A, within 5 % (the issue's
// criterion; 147 Pa for Table 1, 46.2 Pa for this bed).
//
// The bed: Table 1 cross-section (28.8 x 5.4 mm), 1920 particles (1/3.2 of Table 1) poured by
// random fill and settled 0.15 s without gas, then U = 0.33 m/s and U = 0.45 m/s for 0.2 s
// each; each level is averaged over its second half (the recorder's plateau rule, as in
// bedlab-cli's summary.json).
//
// Why not the earlier FCC start (-20 %): the FCC lattice's bottom sites sat 0.107 mm (0.12 d)
// inside the distributor, 0.011 N of spring force, ~2900 particle weights at k_n = 100 N/m, so the
// bottom layer was shot up at the first step; on average the distributor then carried 7 Pa of
// the 46.2 Pa (measured by the previous version of this test) and dP was 36.9 Pa. The same
// particle count poured and settled gives 45.7 Pa (-1.1 %). The pressure-drop definition
// (inlet plane minus outlet) and model A's particle force were not the cause:
// test_hovering.cpp shows dP = the particle force to 0.03 %.
#include <gtest/gtest.h>

#include <cstdio>

#include "cfd_dem_util.h"

namespace bedlab::cfd {
namespace {

TEST(FluidisedBed, PlateauPressureDropIsBuoyantWeightOverArea) {
  Simulation sim(parse_scene(test::cfd_dem_bed(0.0288, 1920, {0, 0.15, 0.35}, {0, 0.33, 0.45})));
  RunRecorder rec(sim.scene());
  test::run_sampled(sim, rec, 0.55, 5e-4);
  const double expect = test::buoyant_weight_per_area(sim);
  const struct {
    double u, t0, t1;
  } levels[] = {{0.33, 0.25, 0.35}, {0.45, 0.45, 0.55}};
  for (const auto& l : levels) {
    const double dp = test::window_mean(rec, "pressure_drop_Pa", l.t0, l.t1);
    const double f = test::window_mean(rec, "fluid_force_per_area_Pa", l.t0, l.t1);
    const double eps = test::window_mean(rec, "bed_void_fraction", l.t0, l.t1);
    std::printf("  U = %.2f m/s: <dP> = %.2f Pa, <fluid force>/A = %.2f Pa, (W - B)/A = %.2f Pa, bed eps = %.3f\n", l.u,
                dp, f, expect, eps);
    EXPECT_NEAR(dp / expect, 1.0, 0.05) << "U = " << l.u;
    EXPECT_NEAR(f / expect, 1.0, 0.05) << "U = " << l.u;
  }
  // The recorder's dP(U) table (what summary.json reports) holds the same plateau values.
  const Json s = rec.summary();
  int rows = 0;
  for (const auto& row : s.at("pressure_drop_table"))
    if (row.at("inlet_velocity_m_per_s").get<double>() > 0.3) {
      EXPECT_NEAR(row.at("pressure_drop_Pa").get<double>() / expect, 1.0, 0.05);
      ++rows;
    }
  EXPECT_EQ(rows, 2);
}

}  // namespace
}  // namespace bedlab::cfd
