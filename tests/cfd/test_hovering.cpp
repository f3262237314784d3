// Hovering beds: particles held in place (frozen, optionally with a prescribed velocity that
// the integrator never applies) in laterally non-uniform packings, gas run to steady state.
// With negligible gas inertia the steady gas momentum balance over the whole box is
// dP * A = sum of the fluid forces on the particles (drag + pressure gradient), whatever the
// void-fraction pattern; a uniform dilute bed also gives the drag law's n F_total.
// Independent numbers: global momentum conservation (2 %; the interpolated particle-side drag differs from the
// per-cell gas-side drag by ~1 % in dilute beds) and Beetstra eq. (11) (3 %).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "common/correlations.h"
#include "cfd_test_util.h"

namespace bedlab::cfd {
namespace {

constexpr double kRho = 1.14, kMu = 1.8e-5, kD = test::kD;

struct Hover {
  Scene scene;
  Particles p;
  std::unique_ptr<World> world;
  std::unique_ptr<CfdGasEffect> gas;
  Grid g;
  // keep(i) decides which FCC sites of a 3-row bed stay; v: the held particle velocity.
  template <class Keep>
  Hover(Keep keep, double vy)
      : scene(parse_scene(test::table1_json({{"dem_substeps", 1}, {"simple", {{"tolerance", 1e-9}}}}))) {
    g = make_grid(scene, parse_cfd_params(scene));
    Particles all;
    test::fcc_bed(g, 3, kD, 1000, all);
    std::size_t n = 0;
    for (std::size_t i = 0; i < all.size(); ++i) n += keep(i, all.pos[i]) ? 1 : 0;
    p.resize(n);
    n = 0;
    for (std::size_t i = 0; i < all.size(); ++i)
      if (keep(i, all.pos[i])) {
        p.pos[n] = all.pos[i];
        p.set_sphere(n, kD, 1000);
        p.id[n] = static_cast<std::int64_t>(n);
        p.vel[n] = Vec3{0, vy, 0};
        ++n;
      }
    test::freeze(p);
    world = std::make_unique<World>(World{scene, p});
    world->dt_s = 1e-3;
    gas = test::make_gas(scene);
  }
  void run(double U) {
    world->inlet_velocity_m_per_s = U;
    gas->setup(*world);
    double last = 0;
    for (int n = 0; n < 400; ++n) {
      test::call_step(*gas, *world);
      const double dp = gas->pressure_drop_Pa();
      if (n > 5 && std::abs(dp - last) < 1e-10 * std::abs(dp)) break;
      last = dp;
    }
  }
  double dp() const { return gas->pressure_drop_Pa(); }
  double force() const { return world->diagnostics.at("fluid_force_per_area_Pa"); }
};

TEST(HoveringBed, GasPressureDropEqualsParticleForceForNonUniformBeds) {
  const double h = 0.0288 / 10, W = 0.0288;
  struct Case {
    const char* name;
    std::function<bool(std::size_t, const Vec3&)> keep;
    double vy;
  };
  const Case cases[] = {
      {"bottom row half empty (lateral flow in the inlet cell)", [&](std::size_t, const Vec3& x) { return !(x.y < h && x.x > W / 2); }, 0.0},
      {"upper rows half empty", [&](std::size_t, const Vec3& x) { return !(x.y > h && x.x > W / 2); }, 0.0},
      {"dilute (half the sites), moving up 0.05 m/s", [](std::size_t i, const Vec3&) { return i % 4 < 2; }, 0.05},
      {"bottom row half empty, moving up 0.05 m/s", [&](std::size_t, const Vec3& x) { return !(x.y < h && x.x > W / 2); }, 0.05},
  };
  for (const Case& c : cases) {
    Hover b(c.keep, c.vy);
    b.run(0.3);
    std::printf("  %-55s dP = %8.3f Pa, force/A = %8.3f Pa, ratio %.4f\n", c.name, b.dp(), b.force(), b.dp() / b.force());
    EXPECT_NEAR(b.dp() / b.force(), 1.0, 0.02) << c.name;
  }
}

TEST(HoveringBed, UniformDiluteBedGivesTheDragLaw) {
  Hover b([](std::size_t i, const Vec3&) { return i % 4 < 2; }, 0.0);
  const double U = 0.3;
  b.run(U);
  const double H = 3 * b.g.h[1], A = b.g.length(0) * b.g.length(2), vp = std::numbers::pi * kD * kD * kD / 6;
  const double eps = 1 - b.p.size() * vp / (A * H);
  const double law = (1 - eps) / vp * 3 * std::numbers::pi * kMu * kD * U * beetstra_normalised_drag(eps, kRho * U * kD / kMu) / eps * H;
  std::printf("  dilute bed eps = %.3f: dP = %.3f Pa, force/A = %.3f Pa, Beetstra n F_total H = %.3f Pa\n", eps, b.dp(),
              b.force(), law);
  EXPECT_NEAR(b.dp() / law, 1.0, 0.03);
  EXPECT_NEAR(b.force() / law, 1.0, 0.03);
}

}  // namespace
}  // namespace bedlab::cfd
