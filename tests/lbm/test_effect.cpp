// gas:lbm effect: scene validation, unit refusals, SI coupling on a frozen sphere array.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/correlations.h"
#include "common/errors.h"
#include "lbm/lattice.h"
#include "lbm/lbm_effect.h"
#include "lbm/lbm_params.h"
#include "lbm/units.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::lbm;

namespace {

std::string field_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    std::printf("  refused: %s\n", e.what());
    return e.field();
  }
  return "(accepted)";
}
}  // namespace

TEST(LbmEffect, ValidatesGasLbmSection) {
  EXPECT_EQ(field_of([] { parse_lbm_params(Json{{"bogus", 1}}, 0.3); }), "gas.lbm.bogus");
  EXPECT_EQ(field_of([] { parse_lbm_params(Json{{"collision", "mrt"}}, 0.3); }), "gas.lbm.collision");
  EXPECT_EQ(field_of([] { parse_lbm_params(Json{{"cells_per_diameter", 1}}, 0.3); }), "gas.lbm.cells_per_diameter");
  EXPECT_EQ(field_of([] { parse_lbm_params(Json{{"solid_term", "sc9"}}, 0.3); }), "gas.lbm.solid_term");
  // The seed's printed solid term diverges on fully covered nodes (test_psm_wall_position.cpp): refused.
  EXPECT_EQ(field_of([] { parse_lbm_params(Json{{"solid_term", "seed_printed"}}, 0.3); }), "gas.lbm.solid_term");
  LbmParams p = parse_lbm_params(Json{{"collision", "trt"}, {"precision", "float"}, {"solid_term", "owen_sc3"}}, 0.3);
  EXPECT_EQ(p.collision, Collision::TRT);
  EXPECT_TRUE(p.single_precision);
  EXPECT_DOUBLE_EQ(p.expected_max_velocity_m_per_s, 0.9);
  Scene sc;
  std::string why;
  EXPECT_FALSE(gas_entry().wanted(sc, why));
  sc.gas.model = GasModel::Lbm;
  EXPECT_TRUE(gas_entry().wanted(sc, why));
  EXPECT_EQ(gas_entry().name, "gas:lbm");
}

TEST(LbmEffect, RefusesTauTooCloseToOneHalf) {
  // tau - 1/2 = 0.001 (fixed dt: dt = 0.001 dx^2 / (3 nu)) is refused for BGK (limit 0.01) and TRT
  // (limit 0.002), naming gas.lbm.cells_per_diameter.
  for (Collision c : {Collision::BGK, Collision::TRT}) {
    UnitInputs in;
    in.collision = c;
    in.cells_per_diameter = 4;
    const double dx = in.diameter_m / 4, nu = in.viscosity_Pa_s / in.density_kg_per_m3;
    in.dem_dt_s = 0.001 * dx * dx / (3 * nu);
    in.coupling_interval = 1;
    in.expected_max_velocity_m_per_s = 0.3;
    EXPECT_EQ(field_of([&] { derive_units(in); }), "gas.lbm.cells_per_diameter");
  }
  // A Mach-limit violation names the coupling interval.
  UnitInputs in;
  in.coupling_interval = 1000;
  EXPECT_EQ(field_of([&] { derive_units(in); }), "gas.lbm.coupling_interval");
  // Table 1 at N = 4 with BGK: Re_g = 14 > 10, refused; TRT accepted.
  in = UnitInputs{};
  in.cells_per_diameter = 4;
  in.expected_max_velocity_m_per_s = 0.9;
  in.dem_dt_s = 2.17e-6;
  EXPECT_EQ(field_of([&] { derive_units(in); }), "gas.lbm.cells_per_diameter");
  in.collision = Collision::TRT;
  EXPECT_EQ(field_of([&] { derive_units(in); }), "(accepted)");
  // Table 1 at N = 6, U_max = 0.9 m/s, dt_DEM = 2.17e-6 s: auto coupling, tau - 1/2 in range.
  in = UnitInputs{};
  in.expected_max_velocity_m_per_s = 0.9;
  in.dem_dt_s = 2.17e-6;
  Units u = derive_units(in);
  std::printf("Table 1 N=6: dx %.3e m dt %.3e s (k = %d) tau %.4f Ma %.3f\n", u.dx_m, u.dt_s,
              u.dem_steps_per_lbm_step, u.tau, u.mach());
  EXPECT_LE(u.lattice_velocity_max, 0.1 + 1e-12);
  EXPECT_NEAR(u.dt_s, u.dem_steps_per_lbm_step * 2.17e-6, 1e-15);
}

