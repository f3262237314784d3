// gas:lbm coupling: the engine's initial force pass, the periodic-array drag diagnostics, and the
// convection metric on synthetic data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "common/correlations.h"
#include "metrics/convection.h"
#include "lbm/lbm_effect.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::lbm;

namespace {

// One sphere of d = 0.9 mm at the centre of a periodic cube of n cells at N cells per diameter,
// gas driven along x by g (Pa/m): the periodic-array scene in code.
Scene periodic_array_scene(double N, int n, double g) {
  Scene sc;
  const double d = 0.9e-3, L = n * d / N;
  sc.particles.diameter_m = d;
  sc.box_m = {L, L, L};
  sc.walls.face = {"periodic", "periodic", "periodic", "periodic", "periodic", "periodic"};
  sc.effects.dem = false;
  sc.gas.model = GasModel::Lbm;
  sc.gas.lbm = Json{{"cells_per_diameter", N}, {"expected_max_velocity_m_per_s", 0.3},
                    {"body_force_Pa_per_m", {g, 0, 0}}, {"coupling_interval", 1}};
  return sc;
}

Particles one_sphere(const Scene& sc) {
  Particles P;
  P.resize(1);
  P.set_sphere(0, sc.particles.diameter_m, 1000);
  P.inv_mass[0] = 0;
  P.id[0] = 0;
  P.pos[0] = sc.box_m * 0.5;
  return P;
}

void regular_step(Effect& e, World& w, long long s) {
  w.step = s;
  w.initial_force_pass = false;
  for (auto& f : w.particles.force) f = {};
  for (auto& t : w.particles.torque) t = {};
  e.add_forces(w);
}

Vec3 initial_pass(Effect& e, World& w, long long s) {
  w.step = s;
  w.initial_force_pass = true;
  for (auto& f : w.particles.force) f = {};
  for (auto& t : w.particles.torque) t = {};
  e.add_forces(w);
  w.initial_force_pass = false;
  return w.particles.force[0];
}
}  // namespace

TEST(LbmCoupling, InitialForcePassDoesNotAdvanceTheGas) {
  Scene sc = periodic_array_scene(6, 10, 0.2);
  Particles PA = one_sphere(sc), PB = one_sphere(sc);
  auto ea = gas_entry().make(sc, {}), eb = gas_entry().make(sc, {});
  const double dt = ea->max_stable_dt_s();
  World wa{sc, PA}, wb{sc, PB};
  wa.dt_s = wb.dt_s = dt;
  ea->setup(wa);
  eb->setup(wb);
  // Independent number: undriven gas at rest around a sphere at rest exerts no force (F(t0) = 0
  // exactly). (With the body force the Guo half-step shift u = g/2 gives F(t0) = -g/2 sum B.)
  {
    Scene rest = periodic_array_scene(6, 10, 0.0);
    Particles PR = one_sphere(rest);
    auto er = gas_entry().make(rest, {});
    World wr{rest, PR};
    wr.dt_s = dt;
    er->setup(wr);
    EXPECT_EQ(norm(initial_pass(*er, wr, 0)), 0.0);
  }
  const Vec3 f0 = initial_pass(*eb, wb, 0);
  EXPECT_LT(f0.x, 0);
  initial_pass(*eb, wb, 0);
  initial_pass(*eb, wb, 0);
  // Three initial passes change nothing: B's forces stay bitwise equal to A's (which had none).
  for (long long s = 0; s < 60; ++s) {
    regular_step(*ea, wa, s);
    regular_step(*eb, wb, s);
    ASSERT_EQ(PA.force[0].x, PB.force[0].x) << "step " << s;
  }
  EXPECT_GT(PA.force[0].x, 0);  // the driven gas pushes the sphere along +x
  // A pass in mid-run returns what the next LBM step's exchange gives for the same state.
  const Vec3 probe = initial_pass(*ea, wa, 60);
  regular_step(*ea, wa, 60);
  std::printf("initial pass at step 60: F_x %.6e N, next step %.6e N\n", probe.x, PA.force[0].x);
  EXPECT_EQ(probe.x, PA.force[0].x);
  EXPECT_EQ(probe.y, PA.force[0].y);
}

