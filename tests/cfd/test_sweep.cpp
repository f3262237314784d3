// Reduced U_mf sweep with the seed's hysteresis (the full Table 1 sweep is
// resources/scenes/paper-cfd-dem-sweep.json, run by bench/cfd/sweep.sh): half the Table 1 width
// (14.4 x 5.4 mm) at the full bed height (3072 particles), springs 10x softer (cfd_dem_util.h),
// DEM step 0.1 collision times, poured and settled 0.35 s without gas, then
// U = 0.15, 0.21, 0.24, 0.27, 0.30, 0.36 and back 0.30 .. 0.15 m/s held 0.25 s each (the hold of
// paper-cfd-dem-sweep.json). The recorder (the code behind summary.json) finds the rising and
// falling U_mf where the plateau-averaged dP first reaches 0.95 of the bed weight per area.
// Checks against independent numbers:
//  - both U_mf are found, and rising > falling (the seed: 0.27 > 0.21 m/s);
//  - each lies within 25 % of the U where the Ergun equation at the bed's void fraction (the
//    settled bed before the gas for rising, the de-fluidised bed at the end for falling) gives
//    the bed weight (Beetstra lies 10-18 % above Ergun for these beds, test_packed_bed.cpp, so
//    U_mf is expected somewhat below Ergun's) -- i.e. the hysteresis is the bed's re-packing;
//  - the de-fluidised bed is lower than the poured one by more than 1 % (the seed: 6 %).
// Measured (bedlab-cli run of the same bed, 390 s wall at load 3): rising 0.260, falling
// 0.232 m/s, bed 26.03 -> 25.35 mm (eps 0.4235 -> 0.408). With 0.05 s holds and a shallow
// 1000-particle bed the bed re-packs by 1.5 % only and shows no hysteresis (0.265 / 0.350):
// re-packing needs time in the fluidised state.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd_dem_util.h"
#include "common/correlations.h"

namespace bedlab::cfd {
namespace {

TEST(Sweep, RisingAboveFallingMinimumFluidisationVelocityAfterRepacking) {
  constexpr double kSettle = 0.35, kHold = 0.25;
  const std::vector<double> levels{0.15, 0.21, 0.24, 0.27, 0.30, 0.36, 0.30, 0.27, 0.24, 0.21, 0.18, 0.15};
  std::vector<double> t{0}, u{0};
  for (std::size_t k = 0; k < levels.size(); ++k) {
    t.push_back(kSettle + double(k) * kHold);
    u.push_back(levels[k]);
  }
  const double t_end = t.back() + kHold;
  Json scene = test::cfd_dem_bed(0.0144, 3072, t, u);
  scene["packing"]["fill_height_m"] = 0.055;  // room to pour 3072 particles
  scene["run"]["dt_fraction_of_collision_time"] = 0.1;
  Simulation sim(parse_scene(scene));
  RunRecorder rec(sim.scene());
  test::run_sampled(sim, rec, t_end, 1e-3);

  const double h0 = test::window_mean(rec, "bed_height_m", kSettle - 0.02, kSettle);
  const double e0 = test::window_mean(rec, "bed_void_fraction", kSettle - 0.02, kSettle);
  const double h1 = test::window_mean(rec, "bed_height_m", t_end - 0.02, t_end);
  const double e1 = test::window_mean(rec, "bed_void_fraction", t_end - 0.02, t_end);
  const Json s = rec.summary();
  for (const auto& row : s.at("pressure_drop_table"))
    std::printf("  %-7s U = %.2f m/s  dP = %6.2f Pa\n", row.at("branch").get<std::string>().c_str(),
                row.at("inlet_velocity_m_per_s").get<double>(), row.at("pressure_drop_Pa").get<double>());
  ASSERT_TRUE(s.contains("umf_rising_m_per_s") && s.contains("umf_falling_m_per_s"));
  const double up = s.at("umf_rising_m_per_s"), down = s.at("umf_falling_m_per_s");
  // Ergun U_mf: H * Ergun gradient(U, eps) reaches the buoyant weight per area (bisection).
  const Scene& sc = sim.scene();
  const double w = test::buoyant_weight_per_area(sim);
  auto ergun_umf = [&](double h, double eps) {
    double lo = 0, hi = 1;
    for (int it = 0; it < 60; ++it) {
      const double m = 0.5 * (lo + hi);
      const double dp = h * ergun_pressure_gradient_Pa_per_m(m, eps, sc.particles.diameter_m, sc.gas.viscosity_Pa_s,
                                                             sc.gas.density_kg_per_m3);
      (dp < w ? lo : hi) = m;
    }
    return lo;
  };
  const double erg_up = ergun_umf(h0, e0), erg_down = ergun_umf(h1, e1);
  std::printf("  U_mf rising %.3f (Ergun at eps %.3f: %.3f), falling %.3f m/s (Ergun at eps %.3f: %.3f); bed %.2f -> %.2f mm\n",
              up, e0, erg_up, down, e1, erg_down, h0 * 1e3, h1 * 1e3);
  ASSERT_TRUE(std::isfinite(up) && std::isfinite(down));
  EXPECT_NEAR(up / erg_up, 1.0, 0.25);
  EXPECT_NEAR(down / erg_down, 1.0, 0.25);
  EXPECT_GT(up, down);
  EXPECT_LT(h1, 0.99 * h0);
}

}  // namespace
}  // namespace bedlab::cfd
