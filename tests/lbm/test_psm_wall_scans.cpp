// PSM effective wall position: the scans behind the tables of docs/models/psm-wall-position.md
// (disabled; run e.g. test_lbm_wall --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_ScanTable').
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "psm_wall_rig.h"

using namespace psm_wall;

TEST(LbmPsmWall, DISABLED_ScanTable) {
  // Offsets at H = 12 and 24 fluid nodes; delta(W) = delta0 + c / W separates a first-order wall shift
  // delta0 (a fixed length in cells) from a slip-type term c (the bounce-back kind, vanishing as 1/W).
  const double taus[] = {0.52, 0.557, 0.6, 0.8, 1.0, 1.5};  // BGK/NT/NT also ran at 0.528 and 0.585 (doc)
  const double fs[] = {0.0, 0.25, 0.5, 0.75};
  const char* sk = std::getenv("PSM_SCAN_SKIP");  // rows to skip (resume a long scan)
  const int skip = sk ? std::atoi(sk) : 0;
  int row = 0;
  std::printf("| collision | term | B | tau | d0 f=0 | d0 f=0.25 | d0 f=0.5 | d0 f=0.75 | mean d0 | d(H=12) f=0/.25/.5/.75 | max resid | max curv-1 |\n");
  for (Collision col : {Collision::BGK, Collision::TRT})
    for (Weighting wt : {Weighting::NobleTorczynski, Weighting::SolidFraction})
      for (SolidTerm term : {SolidTerm::NobleTorczynski, SolidTerm::OwenSC2, SolidTerm::OwenSC3})
        for (double tau : taus) {
          if (++row <= skip) continue;
          double d0[4], d20[4], mean = 0, res = 0, cv = 0;
          for (int k = 0; k < 4; ++k) {
            WallCase wc;
            wc.term = term; wc.weighting = wt; wc.collision = col; wc.tau = tau; wc.f = fs[k]; wc.ns = 6;
            wc.H = 12;
            WallResult a = run_wall(wc);
            wc.H = 24;
            WallResult b = run_wall(wc);
            d0[k] = (b.W_geo * b.delta - a.W_geo * a.delta) / (b.W_geo - a.W_geo);
            d20[k] = a.delta;
            mean += 0.25 * d0[k];
            res = std::max({res, a.resid, b.resid});
            cv = std::max({cv, std::abs(a.curv_ratio - 1), std::abs(b.curv_ratio - 1)});
          }
          std::printf("| %s | %s | %s | %.3f | %+.3f | %+.3f | %+.3f | %+.3f | %+.3f | %+.3f %+.3f %+.3f %+.3f | %.0e | %.0e |\n",
                      col == Collision::BGK ? "BGK" : "TRT", term_name(term),
                      wt == Weighting::NobleTorczynski ? "NT" : "eps", tau, d0[0], d0[1], d0[2], d0[3], mean, d20[0],
                      d20[1], d20[2], d20[3], res, cv);
          std::fflush(stdout);
        }
}

TEST(LbmPsmWall, DISABLED_SolidFractionLimitScan) {
  for (Collision c : {Collision::BGK, Collision::TRT})
    for (double f : {0.25, 0.5, 0.75})
      for (double tau : {0.505, 0.52, 0.557, 0.8, 1.0}) {
        WallCase wc;
        wc.weighting = Weighting::SolidFraction;
        wc.collision = c;
        wc.tau = tau;
        wc.f = f;
        wc.H = 12;
        wc.ns = 6;
        WallResult r = run_wall(wc);
        std::printf("B=eps %s f %.2f tau %.3f: delta(H=12) %+.4f resid %.0e steps %ld\n", c == Collision::BGK ? "BGK" : "TRT", f,
                    tau, r.delta, r.resid, r.steps);
        std::fflush(stdout);
      }
}

TEST(LbmPsmWall, DISABLED_InclinedAndGap) {
  PsmOptions nt, sf;
  sf.weighting = Weighting::SolidFraction;
  for (double tau : {0.528, 0.557, 0.585, 0.8, 1.0})
    for (int w = 0; w < 2; ++w) {
      double mean = 0;
      std::printf("inclined 45deg W=20 %s tau %.3f:", w ? "B=eps" : "NT", tau);
      for (double va : {0.0, 0.25, 0.5, 0.75}) {
        InclinedResult r = run_inclined(40, 20, va, tau, Collision::BGK, w ? sf : nt);
        std::printf(" %+.4f (res %.0e un %.0e)", r.delta, r.resid, r.max_un);
        mean += 0.25 * r.delta;
      }
      std::printf(" mean %+.4f\n", mean);
      std::fflush(stdout);
    }
  for (double tau : {0.557, 1.0})
    for (double G : {0.3, 0.6, 1.0, 1.5, 2.0, 3.0, 4.0}) {
      const double ya = 5.3;
      std::printf("gap G %.2f tau %.3f: Q/Q_Poiseuille NT two owners %.4f one owner %.4f | B=eps %.4f\n", G, tau,
                  gap_flux_ratio(G, ya, 16, tau, Collision::BGK, nt, false), gap_flux_ratio(G, ya, 16, tau, Collision::BGK, nt, true),
                  gap_flux_ratio(G, ya, 16, tau, Collision::BGK, sf, false));
      std::fflush(stdout);
    }
}

