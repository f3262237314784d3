// PSM effective wall position: the asserting checks (rig, method and numbers: psm_wall_rig.h,
// docs/models/psm-wall-position.md). Each test < 20 s on one core.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "psm_wall_rig.h"

using namespace psm_wall;

// Analytic: halfway bounce-back + BGK/TRT puts the Poiseuille zero where W^2 = H^2 + (16 Lambda - 3)/3
// (see the header). Checks the fitting procedure itself. Tolerance 2e-3 on W^2 (H = 12).
TEST(LbmPsmWall, FitRecoversBounceBackSlipOfGinzburg) {
  struct C {
    Collision col;
    double tau;
  };
  for (C c : {C{Collision::BGK, 0.6}, C{Collision::BGK, 1.0}, C{Collision::TRT, 0.6}, C{Collision::TRT, 1.2}}) {
    WallCase wc;
    wc.bounce_back = true;
    wc.collision = c.col;
    wc.tau = c.tau;
    wc.H = 12;
    WallResult r = run_wall(wc);
    const double lam = c.col == Collision::BGK ? (c.tau - 0.5) * (c.tau - 0.5) : 3.0 / 16;
    const double expect = (16 * lam - 3) / 3, got = r.W_fit * r.W_fit - 144.0;
    std::printf("bounce-back %s tau %.2f: W_fit^2 - H^2 = %+.5f (analytic %+.5f), curvature ratio %.6f\n",
                c.col == Collision::BGK ? "BGK" : "TRT", c.tau, got, expect, r.curv_ratio);
    EXPECT_NEAR(got, expect, 2e-3);
    EXPECT_NEAR(r.curv_ratio, 1, 1e-6);
  }
}

// Analytic: a periodic box entirely covered (eps = 1, particle at rest, no force) keeps a uniform state
// under streaming, and each step maps the node momentum j to (solid terms at B = 1, psm.h):
//   NT: U_s + u - j -> 0;  SC2: U_s + (1 - omega)(j - u) -> 0;  SC3: 2 U_s - j -> -j.
// So NT and SC2 stop the fluid in one step and SC3 reverses it every step (undamped). (The seed's
// printed term, U_s - 2 j -> -2 j, would double it every step; the scene parser refuses it.)
TEST(LbmPsmWall, FullyCoveredNodesMomentumMapIsExact) {
  struct C {
    SolidTerm term;
    double lambda;
  };
  for (C c : {C{SolidTerm::NobleTorczynski, 0.0}, C{SolidTerm::OwenSC2, 0.0}, C{SolidTerm::OwenSC3, -1.0}}) {
    const double u0 = 1e-6;
    PsmOptions po;
    po.term = c.term;
    LatticeSpec s;
    s.nx = s.ny = s.nz = 3;
    s.tau = 0.7;
    Lattice<double> lat(s);
    lat.fill_equilibrium(0, {u0, 0, 0});
    SolidNodes nodes;
    for (int z = 0; z < 3; ++z)
      for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 3; ++x) {
          SolidNode n;
          n.cell = lat.cell(x, y, z);
          n.count = 1;
          n.eps[0] = 1.0f;
          nodes.nodes.push_back(n);
        }
    std::vector<ParticleState> parts{{{1.5, 1.5, 1.5}, {}, {}, 1.0}};
    std::vector<Vec3> F, Tq;
    double expect = u0;
    for (int k = 1; k <= 10; ++k) {
      lat.stream_collide();
      psm_collide(lat, nodes, parts, po, F, Tq);
      lat.finish_step();
      expect *= c.lambda;
      const double ux = lat.macroscopic(1, 2, 0).ux;
      EXPECT_NEAR(ux, expect, 1e-12 + 1e-9 * std::abs(expect)) << term_name(c.term) << " step " << k;
    }
    std::printf("fully covered box, %s: u after 10 steps %.4e (u0 %.0e, factor %.0f per step)\n", term_name(c.term),
                lat.macroscopic(1, 1, 1).ux, u0, c.lambda);
  }
}

// Fully covered slab (f = 0: no fractional layer; B = 1 for either weighting), H = 12, against the
// geometric wall at the eps = 1 face:
//  * SC3 at B = 1 is g_i <- g_-i + 6 w_i e_i.U_s, i.e. bounce-back at the face: the fitted width must
//    obey the halfway bounce-back law W^2 - H^2 = (16 Lambda - 3)/3 (first test) within 2e-3;
//  * NT (default) at B = 1 keeps the wall within 0.06 cells of the face (measured -0.013 .. +0.045);
//  * SC2 at B = 1 and tau = 1 sets the node to f^eq(U_s): the wall is at the first solid node's
//    centre, 0.5 cells inside (measured 0.489 / 0.483 at H = 12, 0.500 extrapolated in H).
TEST(LbmPsmWall, FullyCoveredSlabWallPosition) {
  for (Collision col : {Collision::BGK, Collision::TRT}) {
    const char* cn = col == Collision::BGK ? "BGK" : "TRT";
    for (double tau : {0.557, 1.0}) {
      WallCase wc;
      wc.collision = col;
      wc.tau = tau;
      wc.H = 12;
      wc.ns = 6;
      wc.term = SolidTerm::OwenSC3;
      WallResult r3 = run_wall(wc);
      const double lam = col == Collision::BGK ? (tau - 0.5) * (tau - 0.5) : 3.0 / 16;
      const double w2 = r3.W_fit * r3.W_fit - r3.W_geo * r3.W_geo, expect = (16 * lam - 3) / 3;
      wc.term = SolidTerm::NobleTorczynski;
      WallResult rn = run_wall(wc);
      std::printf("fully covered slab %s tau %.3f: SC3 W^2 - H^2 = %+.5f (bounce-back %+.5f); NT offset %+.4f cells\n", cn,
                  tau, w2, expect, rn.delta);
      EXPECT_NEAR(w2, expect, 2e-3) << cn << " tau " << tau;
      EXPECT_LT(std::abs(rn.delta), 0.06) << cn << " tau " << tau;
    }
    WallCase wc;
    wc.collision = col;
    wc.tau = 1.0;
    wc.H = 12;
    wc.ns = 6;
    wc.term = SolidTerm::OwenSC2;
    WallResult r2 = run_wall(wc);
    std::printf("fully covered slab %s tau 1: SC2 offset %+.4f cells (node centre: +0.5)\n", cn, r2.delta);
    EXPECT_NEAR(r2.delta, 0.5, 0.02) << cn;
  }
}

