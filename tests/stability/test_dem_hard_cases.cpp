// Hard DEM cases through the public Simulation: each states its expectation and tolerance.
// Material: 1 mm spheres, 1000 kg/m^3, kn = 1000 N/m (pair collision time t_c = pi sqrt(m/2/kn)
// = 50.8 us, wall collision time sqrt(2) t_c), dt = t_c / 20 (the scene default).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem/time_step.h"
#include "stability_util.h"

namespace bedlab::stability {
namespace {

double kinetic(const Particles& p, std::size_t i) { return 0.5 * p.mass[i] * dot(p.vel[i], p.vel[i]); }

// One particle alone: free fall y = y0 - g t^2 / 2 (velocity Verlet is exact for a constant
// force: 1e-12 m), then the first bounce on the floor returns with the set restitution: apex
// height above the contact point = e^2 (y0 - r) within 1 % (gravity acts during the 72 us contact).
TEST(StabilityDem, OneParticleFallsAsGt2AndBouncesWithRestitution) {
  const double e = 0.7, r = 0.5 * kD, y0 = 0.015;
  Scene s = parse_scene(dem_scene({0.005, 0.02, 0.005}, 1, e));
  Simulation sim(s, place({{0.0025, y0, 0.0025}}));
  EXPECT_FALSE(has_effect(sim, "contacts"));  // one particle: no pair code at all
  const Particles& p = sim.particles();
  while (p.pos[0].y - r > 1e-4) {  // well before the contact
    sim.step();
    const double t = sim.time_s();
    ASSERT_NEAR(p.pos[0].y, y0 - 0.5 * kG * t * t, 1e-12) << "t = " << t;
    ASSERT_NEAR(p.vel[0].y, -kG * t, 1e-12) << "t = " << t;
  }
  while (!(p.vel[0].y > 0 && p.pos[0].y > r)) sim.step();  // through the contact
  double apex = 0;
  while (p.vel[0].y > 0) { sim.step(); apex = std::max(apex, p.pos[0].y); }
  const double expected = e * e * (y0 - r);
  EXPECT_NEAR((apex - r) / expected, 1.0, 0.01) << "apex " << apex << " m";
  EXPECT_NEAR(p.pos[0].x, 0.0025, 1e-15);  // no sideways drift
}

// Restitution e = 0.05 and 1.0, particle pair (zero gravity, head on) and particle-wall (same
// law, m_ij = m): the rebound / impact speed ratio equals the set e within `tol` (relative), and a
// contact never returns more energy than it received beyond the O((omega dt)^2) error of velocity
// Verlet across a contact that starts mid-step (ratio <= 1 + 1e-3).
void check_restitution(double e, double dt_fraction, double tol) {
  const double v = 0.2;
  {  // pair
    Json j = dem_scene({0.01, 0.01, 0.01}, 2, e, 0.0, false);
    if (dt_fraction > 0) j["run"]["dt_fraction_of_collision_time"] = dt_fraction;  // <= 0: the default dt
    Simulation sim(parse_scene(j), place({{0.004, 0.005, 0.005}, {0.006, 0.005, 0.005}}));
    Particles& p = sim.particles();
    p.vel[0] = {v, 0, 0};
    p.vel[1] = {-v, 0, 0};
    sim.restore(p, 0, 0);
    const Vec3 m0 = momentum(sim.particles());
    for (int k = 0; k < 200000 && !(sim.particles().pos[1].x - sim.particles().pos[0].x > kD + 1e-6 &&
                                   sim.particles().vel[1].x > sim.particles().vel[0].x);
         ++k)
      sim.step();
    const Particles& q = sim.particles();
    const double measured = (q.vel[1].x - q.vel[0].x) / (2 * v);
    std::printf("e = %g, dt = t_c/%.0f: pair rebound ratio %.5f\n", e, collision_time_s(sim.scene().particles) / sim.dt_s(),
                measured);
    EXPECT_NEAR(measured, e, tol * e) << "pair, e = " << e << ", dt = " << dt_fraction << " t_c";
    EXPECT_LE(measured, 1.0 + 1e-3) << "pair gained energy";
    EXPECT_NEAR(momentum(q).x, m0.x, 1e-12 * sphere_mass() * v);
  }
  {  // wall (x_min), same law with m_ij = m
    Json j = dem_scene({0.01, 0.01, 0.01}, 1, e, 0.0, false);
    if (dt_fraction > 0) j["run"]["dt_fraction_of_collision_time"] = dt_fraction;  // <= 0: the default dt
    Simulation sim(parse_scene(j), place({{0.002, 0.005, 0.005}}));
    Particles& p = sim.particles();
    p.vel[0] = {-v, 0, 0};
    sim.restore(p, 0, 0);
    for (int k = 0; k < 200000 && !(sim.particles().vel[0].x > 0 && sim.particles().pos[0].x > 0.5 * kD); ++k)
      sim.step();
    const double measured = sim.particles().vel[0].x / v;
    std::printf("e = %g, dt = t_c/%.0f: wall rebound ratio %.5f\n", e, collision_time_s(sim.scene().particles) / sim.dt_s(),
                measured);
    EXPECT_NEAR(measured, e, tol * e) << "wall, e = " << e << ", dt = " << dt_fraction << " t_c";
    EXPECT_LE(measured, 1.0 + 1e-3) << "wall contact gained energy";
  }
}
// e = 0.05 at dt = t_c / 50 (the strong dashpot, eta_n ~ 1, acts on a time 1 / (2 eta_n omega)
// shorter than the collision time): within 5 % (measured: pair 0.0500, wall 0.0482).
TEST(StabilityDem, Restitution0p05) { check_restitution(0.05, 0.02, 0.05); }
TEST(StabilityDem, Restitution1p0) { check_restitution(1.0, 0.05, 1e-3); }
// e = 0.05 at the scene's default dt: expected 0.05 within 5 % (pair and wall).
// Cause of the old failure (0.0327 at t_c/20, 0.0415 at t_c/46): with the cut-off, e = 0.05
// needs eta_n = 1.95 (overdamped), the dashpot relaxes at 2 eta_n omega_0 = 12 / t_c, and velocity
// Verlet evaluates it with the half-step velocity and from an onset inside a step: the restitution
// error is up to ~0.9 x 2 eta_n omega_0 dt, depending on the onset phase (the old dt scale used
// the textbook eta = 0.69 and so under-resolved it 2.8x). The default dt is now also capped at
// 0.04 / (2 eta_n omega_0) (dem/time_step.cpp time_step_s): dt = t_c / 306 here, error <= ~4 %.
TEST(StabilityDem, Restitution0p05AtDefaultDt) { check_restitution(0.05, -1, 0.05); }

// A dt set explicitly far above the dashpot's time: e = 0.05 (c_n / m_ij = 12.2 / t_c) at
// dt = t_c / 5 gives c_n dt / m_ij = 2.4, beyond the explicit dashpot's stability limit 2.
// Expectation: refused, naming run.dt_s and the allowed limit m_ij / c_n = t_c / 12.2 (1 %).
TEST(StabilityDem, StrongDampingAtLargeExplicitDtIsRefused) {
  Json j = dem_scene({0.01, 0.01, 0.01}, 2, 0.05);
  j["run"]["dt_fraction_of_collision_time"] = 0.2;
  const Scene s = parse_scene(j);
  const InputError err = expect_input_error([&] { Simulation sim(s, place({{0.004, 0.005, 0.005}, {0.006, 0.005, 0.005}})); });
  EXPECT_EQ(err.field(), "run.dt_s");
  const double t_c = collision_time_s(s.particles), limit = 1.0 / dem::normal_damping_rate_per_s(s.particles);
  EXPECT_NEAR(limit / t_c, 1.0 / (2 * 1.945 * std::numbers::pi), 0.01 / (2 * 1.945 * std::numbers::pi));
  EXPECT_NE(std::string(err.what()).find("stable limit"), std::string::npos) << err.what();
  // The default dt for the same material is accepted (t_c / 306).
  j["run"].erase("dt_fraction_of_collision_time");
  EXPECT_NO_THROW(Simulation(parse_scene(j), place({{0.004, 0.005, 0.005}, {0.006, 0.005, 0.005}})));
}

// Friction 0 and 1: a sphere resting on the floor, launched at v0 = 0.1 m/s without spin.
// mu = 0: no tangential code path, v_x stays v0 exactly (1e-12) and omega = 0.
// mu = 1: slides then rolls; the rolling speed is 5/7 v0 (I = 2/5 m r^2, independent of mu)
// within 2 %, with v_x = -omega_z r (rolling without slip) within 2 % of v0; energy never rises.
void check_friction(double mu) {
  const double r = 0.5 * kD, v0 = 0.1, m = sphere_mass();
  Scene s = parse_scene(dem_scene({0.1, 0.005, 0.005}, 1, 0.5, mu));
  Simulation sim(s, place({{0.01, r - m * kG / kKn, 0.0025}}));
  Particles& p = sim.particles();
  p.vel[0] = {v0, 0, 0};
  sim.restore(p, 0, 0);
  double e_prev = energy(sim).total();
  const double e0 = e_prev;
  for (int k = 0; k < 8000; ++k) {  // 20 ms: the slip phase lasts 2 v0 / (7 mu g) = 2.9 ms
    sim.step();
    const double e_now = energy(sim).total();
    ASSERT_LE(e_now, e_prev + 1e-6 * e0) << "energy rose at step " << k;
    e_prev = e_now;
  }
  const Particles& q = sim.particles();
  ASSERT_TRUE(finite_state(q));
  if (mu == 0) {
    EXPECT_FALSE(has_effect(sim, "friction"));
    EXPECT_NEAR(q.vel[0].x, v0, 1e-12);
    EXPECT_EQ(q.omega[0].z, 0.0);
  } else {
    EXPECT_NEAR(q.vel[0].x / v0, 5.0 / 7.0, 0.02);
    EXPECT_NEAR(q.vel[0].x + q.omega[0].z * r, 0.0, 0.02 * v0);
  }
  EXPECT_NEAR(q.pos[0].y, r, 0.01 * r);  // stays on the floor
}
TEST(StabilityDem, Friction0) { check_friction(0.0); }
TEST(StabilityDem, Friction1) { check_friction(1.0); }

// A particle faster than three diameters per step (v = 3 d / dt ~ 1200 m/s) into the x_max wall.
// The linear spring stops it only v sqrt(m / kn) (~27 mm) beyond the wall, but the contact is
// still resolved in ~28 steps (its duration does not depend on v). Expectation: no tunnelling --
// it comes back into the box; the overshoot is at most v sqrt(m / kn) (+1 %); the rebound speed
// is e v within 1 %; all values finite.
TEST(StabilityDem, FastParticleIntoWallDoesNotTunnel) {
  const double e = 0.9, L = 0.006, r = 0.5 * kD;
  Scene s = parse_scene(dem_scene({L, L, L}, 1, e, 0.0, false));
  Simulation sim(s, place({{0.5 * L, 0.5 * L, 0.5 * L}}));
  const double v = 3 * kD / sim.dt_s();
  Particles& p = sim.particles();
  p.vel[0] = {v, 0, 0};
  sim.restore(p, 0, 0);
  double x_max = 0;
  int k = 0;
  for (; k < 2000; ++k) {
    sim.step();
    x_max = std::max(x_max, sim.particles().pos[0].x);
    if (sim.particles().vel[0].x < 0 && sim.particles().pos[0].x < L - r) break;
  }
  const Particles& q = sim.particles();
  ASSERT_TRUE(finite_state(q));
  ASSERT_LT(k, 2000) << "did not come back from the wall";
  const double bound = v * std::sqrt(sphere_mass() / kKn);
  EXPECT_LE(x_max - (L - r), 1.01 * bound);
  EXPECT_NEAR(-q.vel[0].x / v, e, 0.01 * e);
  EXPECT_GT(q.pos[0].x, r);  // inside the box
}

// Two particles approaching at 1.2 d per step (relative). Soft spheres this fast pass through
// each other (the spring energy 1/2 kn d^2 is below the kinetic energy of the pair), which is a
// limit of the model, not of dt. Expectation: momentum conserved to 1e-12, kinetic energy after
// separation <= before (e = 0.9: the damping only removes energy), everything finite.
TEST(StabilityDem, FastPairConservesMomentumAndDoesNotGainEnergy) {
  Scene s = parse_scene(dem_scene({0.05, 0.01, 0.01}, 2, 0.9, 0.0, false));
  Simulation sim(s, place({{0.02, 0.005, 0.005}, {0.03, 0.005, 0.005}}));
  const double v = 0.6 * kD / sim.dt_s();
  Particles& p = sim.particles();
  p.vel[0] = {v, 0, 0};
  p.vel[1] = {-v, 0, 0};
  sim.restore(p, 0, 0);
  const Vec3 m0 = momentum(sim.particles());
  const double ke0 = kinetic(sim.particles(), 0) + kinetic(sim.particles(), 1);
  for (int k = 0; k < 30; ++k) sim.step();  // long past the encounter, before any wall
  const Particles& q = sim.particles();
  ASSERT_TRUE(finite_state(q));
  EXPECT_NEAR(momentum(q).x, m0.x, 1e-12 * sphere_mass() * v);
  EXPECT_NEAR(momentum(q).y, 0.0, 1e-12 * sphere_mass() * v);
  EXPECT_GT(std::abs(q.pos[0].x - q.pos[1].x), kD);  // apart again
  EXPECT_LE(kinetic(q, 0) + kinetic(q, 1), ke0 * (1 + 1e-12));
}

// Two particles with the same centre (100 % overlap): the contact normal is undefined.
// Expected: handled (any normal; finite state) or refused when the particles are loaded.
// Was: NaN from nrm = d / |d| with |d| = 0; fixed: the kernel takes +x as the normal then.
TEST(StabilityDem, CoincidentCentresStayFinite) {
  Scene s = parse_scene(dem_scene({0.01, 0.01, 0.01}, 2, 0.9, 0.1, false));
  Simulation sim(s, place({{0.005, 0.005, 0.005}, {0.005, 0.005, 0.005}}));
  const double stored = 0.5 * kKn * kD * kD;
  EXPECT_NO_THROW(for (int k = 0; k < 200; ++k) sim.step());
  EXPECT_TRUE(finite_state(sim.particles()));
  EXPECT_LE(energy(sim).total(), stored * 1.05);
}

// 20 % initial overlaps: a 3 x 3 x 3 cubic cluster with spacing 0.8 d in an open box, no gravity.
// Expectation: finite; total momentum stays 0 (1e-12 of m v_ref); the energy released is bounded
// by the stored elastic energy: KE(t) + elastic(t) <= E_el(0) (+5 %: the Verlet energy error at
// dt = t_c / 20) at every step.
TEST(StabilityDem, TwentyPercentOverlapsReleaseAtMostTheStoredEnergy) {
  std::vector<Vec3> pos;
  const double a = 0.8 * kD, c = 0.05;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) pos.push_back({c + i * a, c + j * a, c + k * a});
  Json j = dem_scene({0.1, 0.1, 0.1}, 27, 0.9, 0.3, false);
  j["walls"] = {{"x_min", "open"}, {"x_max", "open"}, {"y_min", "open"}, {"y_max", "open"}, {"z_min", "open"}, {"z_max", "open"}};
  Simulation sim(parse_scene(j), place(pos));
  sim.step();  // builds the neighbour list; E after one step is still ~ the stored energy
  const double stored = 54 * 0.5 * kKn * std::pow(0.2 * kD, 2);  // 54 nearest-neighbour bonds
  const double v_ref = std::sqrt(2 * stored / (27 * sphere_mass()));
  double e_max = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    const Energy E = energy(sim);
    e_max = std::max(e_max, E.kinetic + E.elastic);
    ASSERT_TRUE(finite_state(sim.particles())) << "step " << k;
  }
  EXPECT_LE(e_max, 1.05 * stored) << "stored " << stored << " J";
  const Vec3 m = momentum(sim.particles());
  EXPECT_LT(norm(m), 1e-12 * sphere_mass() * v_ref);
  EXPECT_LT(energy(sim).elastic, 1e-3 * stored);  // the cluster has flown apart
}