TEST(LbmPsmWall, DISABLED_SphereScan) {
  SolidMapOptions cf, smp;
  smp.method = FractionMethod::Sampling;
  smp.samples_per_axis = 8;
  std::printf("| N | collision | B | map | tau | K | K_SA | K/K_SA | delta = a - a_h [cells] | delta*N |\n");
  for (int N : {4, 8})
    for (Collision col : {Collision::BGK, Collision::TRT})
      for (int w = 0; w < 2; ++w)
        for (int m = 0; m < 2; ++m) {
          if (m == 1 && (col == Collision::TRT || w == 1)) continue;
          for (double tau : {0.52, 0.528, 0.557, 0.585, 0.6, 0.8, 1.0, 1.5}) {
            PsmOptions po;
            po.weighting = w ? Weighting::SolidFraction : Weighting::NobleTorczynski;
            SphereResult r = sphere_array(N, tau, col, po, m ? smp : cf);
            std::printf("| %d | %s | %s | %s | %.3f | %.4f | %.4f | %.4f | %+.4f | %+.3f |\n", N, col == Collision::BGK ? "BGK" : "TRT",
                        w ? "eps" : "NT", m ? "sampling 8" : "closed form", tau, r.K, r.K_ref, r.K / r.K_ref, r.delta, r.delta * N);
            std::fflush(stdout);
          }
        }
}

TEST(LbmPsmWall, DISABLED_SphereAtPackedBedPoints) {
  // The resolutions and tau of the packed-bed runs (docs/validation.md "LBM-DEM": packed bed and Figure 1 points).
  struct P {
    double N;
    int L;
    double tau;
    Collision col;
  };
  SolidMapOptions cf, smp;
  smp.method = FractionMethod::Sampling;
  smp.samples_per_axis = 8;
  for (P p : {P{4, 8, 0.528, Collision::TRT}, P{6.49, 13, 0.557, Collision::BGK}, P{9.7, 20, 0.585, Collision::BGK}})
    for (int m = 0; m < 2; ++m) {
      SphereResult r = sphere_array(p.N, p.tau, p.col, PsmOptions{}, m ? smp : cf, p.L);
      std::printf("| %.2f | %d | %s | %.3f | %s | %.4f | %.4f | %+.4f |\n", p.N, p.L, p.col == Collision::BGK ? "BGK" : "TRT",
                  p.tau, m ? "sampling 8" : "closed form", r.K, r.K / r.K_ref, r.delta);
      std::fflush(stdout);
    }
}

TEST(LbmPsmWall, DISABLED_InclinedMapRule) {
  PsmOptions nt;
  for (double tau : {0.528, 0.557, 0.585, 1.0})
    for (int lin = 0; lin < 2; ++lin) {
      double mean = 0;
      std::printf("inclined 45deg W=20 NT BGK tau %.3f %s:", tau, lin ? "linear ramp (closed-form rule)" : "exact fractions");
      for (double va : {0.0, 0.25, 0.5, 0.75}) {
        InclinedResult r = run_inclined(40, 20, va, tau, Collision::BGK, nt, lin);
        std::printf(" %+.4f", r.delta);
        mean += 0.25 * r.delta;
      }
      std::printf(" mean %+.4f\n", mean);
      std::fflush(stdout);
    }
}

TEST(LbmPsmWall, DISABLED_SphereTerms) {
  // The solid terms on the sphere array at the packed-bed point tau = 0.557 (BGK, NT weighting).
  const SolidMapOptions cf;
  for (SolidTerm t : {SolidTerm::NobleTorczynski, SolidTerm::OwenSC2, SolidTerm::OwenSC3})
    for (double N : {4.0, 6.49, 8.0}) {
      PsmOptions po;
      po.term = t;
      SphereResult r = sphere_array(N, 0.557, Collision::BGK, po, cf, int(std::lround(2 * N)));
      std::printf("| %s | %.2f | %.4f | %+.4f |\n", term_name(t), N, r.K / r.K_ref, r.delta);
      std::fflush(stdout);
    }
}
