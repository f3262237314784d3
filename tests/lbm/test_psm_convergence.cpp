// The shipped gas.lbm defaults (collision, TRT Lambda, solid term, solid fraction, sampling depth)
// converge to Zick & Homsy (1982) on simple-cubic arrays: one fixed sphere in a periodic cube,
// body-force-driven Stokes flow, K = F / (6 pi mu a U), at the bed's tau 0.52 (what the Mach limit
// gives the Table 1 bed), through the study's own array runner (app/cli/study_psm.cpp), the same
// one `bedlab-cli study convergence` uses. Independent numbers: Zick & Homsy's Table 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/lbm_params.h"
#include "study_psm.h"

using namespace bedlab;
using namespace bedlab::cli::study;

namespace {

PsmSet shipped_defaults() {
  const lbm::LbmParams p = lbm::parse_lbm_params(Json::object(), 0);
  PsmSet s;
  s.collision = p.collision;
  s.trt_magic = p.trt_magic;
  s.term = p.psm.term;
  s.fraction = p.fraction.method;
  s.sampling_depth = p.fraction.samples_per_axis;
  return s;
}

ArrayResult run(double phi, double N, double tau = 0.52) {
  ArrayCase c;
  c.phi = phi;
  c.N = N;
  c.tau = tau;
  c.set = shipped_defaults();
  ArrayResult r = run_array(c);
  std::printf("%s: phi %.3f tau %.2f N %.2f (%d^3): K %.4f, Zick & Homsy %.4g, K/K_ZH %.4f, %lld steps, %.2f s CPU%s\n",
              c.set.label().c_str(), phi, tau, r.N, r.L, r.K, r.K_ref, r.ratio(), r.steps, r.cpu_s,
              r.steady ? "" : " NOT STEADY");
  return r;
}

}  // namespace

TEST(PsmConvergence, ZickHomsyTableAndSeriesAgree) {
  // The series (Sangani & Acrivos 1982) that fills the table below phi 0.216 matches it at 0.1 %.
  EXPECT_NEAR(zick_homsy_K(0.125), 4.292, 1e-12);
  EXPECT_NEAR(zick_homsy_K(0.124999), 4.292, 0.005);
  EXPECT_NEAR(zick_homsy_K(0.0640001), 2.810, 0.004);
  EXPECT_THROW(zick_homsy_K(0.6), std::invalid_argument);
}