// Particles touching every wall, edge and corner (3 x 3 x 3 sites minus the centre, each at r
// from the walls it faces; e = 0.5, mu = 0.5, gravity), and in a second box one particle whose
// centre sits exactly on the (0, 0, 0) corner (overlapping three walls by r).
// Expectation: finite; total energy never exceeds the initial one (PE + elastic) by more than
// 2 % (Verlet energy error during contacts); no particle leaves the box by more than the overlap
// its available energy allows, delta <= sqrt(2 (E0 - E_rest) / kn) (E_rest = sum m g r);
// the corner particle ends inside the box.
void run_box(const std::vector<Vec3>& pos, double L) {
  const double r = 0.5 * kD;
  Scene s = parse_scene(dem_scene({L, L, L}, int(pos.size()), 0.5, 0.5));
  Simulation sim(s, place(pos));
  const double e0 = energy(sim).total();
  const double e_rest = double(pos.size()) * sphere_mass() * kG * r;
  const double reach = std::sqrt(2 * std::max(e0 - e_rest, 0.0) / kKn);
  double e_max = e0, out = 0;
  for (int k = 0; k < 20000; ++k) {
    sim.step();
    const Particles& p = sim.particles();
    if (k % 5 == 0) e_max = std::max(e_max, energy(sim).total());
    for (std::size_t i = 0; i < p.n_local; ++i)
      for (int c = 0; c < 3; ++c) out = std::max({out, r - p.pos[i][c], p.pos[i][c] - (L - r)});
  }
  const Particles& p = sim.particles();
  ASSERT_TRUE(finite_state(p));
  EXPECT_LE(e_max, e0 + 0.02 * (e0 - e_rest)) << "E0 " << e0 << " J";
  EXPECT_LE(out, reach) << "deepest wall overlap " << out << " m";
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(p.pos[i][c], 0.0);
      EXPECT_LT(p.pos[i][c], L);
    }
}
TEST(StabilityDem, ParticlesTouchingEveryWallAndCorner) {
  const double L = 0.005, r = 0.5 * kD;
  const double site[3] = {r, 0.5 * L, L - r};
  std::vector<Vec3> pos;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        if (!(i == 1 && j == 1 && k == 1)) pos.push_back({site[i], site[j], site[k]});
  run_box(pos, L);
}
TEST(StabilityDem, ParticleCentredOnACorner) { run_box({{0, 0, 0}, {0.0025, 0.0025, 0.0025}}, 0.005); }

