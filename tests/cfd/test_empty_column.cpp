// Empty column: plug flow, zero pressure drop, per-cell mass conservation (also with a void
// fraction that changes in time), the pressure needed to accelerate the gas column, and with
// no-slip walls the developed laminar flow of a rectangular duct.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "cfd_test_util.h"

namespace bedlab::cfd {
namespace {

struct Column {
  Scene scene;
  Particles particles;
  std::unique_ptr<World> world;
  std::unique_ptr<CfdGasEffect> gas;
  explicit Column(const Json& cfd, double dt = 1e-4) : scene(parse_scene(test::table1_json(cfd))) {
    world = std::make_unique<World>(World{scene, particles});
    world->dt_s = dt;
    world->inlet_velocity_m_per_s = 0.3;
    gas = test::make_gas(scene);
    gas->setup(*world);
  }
  double max_rel_imbalance() const {
    double worst = 0;
    for (double r : gas->mass_imbalance_kg_per_s()) worst = std::max(worst, std::abs(r));
    return worst / gas->reference_mass_flow_kg_per_s();
  }
};

TEST(EmptyColumn, UniformPlugFlowZeroPressureDropMassConserved) {
  Column c(Json{{"dem_substeps", 1}});
  const double U = 0.3;
  for (int n = 0; n < 10; ++n) test::call_step(*c.gas, *c.world);
  const GasState& s = c.gas->state();
  for (double v : s.vel[1]) EXPECT_NEAR(v, U, 1e-12 * U);  // eps = 1: interstitial = superficial
  for (double u : s.vel[0]) EXPECT_NEAR(u, 0, 1e-12 * U);
  for (double w : s.vel[2]) EXPECT_NEAR(w, 0, 1e-12 * U);
  // Zero within the solver tolerance: 1e-6 (SIMPLE) of the dynamic head rho U^2 = 0.1 Pa.
  EXPECT_NEAR(c.gas->pressure_drop_Pa(), 0.0, 1e-6 * 1.14 * U * U);
  EXPECT_NEAR(c.world->diagnostics.at("pressure_drop_Pa"), 0.0, 1e-6 * 1.14 * U * U);
  EXPECT_LT(c.max_rel_imbalance(), 1e-10);
  std::printf("  empty column U = 0.3 m/s: dP = %.3e Pa, max cell mass residual %.3e (relative), %g SIMPLE its\n",
              c.gas->pressure_drop_Pa(), c.max_rel_imbalance(), c.world->diagnostics.at("gas_simple_iterations"));
  EXPECT_DOUBLE_EQ(c.world->diagnostics.at("mean_void_fraction"), 1.0);
  EXPECT_EQ(c.world->diagnostics.at("gas_simple_converged"), 1.0);
}

TEST(EmptyColumn, AcceleratingColumnNeedsRhoLdUdt) {
  // Incompressible plug flow: U jumps from 0.1 to 0.3 m/s in one implicit step, so
  // Delta p = rho L (U1 - U0) / dt = 1.14 * 0.0576 * 0.2 / 1e-4 = 131.3 Pa; then 0 again.
  Column c(Json{{"dem_substeps", 1}, {"simple", {{"tolerance", 1e-9}}}});
  c.world->inlet_velocity_m_per_s = 0.1;
  for (int n = 0; n < 3; ++n) test::call_step(*c.gas, *c.world);
  c.world->inlet_velocity_m_per_s = 0.3;
  test::call_step(*c.gas, *c.world);
  const double expect = 1.14 * 0.0576 * 0.2 / 1e-4;
  EXPECT_NEAR(c.gas->pressure_drop_Pa() / expect, 1.0, 1e-6);
  std::printf("  U 0.1 -> 0.3 m/s in one 1e-4 s step: dP = %.6f Pa (rho L dU/dt = %.6f Pa)\n", c.gas->pressure_drop_Pa(),
              expect);
  EXPECT_LT(c.max_rel_imbalance(), 1e-10);
  test::call_step(*c.gas, *c.world);
  EXPECT_NEAR(c.gas->pressure_drop_Pa(), 0.0, 1e-6 * expect);
}

TEST(EmptyColumn, MassConservedPerCellWhileTheVoidFractionChanges) {
  // A slab of particles rising at 5 cm/s through the column: continuity with d(eps)/dt must
  // hold in every cell to 1e-10 of the inlet flow after each fluid step.
  Column c(Json{{"dem_substeps", 1}});
  Particles& p = c.particles;
  const Grid g = c.gas->state().grid;
  p.resize(0);
  Particles lattice;
  test::fcc_bed(g, 2, test::kD, 1000, lattice);
  p = lattice;
  for (auto& x : p.pos) x.y += 0.01;
  test::freeze(p);
  c.gas->setup(*c.world);
  double worst = 0;
  for (int n = 0; n < 20; ++n) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      p.vel[i] = Vec3{0, 0.05, 0};
      p.pos[i].y += 0.05 * c.world->dt_s;  // prescribed motion, moved between fluid steps
    }
    test::call_step(*c.gas, *c.world);
    worst = std::max(worst, c.max_rel_imbalance());
    EXPECT_EQ(c.world->diagnostics.at("gas_simple_converged"), 1.0);
  }
  EXPECT_LT(worst, 1e-10);
  std::printf("  rising slab: max cell mass residual incl. d(eps)/dt over 20 steps %.3e (relative)\n", worst);
  // The void fraction did change (the test is not trivial): some cell moved by > 1e-3.
  double change = 0;
  const GasState& s = c.gas->state();
  for (int k = 0; k < g.cells(); ++k) change = std::max(change, std::abs(s.eps[k] - s.eps_old[k]));
  EXPECT_GT(change, 1e-4);
}


