// The shipped gas.lbm defaults (default_psm_set(): an empty gas.lbm section) are the PSM option set the
// convergence study picks (BGK, Noble-Torczynski, sampled fractions at depth 4; study_pick()), and they
// converge to Zick & Homsy (1982) on simple-cubic arrays: one fixed sphere in a periodic cube,
// body-force-driven Stokes flow, K = F / (6 pi mu a U), at the bed's tau 0.52 (what the Mach limit
// gives the Table 1 bed), through the study's own array runner (app/cli/study_psm.cpp), the same
// one `bedlab-cli study convergence` uses. Independent numbers: Zick & Homsy's Table 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/correlations.h"
#include "study_psm.h"

using namespace bedlab;
using namespace bedlab::cli::study;

namespace {

ArrayResult run(double phi, double N, double tau = 0.52) {
  ArrayCase c;
  c.phi = phi;
  c.N = N;
  c.tau = tau;
  c.set = default_psm_set();
  ArrayResult r = run_array(c);
  std::printf("%s: phi %.3f tau %.2f N %.2f (%d^3): K %.4f, Zick & Homsy %.4g, K/K_ZH %.4f, %lld steps, %.2f s CPU%s\n",
              c.set.label().c_str(), phi, tau, r.N, r.L, r.K, r.K_ref, r.ratio(), r.steps, r.cpu_s,
              r.steady ? "" : " NOT STEADY");
  return r;
}

}  // namespace

TEST(PsmConvergence, DefaultsAreTheStudyPick) {
  EXPECT_EQ(default_psm_set().label(), study_pick().label());
  EXPECT_EQ(study_pick().label(), "BGK, NT, sampling 4");
}

TEST(PsmConvergence, ZickHomsyTableAndSeriesAgree) {
  // The series (Sangani & Acrivos 1982) that fills the table below phi 0.216 matches it at 0.1 %.
  EXPECT_NEAR(zick_homsy_simple_cubic_K(0.125), 4.292, 1e-12);
  EXPECT_NEAR(zick_homsy_simple_cubic_K(0.124999), 4.292, 0.005);
  EXPECT_NEAR(zick_homsy_simple_cubic_K(0.0640001), 2.810, 0.004);
  EXPECT_THROW(zick_homsy_simple_cubic_K(0.6), std::invalid_argument);
}

// Dense (phi 0.45, the packed bed's regime) and moderate (0.216) arrays at tau 0.52: the error falls
// from N ~ 6 to N ~ 12 cells per diameter and is below 3 % at N ~ 12 (measured with BGK + NT +
// sampling 4: phi 0.45 -13.8 % -> -1.1 %, phi 0.216 -6.3 % -> +0.3 %; the closed form
// gives -42.6 % -> -9.0 % and -13.1 % -> -1.9 %).
TEST(PsmConvergence, DefaultsConvergeOnDenseArrayAtBedTau) {
  const ArrayResult a = run(0.45, 6), b = run(0.45, 12);
  ASSERT_TRUE(a.steady && b.steady);
  EXPECT_LT(std::abs(b.ratio() - 1), std::abs(a.ratio() - 1));
  EXPECT_LT(std::abs(b.ratio() - 1), 0.03);
}

TEST(PsmConvergence, DefaultsConvergeOnModerateArrayAtBedTau) {
  const ArrayResult a = run(0.216, 6), b = run(0.216, 12);
  ASSERT_TRUE(a.steady && b.steady);
  EXPECT_LT(std::abs(b.ratio() - 1), std::abs(a.ratio() - 1));
  EXPECT_LT(std::abs(b.ratio() - 1), 0.03);
}

// At tau 0.7 the same set converges from below, more slowly (the PSM weight B(eps, tau) lets
// more gas through partly covered nodes): phi 0.216 measured -22.6 % at N 5.96, -5.7 % at 11.91.
TEST(PsmConvergence, DefaultsConvergeAtHigherTau) {
  const ArrayResult a = run(0.216, 6, 0.7), b = run(0.216, 12, 0.7);
  ASSERT_TRUE(a.steady && b.steady);
  EXPECT_LT(b.ratio(), 1.0);
  EXPECT_GT(b.ratio(), a.ratio());
  EXPECT_LT(1 - b.ratio(), 0.5 * (1 - a.ratio()));  // at least first order: halving dx halves the error
  EXPECT_LT(1 - b.ratio(), 0.08);
}
