// Binary and wall collisions against analytic rigid-body / oscillator results.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/contact_law.h"
#include "dem/damping.h"
#include "engine/simulation.h"
#include "dem_test_util.h"

using namespace bedlab;
using namespace bedlab::dem;
using bedlab::dem::test::make_particles;
using bedlab::dem::test::small_scene;

namespace {
constexpr double kG = 9.81;

struct HeadOn {
  double e_measured, overlap_time, force_time, omega0;
};

// Two equal spheres, relative speed 0.1 m/s, dt = t_c / 1000 so durations resolve to 0.1 %.
HeadOn head_on(double e) {
  Scene s = small_scene(e, 0.0);
  const double m = 3.817035e-7, kn = s.particles.material.kn_N_per_m;
  const double omega0 = std::sqrt(kn / (0.5 * m));  // m_ij = m/2
  s.run.dt_s = std::numbers::pi / omega0 / 1000;
  Particles p = make_particles(s, 2);
  const double r = p.radius[0];
  p.pos[0] = {0.01 - r - 1e-7, 0.01, 0.01};
  p.pos[1] = {0.01 + r + 1e-7, 0.01, 0.01};
  p.vel[0] = {0.05, 0, 0};
  p.vel[1] = {-0.05, 0, 0};
  Simulation d(s, p);
  HeadOn h{0, 0, 0, omega0};
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    d.step();
    const Particles& q = d.particles();
    const double overlap = 2 * r - (q.pos[1].x - q.pos[0].x);
    if (overlap > 0) { h.overlap_time += d.dt_s(); touched = true; }
    if (q.force[0].x != 0) h.force_time += d.dt_s();
    if (touched && overlap < -1e-6) break;
  }
  const Particles& q = d.particles();
  h.e_measured = (q.vel[1].x - q.vel[0].x) / 0.1;
  return h;
}
}  // namespace

TEST(Collisions, HeadOnRestitutionAndDuration) {
  for (double e : {0.5, 0.9, 1.0}) {
    const HeadOn h = head_on(e);
    EXPECT_NEAR(h.e_measured, e, 0.01 * e) << "input e = " << e;
    RecordProperty("restitution_error_e" + std::to_string(e), std::to_string(h.e_measured / e - 1));
    std::printf("e_in = %.2f  e_measured = %.6f  rel. error = %+.2e\n", e, h.e_measured, h.e_measured / e - 1);
    if (e == 1.0) {
      // Undamped: overlap lasts exactly half a period, pi / omega_0, omega_0 = sqrt(kn / m_ij).
      EXPECT_NEAR(h.overlap_time, std::numbers::pi / h.omega0, 0.01 * std::numbers::pi / h.omega0);
      std::printf("   contact time %.6e s vs pi/omega_0 = %.6e s\n", h.overlap_time, std::numbers::pi / h.omega0);
    } else {
      // Damped with cut-off: the force lasts t* = theta / (omega_0 w) (Schwager & Poeschel), shorter
      // than pi / omega_d, omega_d = omega_0 sqrt(1 - eta^2), of the textbook model.
      const double eta = eta_exact(e), w = std::sqrt(1 - eta * eta);
      const double th = std::numbers::pi - std::atan2(2 * eta * w, 1 - 2 * eta * eta);
      const double tstar = th / (w * h.omega0);
      EXPECT_NEAR(h.force_time, tstar, 0.01 * tstar);
      EXPECT_LT(h.force_time, std::numbers::pi / (w * h.omega0));
      std::printf("   force time %.6e s vs t* = %.6e s (pi/omega_d = %.6e s)\n", h.force_time, tstar,
                  std::numbers::pi / (w * h.omega0));
    }
  }
}

TEST(Collisions, ObliqueImpactSlidingFrictionLimit) {
  // e = 1, mu = 0.1, v = (1, -0.1, 0) m/s onto the floor, no gravity: gross sliding the whole
  // contact, so the tangential impulse is mu times the normal impulse m (1 + e) v_n:
  // dv_x = -mu (1+e) v_n,  d(omega_z) = -mu (1+e) v_n m r / I = -2.5 mu (1+e) v_n / r.
  Scene s = small_scene(1.0, 0.1);
  s.effects.walls = true;
  s.particles.count = 1;
  Particles p = make_particles(s, 1);
  const double r = p.radius[0], vn = 0.1, mu = 0.1;
  p.pos[0] = {0.01, r + 1e-6, 0.01};
  p.vel[0] = {1.0, -vn, 0};
  Simulation d(s, p);
  test::run(d, 2000);
  const Particles& q = d.particles();
  EXPECT_NEAR(q.vel[0].y, vn, 1e-3 * vn);  // e = 1
  EXPECT_NEAR(q.vel[0].x, 1.0 - mu * 2 * vn, 0.01 * mu * 2 * vn);
  EXPECT_NEAR(q.omega[0].z, -2.5 * mu * 2 * vn / r, 0.01 * 2.5 * mu * 2 * vn / r);
}