TEST(LbmCoupling, PeriodicArrayEffectReportsDragKAndSolidFraction) {
  // The effect's drag_K (one sphere, periodic cube, body force) against the Sangani-Acrivos series
  // at the lattice's solid fraction. The lattice-level test (test_psm) measures -13 % at 8 cells per
  // diameter for phi = 0.125; tolerance 20 %. solid_fraction against pi/6 (N/n)^3: 1 %.
  const double N = 8;
  const int n = 13;
  Scene sc = periodic_array_scene(N, n, 0.2);
  Particles P = one_sphere(sc);
  auto e = gas_entry().make(sc, {});
  World w{sc, P};
  w.dt_s = e->max_stable_dt_s();
  e->setup(w);
  initial_pass(*e, w, 0);
  double K = 0, Kold = 0;
  for (long long s = 0; s < 4000; ++s) {
    regular_step(*e, w, s);
    if (s % 250 == 249) {
      K = w.diagnostics.at("drag_K");
      if (s > 1000 && std::abs(K - Kold) < 1e-4 * K) break;
      Kold = K;
    }
  }
  const double phi = std::numbers::pi / 6 * std::pow(N / n, 3), Kref = sangani_acrivos_K(phi);
  const double phi_lat = w.diagnostics.at("solid_fraction");
  std::printf("periodic array N=%g: K %.4f, Sangani-Acrivos %.4f at phi %.4f (%.1f %%); solid_fraction %.4f; U %.3e m/s\n",
              N, K, Kref, phi, 100 * (K / Kref - 1), phi_lat, w.diagnostics.at("superficial_velocity_m_per_s"));
  EXPECT_NEAR(K / Kref, 1, 0.20);
  EXPECT_NEAR(phi_lat / phi, 1, 0.01);
  EXPECT_NEAR(sangani_acrivos_K(0.125), 4.292, 0.01);  // the series reproduces Zick & Homsy's table
}

TEST(LbmCoupling, ConvectionProfileOnSyntheticData) {
  // v_y = -A cos(2 pi z / L), z uniform: the slab means are analytic,
  //   centre: 3 sqrt(3) / (2 pi) A = 0.8270 A, rear/front: -3 sqrt(3) / (4 pi) A = -0.4135 A.
  // Particles outside [y_lo, y_hi] carry +100 m/s and must be ignored. Tolerance 0.01 A (sampling).
  const double L = 5.4e-3, A = 0.02;
  ConvectionProfile prof(L, 3, 0.0, 0.02);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uz(0, L), uy(0, 0.03);
  for (int sample = 0; sample < 4; ++sample) {
    Particles p;
    p.resize(50000);
    for (std::size_t i = 0; i < p.n_local; ++i) {
      p.pos[i] = {0.01, uy(rng), uz(rng)};
      p.vel[i] = {0, p.pos[i].y > 0.02 ? 100.0 : -A * std::cos(2 * std::numbers::pi * p.pos[i].z / L), 0};
    }
    prof.add(p);
  }
  const double c = 3 * std::sqrt(3.0) / (2 * std::numbers::pi) * A, wall = -0.5 * c;
  std::printf("convection: rear %.5f centre %.5f front %.5f (expect %.5f %.5f %.5f), index %.5f\n", prof.mean_vy(0),
              prof.mean_vy(1), prof.mean_vy(2), wall, c, wall, prof.convection_index());
  EXPECT_NEAR(prof.centre_vy(), c, 0.01 * A);
  EXPECT_NEAR(prof.mean_vy(0), wall, 0.01 * A);
  EXPECT_NEAR(prof.mean_vy(2), wall, 0.01 * A);
  EXPECT_NEAR(prof.convection_index(), 1.5 * c, 0.015 * A);
  EXPECT_EQ(prof.samples(), 4);
  // Bed of 200k particles: two thirds lie below y_hi = 0.02.
  EXPECT_NEAR(double(prof.count(0) + prof.count(1) + prof.count(2)) / 200000, 2.0 / 3, 0.01);
}