// Where a fractional layer (eps = f) puts the wall depends on the weighting's limit as tau -> 1/2,
// measured against the geometric wall (the independent number) with H = 12 fluid nodes:
//  * NT: B / (tau - 1/2) -> eps / (1 - eps), i.e. the solid term's rate over the viscosity nu =
//    (tau - 1/2)/3 tends to a finite, tau-free ratio. The layer is then a fixed Brinkman friction, the
//    wall sits within 0.07 cells of the geometric one for every f (measured -0.035..-0.053 at
//    tau = 0.52-0.557) and moves by < 0.015 cells between tau = 0.557 and 0.52. The hypothesis "a
//    half-covered node is nearly fluid at tau ~ 1/2" would instead put the wall at the eps = 1 face,
//    delta = +f (0.25 .. 0.75): refuted.
TEST(LbmPsmWall, NobleTorczynskiWeightingKeepsPartialWallGeometricAsTauToHalf) {
  for (double f : {0.25, 0.5, 0.75}) {
    double d[2];
    int k = 0;
    for (double tau : {0.52, 0.557}) {
      WallCase wc;
      wc.tau = tau;
      wc.f = f;
      wc.H = 12;
      wc.ns = 6;
      WallResult r = run_wall(wc);
      d[k++] = r.delta;
      std::printf("NT weighting, BGK, f %.2f tau %.3f: wall offset %+.4f cells (into the solid > 0), fit residual %.0e\n", f,
                  tau, r.delta, r.resid);
      EXPECT_LT(std::abs(r.delta), 0.07) << "f " << f << " tau " << tau;
    }
    EXPECT_LT(std::abs(d[0] - d[1]), 0.015) << "f " << f;
  }
}

//  * B = eps: B / (tau - 1/2) -> infinity, so as tau -> 1/2 the fractional node becomes solid and the
//    wall moves to its fluid-side face: delta -> -(1 - f) (into the fluid; a particle hydrodynamically
//    larger by up to a cell). Tolerance 0.04 at tau = 0.51 (measured -0.757 / -0.516 / -0.269 at 0.505).
TEST(LbmPsmWall, SolidFractionWeightingMovesWallToFluidFaceAsTauToHalf) {
  for (double f : {0.25, 0.5, 0.75}) {
    WallCase wc;
    wc.weighting = Weighting::SolidFraction;
    wc.tau = 0.51;
    wc.f = f;
    wc.H = 12;
    wc.ns = 6;
    WallResult r = run_wall(wc);
    std::printf("B = eps, BGK, f %.2f tau 0.510: wall offset %+.4f cells (limit %+.2f)\n", f, r.delta, -(1 - f));
    EXPECT_NEAR(r.delta, -(1 - f), 0.04) << "f " << f;
  }
}

// A sphere (closed-form map, NT weighting, BGK) in a simple-cubic array at N = 4 and 8 cells per
// diameter, against the Sangani-Acrivos drag (independent number): the drag is low at every tau, i.e.
// the sphere is hydrodynamically smaller (delta = a - a_h > 0), and the deficit grows with tau -- it is
// smallest near tau = 1/2, opposite to the "nodes nearly fluid as tau -> 1/2" picture -- and falls
// with resolution. B = eps gives a sphere hydrodynamically larger than its geometry at tau = 0.557.
TEST(LbmPsmWall, SphereHydrodynamicRadiusDeficitGrowsWithTauAndFallsWithResolution) {
  const SolidMapOptions cf;
  double prev = -1;
  for (double tau : {0.52, 0.557, 0.8, 1.0}) {
    SphereResult r = sphere_array(4, tau, Collision::BGK, PsmOptions{}, cf);
    std::printf("sphere N=4 NT BGK tau %.3f: K/K_SA %.4f, a - a_h = %+.4f cells\n", tau, r.K / r.K_ref, r.delta);
    EXPECT_GT(r.delta, 0) << "tau " << tau;
    EXPECT_GT(r.delta, prev) << "tau " << tau;
    prev = r.delta;
  }
  SphereResult n4 = sphere_array(4, 0.557, Collision::BGK, PsmOptions{}, cf);
  SphereResult n8 = sphere_array(8, 0.557, Collision::BGK, PsmOptions{}, cf);
  std::printf("sphere NT BGK tau 0.557: a - a_h = %+.4f (N=4) %+.4f (N=8) cells\n", n4.delta, n8.delta);
  EXPECT_LT(n8.delta, 0.5 * n4.delta);
  PsmOptions eps;
  eps.weighting = Weighting::SolidFraction;
  SphereResult e4 = sphere_array(4, 0.557, Collision::BGK, eps, cf);
  std::printf("sphere N=4 B=eps BGK tau 0.557: K/K_SA %.4f, a - a_h = %+.4f cells\n", e4.K / e4.K_ref, e4.delta);
  EXPECT_GT(e4.K, e4.K_ref);
}