TEST(Collisions, SlidingSphereStartsRollingAtFiveSevenths) {
  // Sphere put sliding (v0, omega = 0) on the floor under gravity: while sliding
  // v = v0 - mu g t, omega r = 2.5 mu g t; rolling starts at t_r = 2 v0 / (7 mu g) with
  // v = 5/7 v0 and stays there (rigid-body result for I = 2/5 m r^2).
  Scene s = small_scene(0.5, 0.1);
  s.effects.walls = true;
  s.effects.gravity = true;
  s.gravity_m_per_s2 = {0, -kG, 0};
  s.box_m = {0.1, 0.02, 0.02};
  s.particles.count = 1;
  Particles p = make_particles(s, 1);
  const double r = p.radius[0], m = p.mass[0], kn = 1000, v0 = 0.1, mu = 0.1;
  p.pos[0] = {0.01, r - m * kG / kn, 0.01};  // at its resting overlap
  p.vel[0] = {v0, 0, 0};
  Simulation d(s, p);
  const double tr = 2 * v0 / (7 * mu * kG);
  d.advance_to(0.5 * tr);
  EXPECT_NEAR(d.particles().vel[0].x, v0 - mu * kG * d.time_s(), 0.01 * mu * kG * d.time_s());
  EXPECT_NEAR(-d.particles().omega[0].z * r, 2.5 * mu * kG * d.time_s(), 0.01 * 2.5 * mu * kG * d.time_s());
  d.advance_to(2 * tr);
  EXPECT_NEAR(d.particles().vel[0].x, 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
  EXPECT_NEAR(-d.particles().omega[0].z * r, 5.0 / 7.0 * v0, 0.01 * 5.0 / 7.0 * v0);
}

TEST(Collisions, RestingSphereOverlapIsMgOverKn) {
  Scene s = small_scene(0.5, 0.1);
  s.effects.walls = true;
  s.effects.gravity = true;
  s.gravity_m_per_s2 = {0, -kG, 0};
  s.particles.count = 1;
  Particles p = make_particles(s, 1);
  const double r = p.radius[0];
  p.pos[0] = {0.01, r, 0.01};
  Simulation d(s, p);
  d.advance_to(0.02);
  const double overlap = r - d.particles().pos[0].y, expect = p.mass[0] * kG / 1000.0;
  std::printf("resting overlap %.6e m vs m g / kn = %.6e m\n", overlap, expect);
  EXPECT_NEAR(overlap, expect, 1e-3 * expect);
}

TEST(Collisions, FrozenParticleDoesNotMove) {
  // Particle 1 frozen at rest, particle 2 frozen with a (ignored) velocity.
  Scene s = small_scene(0.9, 0.1);
  s.particles.count = 3;
  Particles p = make_particles(s, 3);
  const double r = p.radius[0];
  p.pos[0] = {0.01 - r - 1e-7, 0.01, 0.01};
  p.pos[1] = {0.01 + r + 1e-7, 0.01, 0.01};
  p.pos[2] = {0.005, 0.005, 0.005};
  p.vel[0] = {0.05, 0, 0};
  p.vel[2] = {1.0, 0, 0};
  for (int i : {1, 2}) p.inv_mass[i] = p.inv_inertia[i] = 0;
  const Vec3 x1 = p.pos[1], x2 = p.pos[2];
  Simulation d(s, p);
  test::run(d, 1000);
  EXPECT_EQ(d.particles().pos[1].x, x1.x);
  EXPECT_EQ(d.particles().pos[2].x, x2.x);
  EXPECT_LT(d.particles().vel[0].x, 0);  // bounced off the frozen one as off a wall
  // m_ij = m of the moving particle against a frozen one: e obtained equals the input.
  EXPECT_NEAR(-d.particles().vel[0].x / 0.05, 0.9, 0.01 * 0.9);
}