TEST(LbmEffect, CollisionsAtTheirGridReynoldsLimitStayBounded) {
  // At the accepted limit Re_g = u_max / nu = 10 (BGK) / 25 (TRT), with u_max = 3 U_inlet as the
  // effect assumes, an impulsively started Zou-He channel stays finite and below 3 U after 3000 steps.
  // TRT with both Lambda values the scenes use: 3/16 (default) and 0.01 (paper scenes; measured max
  // |u| 0.0566 against 0.0326 for 3/16 at U = 0.02: less damping, still bounded).
  struct Variant { Collision c; double magic; };
  for (Variant var : {Variant{Collision::BGK, 0}, Variant{Collision::TRT, 3.0 / 16}, Variant{Collision::TRT, 0.01}}) {
    const Collision c = var.c;
    const double U = c == Collision::BGK ? 0.1 / 3 : 0.02;
    const double nu = 3 * U / (c == Collision::BGK ? kMaxGridReynoldsBgk : kMaxGridReynoldsTrt);
    LatticeSpec s;
    s.nx = 12; s.ny = 24; s.nz = 12;
    s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::NoSlip, Bc::NoSlip};
    s.collision = c;
    s.tau = 0.5 + 3 * nu;
    if (c == Collision::TRT) s.trt_magic = var.magic;
    Lattice<double> lat(s);
    lat.fill_equilibrium(0, {});
    lat.set_inlet_velocity({0, U, 0});
    for (int k = 0; k < 3000; ++k) lat.step();
    double umax = 0;
    for (int y = 0; y < s.ny; ++y)
      for (int x = 0; x < s.nx; ++x) {
        auto m = lat.macroscopic(x, y, 6);
        ASSERT_TRUE(std::isfinite(m.ux + m.uy + m.uz));
        umax = std::max(umax, std::hypot(m.ux, m.uy, m.uz));
      }
    std::printf("%s (Lambda %.4f) at Re_g limit (tau - 1/2 = %.4f, U = %.4f): max |u| %.4f\n",
                c == Collision::BGK ? "BGK" : "TRT", var.magic, s.tau - 0.5, U, umax);
    EXPECT_LT(umax, 3 * U);
  }
}

TEST(LbmEffect, FrozenSphereSlabPressureDropNearZickHomsy) {
  // 2 x 4 x 2 frozen spheres on a simple-cubic lattice (phi = 0.125, spacing 10 cells), x and z
  // periodic (open), Zou-He inlet/outlet in y: pressure_drop_Pa * A = 16 F with
  // F = 6 pi mu a U K, K = 4.292 (Zick & Homsy 1982). PSM at 6.2 cells per diameter is low by
  // ~15-20 % (periodic test); tolerance 25 %.
  Scene sc;
  const double d = 0.9e-3, phi = 0.125, Lc = d * std::cbrt(std::numbers::pi / (6 * phi));
  sc.particles.diameter_m = d;
  sc.box_m = {2 * Lc, 10 * Lc, 2 * Lc};
  sc.walls.face = {"open", "open", "open", "open", "open", "open"};
  sc.gas.model = GasModel::Lbm;
  const double N = 10 * d / Lc;
  sc.gas.lbm = Json{{"cells_per_diameter", N}, {"expected_max_velocity_m_per_s", 0.1}};
  const double U = 0.002;
  Particles P;
  P.resize(16);
  int k = 0;
  for (int j = 0; j < 4; ++j)
    for (int kz = 0; kz < 2; ++kz)
      for (int i = 0; i < 2; ++i, ++k) {
        P.pos[k] = {(i + 0.5) * Lc, (j + 3.5) * Lc, (kz + 0.5) * Lc};
        P.set_sphere(k, d, 1000);
        P.inv_mass[k] = 0;
        P.id[k] = k;
      }
  auto eff = gas_entry().make(sc, {});
  World w{sc, P};
  w.dt_s = 1e-5;
  w.inlet_velocity_m_per_s = U;
  eff->setup(w);
  const int kdem = 0;
  (void)kdem;
  double dp = 0;
  for (long long s = 0; s < 30000; ++s) {
    w.step = s;
    for (auto& f : P.force) f = {};
    for (auto& t : P.torque) t = {};
    eff->add_forces(w);
  }
  dp = w.diagnostics["pressure_drop_Pa"];
  const double mu = sc.gas.viscosity_Pa_s, F = 6 * std::numbers::pi * mu * 0.5 * d * U * zick_homsy_simple_cubic_K(phi);
  const double expect = 16 * F / (sc.box_m.x * sc.box_m.z);
  std::printf("slab: pressure_drop %.4f Pa, Zick-Homsy %.4f Pa (%.1f %%), tau %.3f, k %g\n", dp, expect,
              100 * (dp / expect - 1), w.diagnostics["lbm_tau"], w.diagnostics["lbm_dem_steps_per_lbm_step"]);
  EXPECT_NEAR(dp / expect, 1, 0.25);
  Frame fr;
  eff->fill_frame(fr);
  ASSERT_TRUE(fr.slice && fr.field);
  EXPECT_EQ(fr.slice->values.at("gas_velocity_y_m_per_s").size(), std::size_t(fr.slice->nu * fr.slice->nv));
  // Mean vertical gas velocity on the mid-plane row at the inlet is the inlet velocity.
  double mean = 0;
  for (int x = 0; x < fr.slice->nu; ++x) mean += fr.slice->values.at("gas_velocity_y_m_per_s")[x];
  EXPECT_NEAR(mean / fr.slice->nu, U, 1e-6);
}
