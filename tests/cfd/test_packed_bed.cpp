// Fixed packed bed (frozen FCC packing, void fraction 0.427, Table 1 box): the pressure
// gradient equals the drag law's own uniform-bed prediction n F_total (computed here
// independently) within 3 % and stays within 20 % of Ergun; the particle-side force balances
// the gas-side pressure drop. An over-packed cell clamps without NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/correlations.h"
#include "cfd_test_util.h"

namespace bedlab::cfd {
namespace {

constexpr double kRho = 1.14, kMu = 1.8e-5, kD = test::kD;
constexpr int kRows = 9;  // bed = the 9 lowest of 21 cell rows (24.7 mm)

// The uniform-bed gradient of each law (common/correlations.h), Pa/m, U superficial.
double beetstra_dpdl(double eps, double U) { return beetstra_pressure_gradient_Pa_per_m(U, eps, kD, kMu, kRho); }
double ergun_dpdl(double eps, double U) { return ergun_pressure_gradient_Pa_per_m(U, eps, kD, kMu, kRho); }
double difelice_dpdl(double eps, double U) {
  const double phi = 1 - eps, vp = std::numbers::pi * kD * kD * kD / 6, re = kRho * U * kD / kMu;
  const double chi = difelice_exponent(re), cd = dallavalle_drag_coefficient(re);
  return phi / vp * 0.5 * cd * kRho * std::numbers::pi * kD * kD / 4 * U * U * std::pow(eps, -chi);  // n F_total
}

struct Bed {
  Scene scene;
  Particles particles;
  std::unique_ptr<World> world;
  std::unique_ptr<CfdGasEffect> gas;
  double eps_bed = 0, height = 0, area = 0;
  Bed(const std::string& drag, const std::string& mapping)
      : scene(parse_scene(test::table1_json(
            {{"dem_substeps", 1}, {"void_fraction_mapping", mapping}, {"simple", {{"tolerance", 1e-8}}}}, drag))) {
    CfdParams p = parse_cfd_params(scene);
    Grid g = make_grid(scene, p);
    test::fcc_bed(g, kRows, kD, 1000, particles);
    test::freeze(particles);
    height = kRows * g.h[1];
    area = g.length(0) * g.length(2);
    eps_bed = 1 - particles.size() * std::numbers::pi * kD * kD * kD / 6 / (area * height);
    world = std::make_unique<World>(World{scene, particles});
    world->dt_s = 1e-3;  // fluid step 1 ms: ~5 gas relaxation times (rho eps / beta ~ 2e-4 s)
    gas = test::make_gas(scene);
  }
  // Run to steady state at U; returns the measured pressure gradient over the bed, Pa/m.
  double steady_dpdl(double U) {
    world->inlet_velocity_m_per_s = U;
    gas->setup(*world);
    double last = 0, dp = 0;
    for (int n = 0; n < 200; ++n) {
      test::call_step(*gas, *world);
      dp = gas->pressure_drop_Pa();
      if (n > 5 && std::abs(dp - last) < 1e-9 * std::abs(dp)) break;
      last = dp;
    }
    return dp / height;
  }
};

TEST(PackedBed, BeetstraPressureDropMatchesItsLawAndErgun) {
  Bed bed("beetstra", "divided");
  ASSERT_NEAR(bed.eps_bed, 0.427, 0.001);
  std::printf("  packed bed eps = %.4f, L = %.2f mm, %zu particles (Beetstra, divided mapping)\n", bed.eps_bed,
              bed.height * 1e3, bed.particles.size());
  std::printf("  U [m/s]  dP/L sim [Pa/m]  law n*F_total  sim/law   Ergun    sim/Ergun  force/dP\n");
  for (double U : {0.03, 0.06, 0.09, 0.12, 0.15, 0.18, 0.21, 0.24}) {
    const double sim = bed.steady_dpdl(U);
    const double law = beetstra_dpdl(bed.eps_bed, U), erg = ergun_dpdl(bed.eps_bed, U);
    const double force = bed.world->diagnostics.at("fluid_force_per_area_Pa") / bed.height;
    std::printf("  %5.2f   %12.1f   %12.1f   %7.4f  %9.1f  %7.4f  %7.4f\n", U, sim, law, sim / law, erg, sim / erg,
                force / sim);
    EXPECT_NEAR(sim / law, 1.0, 0.03) << "U = " << U;
    EXPECT_NEAR(sim / erg, 1.0, 0.20) << "U = " << U;
    EXPECT_NEAR(force / sim, 1.0, 0.03) << "U = " << U;  // particles carry what the gas loses
    EXPECT_EQ(bed.world->diagnostics.at("gas_simple_converged"), 1.0);
    EXPECT_LT(bed.world->diagnostics.at("gas_mass_residual"), 1e-10);
  }
  EXPECT_NEAR(bed.world->diagnostics.at("mean_void_fraction"), bed.eps_bed, 0.01);
}

TEST(PackedBed, CentreMappingGivesTheSameBedPressureDrop) {
  Bed bed("beetstra", "centre");
  const double U = 0.15;
  EXPECT_NEAR(bed.steady_dpdl(U) / beetstra_dpdl(bed.eps_bed, U), 1.0, 0.03);
}

TEST(PackedBed, GidaspowGivesErgunAndDiFeliceItsOwnLaw) {
  Bed g("gidaspow", "divided");
  Bed f("difelice", "divided");
  for (double U : {0.06, 0.24}) {
    EXPECT_NEAR(g.steady_dpdl(U) / ergun_dpdl(g.eps_bed, U), 1.0, 0.03) << "U = " << U;
    EXPECT_NEAR(f.steady_dpdl(U) / difelice_dpdl(f.eps_bed, U), 1.0, 0.03) << "U = " << U;
  }
}

TEST(PackedBed, OverPackedCellClampsAndTheGasStaysFinite) {
  Bed bed("beetstra", "centre");
  // Pile 40 extra particles into one bed cell: solid volume above the cell volume there.
  const std::size_t n0 = bed.particles.size();
  bed.particles.resize(n0 + 40);
  for (std::size_t i = n0; i < bed.particles.size(); ++i) {
    bed.particles.set_sphere(i, kD, 1000);
    bed.particles.pos[i] = Vec3{4.5e-3, 4e-3, 1.3e-3};
    bed.particles.inv_mass[i] = bed.particles.inv_inertia[i] = 0;
  }
  const double dpdl = bed.steady_dpdl(0.2);
  EXPECT_TRUE(std::isfinite(dpdl));
  EXPECT_GE(bed.world->diagnostics.at("gas_clamped_cells"), 1.0);
  for (double p : bed.gas->state().p) ASSERT_TRUE(std::isfinite(p));
  for (const Vec3& f : bed.gas->held_forces()) ASSERT_TRUE(std::isfinite(f.x + f.y + f.z));
  // Still close to the uniform bed: one cell of 180 clamped.
  EXPECT_NEAR(dpdl / beetstra_dpdl(bed.eps_bed, 0.2), 1.0, 0.10);
}

}  // namespace
}  // namespace bedlab::cfd
