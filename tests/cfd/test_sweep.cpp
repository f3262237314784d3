// Reduced U_mf sweep (the full Table 1 sweep is resources/scenes/paper-cfd-dem-sweep.json):
// half the Table 1 width (14.4 x 5.4 mm), 1000 particles poured and settled 0.15 s without
// gas, then U = 0.03, 0.06 .. 0.45 .. 0.03, 0 m/s held 0.05 s each. The recorder (the code
// behind summary.json) finds the rising and falling U_mf where the plateau-averaged dP first
// reaches 0.95 of the bed weight per area. Checks against independent numbers:
//  - both U_mf are found;
//  - each lies within 25 % of the U where the Ergun equation at the bed's void fraction (the
//    settled bed before the gas for rising, the de-fluidised bed at the end for falling) gives
//    the bed weight (Beetstra lies 10-18 % above Ergun for these beds, test_packed_bed.cpp, so
//    U_mf is expected somewhat below Ergun's);
//  - the de-fluidised bed is not higher than the poured, settled bed.
// NOT asserted: the seed's rising > falling (0.27 / 0.21 m/s). Measured here (2026-12-12):
// rising 0.265, falling 0.350 m/s, bed 8.86 -> 8.73 mm. The seed's hysteresis comes from the
// re-packing of its bed (eps 0.42 -> 0.385); this bed re-packs by 1.5 % only, so its falling
// packed-bed line lies on the rising one (dP = 34.8 vs 35.2 Pa at 0.21 m/s) and the falling
// 0.95-crossing is set by the gradual loss of support within 0.05 s holds (dP 0.97 / 0.93 /
// 0.92 W at 0.33 / 0.30 / 0.27 m/s on the way down), noise of +-3 Pa per 0.025 s window.
// With 0.2 s holds (bedlab-cli run of the same bed) the values do not change: 0.265 / 0.349,
// falling shelf 0.93-0.91 W at 0.33-0.27 m/s. Full Table 1 sweep: docs/cfd-dem.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd_dem_util.h"
#include "common/ergun.h"

namespace bedlab::cfd {
namespace {

TEST(Sweep, RisingAndFallingMinimumFluidisationVelocity) {
  constexpr double kSettle = 0.15, kHold = 0.05, kStep = 0.03;
  std::vector<double> t{0}, u{0};
  for (int k = 1; k <= 15; ++k) u.push_back(k * kStep);
  for (int k = 14; k >= 0; --k) u.push_back(k * kStep);
  for (std::size_t k = 1; k < u.size(); ++k) t.push_back(kSettle + (k - 1) * kHold);
  const double t_end = t.back() + kHold;
  Simulation sim(parse_scene(test::cfd_dem_bed(0.0144, 1000, t, u)));
  RunRecorder rec(sim.scene());
  test::run_sampled(sim, rec, t_end, 5e-4);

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
  EXPECT_LE(h1, h0);
}

}  // namespace
}  // namespace bedlab::cfd
