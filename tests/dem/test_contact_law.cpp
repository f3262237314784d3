// eta_n from the restitution, checked against the closed form of the cut-off contact
// (Schwager & Poeschel, Phys. Rev. E 2007): with omega_0 = 1, w = sqrt(1 - eta^2) (eta < 1),
// the force x + 2 eta x' vanishes at theta = w t* = pi - atan2(2 eta w, 1 - 2 eta^2), and
// e = -x'(t*) = -exp(-eta t*) (cos theta - eta / w sin theta).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/contact_law.h"
#include "dem/damping.h"
#include "dem/time_step.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::dem;

namespace {
double closed_form_e(double eta) {
  const double w = std::sqrt(1 - eta * eta);
  const double th = std::numbers::pi - std::atan2(2 * eta * w, 1 - 2 * eta * eta);
  const double t = th / w;
  return -std::exp(-eta * t) * (std::cos(th) - eta / w * std::sin(th));
}
}  // namespace

TEST(ContactLaw, TextbookEtaValues) {
  // eta = -ln e / sqrt(pi^2 + ln^2 e); e = 0.9 -> 0.033518 (the peers' zeta, README).
  EXPECT_NEAR(eta_textbook(0.9), 0.033518, 5e-7);
  EXPECT_EQ(eta_textbook(1.0), 0.0);
}

TEST(ContactLaw, CutoffRaisesRestitutionAsDocumented) {
  // The textbook eta with the max(0, ...) cut-off rebounds with about 0.55 for e = 0.5, 0.902 for 0.9.
  EXPECT_NEAR(restitution_with_cutoff(eta_textbook(0.5)), closed_form_e(eta_textbook(0.5)), 1e-7);
  EXPECT_NEAR(restitution_with_cutoff(eta_textbook(0.9)), closed_form_e(eta_textbook(0.9)), 1e-7);
  EXPECT_NEAR(restitution_with_cutoff(eta_textbook(0.5)), 0.55, 0.005);
  EXPECT_NEAR(restitution_with_cutoff(eta_textbook(0.9)), 0.902, 0.0005);
}

TEST(ContactLaw, ExactEtaInvertsTheCutoffModel) {
  for (double e : {0.2, 0.3, 0.5, 0.7, 0.9, 0.99}) {  // eta < 1 (closed form above)
    const double eta = eta_exact(e);
    EXPECT_NEAR(closed_form_e(eta), e, 1e-6) << "e = " << e;
    EXPECT_GT(eta, eta_textbook(e)) << "cut-off needs more damping";
  }
  EXPECT_EQ(eta_exact(1.0), 0.0);
  EXPECT_THROW(eta_exact(0.0), InputError);
  EXPECT_THROW(eta_exact(1.1), InputError);
}

TEST(ContactLaw, ParamsFromScene) {
  Scene s;
  s.particles.diameter_m = 0.9e-3;
  s.particles.material.normal_damping = "textbook";
  s.particles.material.damping_mass = "nominal";
  s.particles.material.tangential_damping = 0;
  const ContactParams c = make_contact_params(s);
  // Peers' gamma_n = c_n / m_eff: 4852.503 1/s pp (m_eff = m/2), 3431.238 1/s wall (m_eff = m).
  const double m = c.m_nominal;
  EXPECT_NEAR(m, 3.817035e-7, 1e-12);
  EXPECT_NEAR(c.damp_n_per_sqrt_kg * std::sqrt(0.5 * m) / (0.5 * m), 4852.503, 0.01);
  EXPECT_NEAR(c.damp_n_per_sqrt_kg * std::sqrt(m) / m, 3431.238, 0.01);
  EXPECT_EQ(c.eta_t, 0.0);
  // Stable dt: pi sqrt(m_min/2 / kn) / 5 with d_min = 0.95 d (paper sizes by default).
  const double mmin = m * std::pow(0.95, 3);
  EXPECT_NEAR(pair_stable_dt_limit_s(s), std::numbers::pi * std::sqrt(0.5 * mmin / 1000.0) / 5, 1e-12);
  // Strong damping (e = 0.01): the dashpot bound m_ij / c_n of the lightest pair takes over,
  // c_n from the nominal pair (damping mass "nominal"), m_ij = m_min / 2.
  s.particles.material.restitution = 0.01;
  const ContactParams c2 = make_contact_params(s);
  const double bound = (0.5 * mmin) / (c2.damp_n_per_sqrt_kg * std::sqrt(0.5 * m));
  ASSERT_LT(bound, std::numbers::pi * std::sqrt(0.5 * mmin / 1000.0) / 5);
  EXPECT_NEAR(pair_stable_dt_limit_s(s), bound, 1e-9 * bound);
  s.particles.material.damping_mass = "heavy";
  EXPECT_THROW(make_contact_params(s), InputError);
}

TEST(TimeStep, DefaultIsTheCollisionTimeOver20AndASetFractionIsKept) {
  Scene s;  // the parser's defaults: fraction 0.05 not given, paper sizes 0.95-1.05, kn 1000 N/m, e 0.9
  s.particles.diameter_m = 0.9e-3;
  s.particles.density_kg_per_m3 = 1000;
  // Default dt = collision time / 20 (t_c = pi / sqrt(kn / m_ij) of the smallest pair, d = 0.95 x 0.9 mm).
  const double m = 1000 * std::numbers::pi * std::pow(0.9e-3 * 0.95, 3) / 6;
  const double tc = std::numbers::pi / std::sqrt(1000 / (m / 2));
  EXPECT_NEAR(time_step_s(s), tc / 20, 1e-12);
  // Strong damping (e = 0.05) shortens the default to t_c / 306 (docs/models/dem.md); a fraction
  // the scene sets is used as it is.
  s.particles.material.restitution = 0.05;
  EXPECT_NEAR(tc / time_step_s(s), 306, 1);
  s.run.dt_fraction_of_collision_time = 0.1;
  s.run.dt_fraction_given = true;
  EXPECT_NEAR(time_step_s(s), tc / 10, 1e-12);
}
