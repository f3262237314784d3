// Fluidised plateau with the DEM: above U_mf the time-averaged pressure drop should equal the
// bed's weight minus buoyancy over the cross-section, N m g (1 - rho_g / rho_p) / A, within 5 %.
// DISABLED: it does not hold yet. Measured (this reduced bed, t = 0.1..0.45 s): <dP> = 36.9 /
// 36.3 Pa and <fluid force>/A = 38.7 / 37.7 Pa at U = 0.33 / 0.45 m/s against 46.2 Pa; the
// distributor (bottom wall) carries ~7 Pa (16 %) on average and the gas-side pressure drop is
// 4 % below the particle-side fluid force (0.03 % in the packed bed). With the Table 1 depth
// (9 rows, U = 0.45): 111.9 / 122.7 Pa against 138.5 Pa, bottom wall 11.8 Pa. Run it with
// --gtest_also_run_disabled_tests; it prints the force budget.
// Unchanged (36.94 / 38.67 Pa at U = 0.33) after the face/inlet pressures were made half-cell
// momentum-consistent (test_hovering.cpp: dP = force to 0.03 % with lateral flow in the inlet
// cell), so the bottom half-cell is not the cause. A settled random-fill bed (teach-bubbles,
// U = 0.45) reaches 99 % of the weight; suspect the FCC start (bottom layer starts 0.11 mm
// into the distributor, ordered lattice) or the bed staying packed (eps 0.463 at U = 0.33).
// Reduced Table 1 bed so the test runs in minutes: full cross-section, 1920 particles in 3 cell
// rows (eps = 0.427 FCC start), and springs 10x softer (k_n = 100 N/m, 3.2x larger dt): the
// plateau is a force balance and does not depend on k_n. The DEM effects are built through
// their registry entries and stepped in the engine's order (engine/effect.h) with "gas:cfd".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cfd_test_util.h"
#include "dem/dem_effects.h"
#include "dem/integrator.h"

namespace bedlab::cfd {
namespace {

constexpr double kKn = 100;          // N/m
constexpr int kRows = 3;             // bed cell rows
constexpr double kAverageFrom = 0.1, kEnd = 0.45;  // s

struct CfdDem {
  Scene scene;
  Particles p;
  EffectPlanList plan;
  std::vector<std::unique_ptr<Effect>> effects;
  std::unique_ptr<World> world;
  CfdGasEffect* gas = nullptr;
  bool rotation = false;

  static Json scene_json() {
    Json j = test::table1_json(Json{{"cells", {10, 21, 2}}});
    j["particles"]["material"] = {{"kn_N_per_m", kKn}, {"kt_N_per_m", 0.5 * kKn}};
    return j;
  }
  explicit CfdDem(double U) : scene(parse_scene(scene_json())) {
    scene.walls.face[2] = "wall";  // particles rest on the distributor, the gas enters through it
    scene.walls.face[3] = "wall";  // and stay in the box (the gas leaves through the top)
    // dt = 0.05 collision times, t_c = pi sqrt(m / 2 / k_n) for the 0.9 mm pair.
    scene.run.dt_s = 0.05 * test::kPi * std::sqrt(0.5 * 1000 * test::kPi * std::pow(test::kD, 3) / 6 / kKn);
    std::vector<EffectEntry> entries{dem::gravity_entry(), dem::contacts_entry(), dem::friction_entry(),
                                     dem::rotation_entry(), dem::walls_entry()};
    for (const auto& e : effect_entries()) entries.push_back(e);
    for (const auto& e : entries) {
      EffectPlan pl{e.name, false, ""};
      pl.built = e.wanted(scene, pl.why);
      plan.push_back(pl);
      if (pl.name == "rotation") rotation = pl.built;
    }
    for (std::size_t k = 0; k < entries.size(); ++k)
      if (plan[k].built && entries[k].make) effects.push_back(entries[k].make(scene, plan));
    for (auto& e : effects)
      if (e->name() == "gas:cfd") gas = static_cast<CfdGasEffect*>(e.get());
    test::fcc_bed(make_grid(scene, parse_cfd_params(scene)), kRows, test::kD, 1000, p);
    world = std::make_unique<World>(World{scene, p});
    world->dt_s = scene.run.dt_s;
    world->inlet_velocity_m_per_s = U;
    dem::zero_forces(p);
    for (auto& e : effects) e->setup(*world);
    for (auto& e : effects) e->add_forces(*world);
  }
  void step() {
    dem::kick_drift(p, world->dt_s, rotation);
    dem::zero_forces(p);
    for (auto& e : effects) e->add_forces(*world);
    dem::kick(p, world->dt_s, rotation);
    for (auto& e : effects) e->end_step(*world);
    ++world->step;
    world->time_s = world->step * world->dt_s;
  }
  double buoyant_weight_per_area() const {
    double m = 0, v = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      m += p.mass[i];
      v += 4.0 / 3.0 * test::kPi * std::pow(p.radius[i], 3);
    }
    return (m - scene.gas.density_kg_per_m3 * v) * 9.81 / (scene.box_m.x * scene.box_m.z);
  }
};

TEST(FluidisedBed, DISABLED_PlateauPressureDropIsBuoyantWeightOverArea) {
  for (double U : {0.33, 0.45}) {
    CfdDem sim(U);
    ASSERT_NE(sim.gas, nullptr);
    const double expect = sim.buoyant_weight_per_area();
    double sum_dp = 0, sum_f = 0, mom0 = 0, sum_bot = 0;
    long n = 0;
    auto momentum = [&sim] {
      double m = 0;
      for (std::size_t i = 0; i < sim.p.size(); ++i) m += sim.p.mass[i] * sim.p.vel[i].y;
      return m;
    };
    while (sim.world->time_s < kEnd) {
      sim.step();
      if (n == 0) mom0 = momentum();
      if (sim.world->time_s > kAverageFrom) {
        sum_dp += sim.world->diagnostics.at("pressure_drop_Pa");
        sum_f += sim.world->diagnostics.at("fluid_force_per_area_Pa");
        double bot = 0;  // distributor load from the overlaps (spring part only)
        for (std::size_t i = 0; i < sim.p.size(); ++i)
          if (sim.p.pos[i].y < sim.p.radius[i]) bot += kKn * (sim.p.radius[i] - sim.p.pos[i].y);
        sum_bot += bot / (sim.scene.box_m.x * sim.scene.box_m.z);
        ++n;
      }
    }
    const double dp = sum_dp / n, f = sum_f / n;
    // Momentum balance of the particles over the window: <F_fluid>/A - (W - B)/A = dP_y / (A T).
    const double dmom = (momentum() - mom0) / ((kEnd - kAverageFrom) * sim.scene.box_m.x * sim.scene.box_m.z);
    std::printf("  particle momentum change over the window / (A T) = %.2f Pa, bottom wall load / A = %.2f Pa\n", dmom,
                sum_bot / n);
    std::printf("  U = %.2f m/s: <dP> = %.2f Pa, <fluid force>/A = %.2f Pa, (W - B)/A = %.2f Pa, eps = %.3f\n", U, dp,
                f, expect, sim.world->diagnostics.at("mean_void_fraction"));
    EXPECT_NEAR(dp / expect, 1.0, 0.05) << "U = " << U;
    EXPECT_NEAR(f / expect, 1.0, 0.05) << "U = " << U;
  }
}

}  // namespace
}  // namespace bedlab::cfd