// gas.cfd.wall = "no_slip": the empty Table 1 column (28.8 x 5.4 mm cross-section, 16 x 40 x 5
// cells, U = 0.3 m/s, Re = U 2b / nu = 102) develops the laminar flow of a rectangular duct. Its
// pressure gradient in the upper half (developed: the entry length ~0.06 Re 2b = 33 mm is below
// it) against the duct's series solution (White, Viscous Fluid Flow, eq. 3-48): with half-widths
// a = 14.4 mm, b = 2.7 mm, U = b^2 G / (3 mu) [1 - 192 b / (pi^5 a) sum_{n odd} tanh(n pi a / 2b) / n^5].
// Five cells across 2b resolve the parabola to a few per cent (the wall's half cell is linear):
// tolerance 6 %. Free slip keeps plug flow (gradient 0).
TEST(EmptyColumn, NoSlipWallsGiveTheLaminarDuctPressureGradient) {
  const double U = 0.3, mu = 1.8e-5, a = 0.0144, b = 0.0027;
  auto gradient = [&](const char* wall) {
    Column c(Json{{"cells", {16, 40, 5}}, {"wall", wall}, {"fluid_dt_s", 1e-3}, {"simple", {{"tolerance", 1e-9}}}}, 1e-3);
    for (int n = 0; n < 1200; ++n) test::call_step(*c.gas, *c.world);
    const GasState& s = c.gas->state();
    const Grid& g = s.grid;
    auto row_mean = [&](int j) {
      double sum = 0;
      for (int k = 0; k < g.n[2]; ++k)
        for (int i = 0; i < g.n[0]; ++i) sum += s.p[g.cell({i, j, k})];
      return sum / (g.n[0] * g.n[2]);
    };
    const int j0 = 24, j1 = 36;
    return (row_mean(j0) - row_mean(j1)) / ((j1 - j0) * g.h[1]);  // -dp/dy, Pa/m
  };
  double sum = 0;
  for (int n = 1; n < 200; n += 2) sum += std::tanh(n * std::numbers::pi * a / (2 * b)) / std::pow(n, 5);
  const double bracket = 1 - 192 * b / (std::pow(std::numbers::pi, 5) * a) * sum;
  const double G = 3 * mu * U / (b * b * bracket);
  const double g_noslip = gradient("no_slip"), g_free = gradient("free_slip");
  std::printf("  duct 28.8 x 5.4 mm, U = 0.3 m/s: -dp/dy %.2f Pa/m (no slip) vs %.2f Pa/m (series), ratio %.4f; free slip %.3g Pa/m\n",
              g_noslip, G, g_noslip / G, g_free);
  EXPECT_NEAR(g_noslip / G, 1.0, 0.06);
  EXPECT_NEAR(g_free, 0.0, 1e-3 * G);
}

}  // namespace
}  // namespace bedlab::cfd