// A particle reaching an open top (y_max "open"): it leaves the box and flies on ballistically
// (the open face exerts nothing): v_y(t) = v0 - g t within 1e-9 m/s, no crash, no NaN.
TEST(StabilityDem, ParticleLeavesThroughOpenTop) {
  Json j = dem_scene({0.005, 0.01, 0.005}, 1, 0.9, 0.1);
  j["walls"] = {{"y_max", "open"}};
  Simulation sim(parse_scene(j), place({{0.0025, 0.008, 0.0025}}));
  Particles& p = sim.particles();
  const double v0 = 1.0;
  p.vel[0] = {0, v0, 0};
  sim.restore(p, 0, 0);
  for (int k = 0; k < 10000; ++k) sim.step();
  const Particles& q = sim.particles();
  ASSERT_TRUE(finite_state(q));
  EXPECT_GT(q.pos[0].y, 0.01 + 0.5 * kD);  // outside
  EXPECT_NEAR(q.vel[0].y, v0 - kG * sim.time_s(), 1e-9);
}

// 10^6 steps of 4 particles in a closed box, e = 1, mu = 0, with gravity (2.5 simulated s at
// dt = 2.5 us, thousands of collisions). Expectation: the total energy KE + PE + elastic, measured
// against the energy above the resting state, stays within 2.5 % of its initial value at every
// sampled step. Each contact that starts mid-step changes the energy by O((omega dt)^2) ~ 1e-4..5e-4
// (see Restitution1p0) with either sign, so the error random-walks (~sqrt(collisions) x that)
// instead of drifting: observed 1.1 % worst, 0.7 % at the end.
TEST(StabilityDem, MillionStepRunKeepsEnergyBounded) {
  const double L = 0.004;
  Scene s = parse_scene(dem_scene({L, L, L}, 4, 1.0, 0.0));
  Simulation sim(s, place({{0.001, 0.003, 0.001}, {0.003, 0.0032, 0.001}, {0.001, 0.0028, 0.003},
                           {0.003, 0.0025, 0.0029}}));
  Particles& p = sim.particles();
  p.vel[0] = {0.05, 0, 0.03};
  p.vel[1] = {-0.04, 0.02, 0.01};
  p.vel[2] = {0.01, -0.03, -0.05};
  p.vel[3] = {-0.02, 0.01, 0.04};
  sim.restore(p, 0, 0);
  const double e0 = energy(sim).total();
  const double scale = e0 - 4 * sphere_mass() * kG * 0.5 * kD;  // energy above the resting state
  double worst = 0;
  for (int k = 0; k < 1000000; ++k) {
    sim.step();
    if (k % 100 == 0) worst = std::max(worst, std::abs(energy(sim).total() - e0));
  }
  ASSERT_TRUE(finite_state(sim.particles()));
  EXPECT_LE(worst, 0.025 * scale) << "worst |E - E0| = " << worst << " J of " << scale << " J";
  std::printf("[ info ] 1e6 steps: worst |E - E0| / (E0 - E_rest) = %.3g\n", worst / scale);
}

}  // namespace
}  // namespace bedlab::stability
