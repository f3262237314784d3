// Partially saturated cells: solid fractions, periodic-array drag vs Zick & Homsy, rest and
// Galilean checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/correlations.h"
#include "lbm/lattice.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

using namespace bedlab::lbm;
using bedlab::Vec3;

namespace {

struct DragResult {
  double K, momentum_balance, d_cells;
};

// One sphere (centre at the box centre, moving with velocity us) in a periodic cube of L cells,
// solid fraction phi, driven by a body force g along x. K = F / (6 pi mu a U) with U the
// superficial velocity relative to the sphere (mean over all nodes of u - U_s) and F the total
// force on the sphere (hydrodynamic exchange + the body force on its own nodes, = g L^3 at steady state).
// remap < 0: the solid fractions are re-mapped every step; >= 0: map_if_moved with that distance.
DragResult periodic_drag(double phi, double N, double us = 0, double tau = 0.8, Collision col = Collision::BGK,
                         double remap = -1, double trt_magic = 3.0 / 16, int max_blocks = 60) {
  const int L = int(std::lround(N * std::cbrt(std::numbers::pi / (6 * phi))));
  const double d = L * std::cbrt(6 * phi / std::numbers::pi), a = 0.5 * d, nu = (tau - 0.5) / 3;
  const double Kguess = 1 / (1 - 1.7601 * std::cbrt(phi) + phi);
  const double Utarget = 2e-3 / N * 8;  // keeps the particle Reynolds number ~ 0.1
  const double g = 6 * std::numbers::pi * nu * a * Kguess * Utarget / (double(L) * L * L);
  LatticeSpec s;
  s.nx = s.ny = s.nz = L;
  s.collision = col;
  s.tau = tau;
  s.trt_magic = trt_magic;
  s.body_force = {g, 0, 0};
  Lattice<double> lat(s);
  lat.fill_equilibrium(0, {us + Utarget, 0, 0});
  std::vector<ParticleState> parts{{{0.5 * L, 0.5 * L, 0.5 * L}, {us, 0, 0}, {}, a}};
  SolidMapper mapper;
  SolidNodes nodes;
  std::vector<Vec3> F, Tq;
  PsmOptions po;
  mapper.map(s, parts, {}, nodes);
  const int period = us > 0 ? int(std::lround(1 / us)) : 100;  // average over one cell crossing
  double K = 0, Kold = 0, bal = 0;
  for (int block = 0; block < max_blocks; ++block) {
    double fsum = 0, usum = 0, bsum = 0;
    for (int k = 0; k < period; ++k) {
      if (us > 0) {
        parts[0].x.x = std::fmod(parts[0].x.x + us, double(L));
        if (remap < 0) {
          mapper.map(s, parts, {}, nodes);
        } else {
          SolidMapOptions mo;
          mo.remap_distance = remap;
          mapper.map_if_moved(s, parts, mo, nodes);
        }
      }
      lat.stream_collide();
      psm_collide(lat, nodes, parts, po, F, Tq);
      lat.finish_step();
      double wb = weight_sum(nodes, 0, tau, po.weighting);
      fsum += F[0].x + g * wb;
      bsum += F[0].x + g * wb - g * L * L * L;
      if (k % 25 == 0) {
        double u = 0;
        for (int z = 0; z < L; ++z)
          for (int y = 0; y < L; ++y)
            for (int x = 0; x < L; ++x) u += lat.macroscopic(x, y, z).ux - us;
        usum += 25 * u / (double(L) * L * L);
      }
    }
    K = (fsum / period) / (6 * std::numbers::pi * nu * a * (usum / period));
    bal = std::abs(bsum / period) / (g * L * L * L);
    if (block > 3 && std::abs(K - Kold) < 2e-5 * K) break;
    Kold = K;
  }
  return {K, bal, d};
}

// Solid fractions of the simple-cubic arrays checked against Zick & Homsy's Table 2 entries.
constexpr double kZickHomsyPhi[] = {0.064, 0.125, 0.216};
}  // namespace

TEST(LbmPsm, SolidFractionVolumeMatchesSphere) {
  // Sum of eps over nodes = (4/3) pi r^3 (independent: geometry). Closed form within 1 %, sampling
  // within 0.5 % at r = 4 cells; off-lattice centre.
  for (FractionMethod m : {FractionMethod::ClosedForm, FractionMethod::Sampling}) {
    LatticeSpec s;
    s.nx = s.ny = s.nz = 16;
    SolidMapOptions o;
    o.method = m;
    o.samples_per_axis = 8;
    SolidMapper mapper;
    SolidNodes nodes;
    mapper.map(s, {{{8.3, 7.9, 8.17}, {}, {}, 4.0}}, o, nodes);
    double v = nodes.volume(0), exact = 4.0 / 3 * std::numbers::pi * 64;
    std::printf("solid fraction %s: volume %.3f vs %.3f (%.2e)\n", m == FractionMethod::ClosedForm ? "closed_form" : "sampling",
                v, exact, v / exact - 1);
    EXPECT_NEAR(v / exact, 1, m == FractionMethod::ClosedForm ? 0.01 : 0.005);
  }
}

TEST(LbmPsm, RestingSphereInQuiescentGasFeelsNoForce) {
  LatticeSpec s;
  s.nx = s.ny = s.nz = 12;
  s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip};
  Lattice<double> lat(s);
  lat.fill_equilibrium(0, {});
  std::vector<ParticleState> parts{{{6.2, 5.9, 6.1}, {}, {}, 3.0}};
  SolidMapper mapper;
  SolidNodes nodes;
  mapper.map(s, parts, {}, nodes);
  std::vector<Vec3> F, Tq;
  for (int k = 0; k < 200; ++k) {
    lat.stream_collide();
    psm_collide(lat, nodes, parts, {}, F, Tq);
    lat.finish_step();
  }
  EXPECT_LT(norm(F[0]), 1e-14);
  EXPECT_LT(norm(Tq[0]), 1e-14);
}

TEST(LbmPsm, SolidTermsGiveNoForceInUniformStream) {
  // A sphere carried by a uniform stream (U_s = u) must feel no force (Galilean invariance); every
  // implemented term gives 0 to round-off (the seed's printed term, refused by the parser, would give
  // F = 2 rho0 u sum B).
  for (SolidTerm t : {SolidTerm::NobleTorczynski, SolidTerm::OwenSC2, SolidTerm::OwenSC3}) {
    LatticeSpec s;
    s.nx = s.ny = s.nz = 12;
    const double u = 0.01;
    Lattice<double> lat(s);
    lat.fill_equilibrium(0, {u, 0, 0});
    std::vector<ParticleState> parts{{{6, 6, 6}, {u, 0, 0}, {}, 3.0}};
    SolidMapper mapper;
    SolidNodes nodes;
    mapper.map(s, parts, {}, nodes);
    PsmOptions po;
    po.term = t;
    std::vector<Vec3> F, Tq;
    lat.stream_collide();
    psm_collide(lat, nodes, parts, po, F, Tq);
    EXPECT_LT(norm(F[0]), 1e-13) << int(t);
  }
}

TEST(LbmPsm, PeriodicArrayDragApproachesZickHomsy) {
  // Independent numbers: Zick & Homsy (1982) K for a simple-cubic array. Error must fall as the
  // resolution rises (4 -> 8 -> 16 cells per diameter) and be below 8 % at 16 (measured 2.2, 3.4, 6.0 %).
  for (const double phi : kZickHomsyPhi) {
    const double K_zh = bedlab::zick_homsy_simple_cubic_K(phi);
    double prev = 1e9;
    for (double N : {4.0, 8.0, 16.0}) {
      DragResult r = periodic_drag(phi, N);
      double err = std::abs(r.K / K_zh - 1);
      std::printf("Zick-Homsy phi=%.3f N=%.0f (d=%.2f cells): K=%.4f ref %.3f error %.2f %% (momentum balance %.1e)\n",
                  phi, N, r.d_cells, r.K, K_zh, 100 * err, r.momentum_balance);
      EXPECT_LT(err, prev) << "phi " << phi << " N " << N;
      EXPECT_LT(r.momentum_balance, 1e-3);
      prev = err;
    }
    EXPECT_LT(prev, 0.08) << "phi " << phi;
  }
}

TEST(LbmPsm, DenseArrayDragAtBedTauApproachesZickHomsyAndTrtLambdaSetsTheError) {
  // The packed bed's regime: a dense simple-cubic array (phi = 0.45, Zick & Homsy K = 28.1; the
  // sphere spans 8.56 / 12.36 cells in a 9 / 13 cell box) at tau = 0.52, the tau the Mach limit gives
  // the Table 1 bed at N = 6-8. Independent number: Zick & Homsy. Asserted: for BGK and for TRT with
  // Lambda = 3/16 and 0.01 the error falls from 9 to 13 cells; at each size TRT's error grows with
  // Lambda (0.01 < 3/16), BGK (Lambda = (tau - 1/2)^2 = 4e-4) is the closest; BGK within 12 % at 13
  // cells. Measured (bench/lbm/dense_array.py, the same case through the CLI): K / K_ZH = 0.785 / 0.910
  // (BGK), 0.754 / 0.888 (TRT 0.01), 0.650 / 0.810 (TRT 3/16); at 18 and 27 cells TRT 3/16 reaches 0.895 /
  // 0.958, TRT 0.01 0.951 / 0.993: every variant converges to Zick & Homsy, Lambda = 3/16 slowest.
  const double phi = 0.45, K_zh = bedlab::zick_homsy_simple_cubic_K(phi), tau = 0.52;
  struct Variant { const char* name; Collision c; double magic; double err[2]; };
  Variant v[] = {{"BGK", Collision::BGK, 3.0 / 16, {}}, {"TRT 0.01", Collision::TRT, 0.01, {}},
                 {"TRT 3/16", Collision::TRT, 3.0 / 16, {}}};
  const double sizes[2] = {9 * std::cbrt(6 * phi / std::numbers::pi), 13 * std::cbrt(6 * phi / std::numbers::pi)};
  for (auto& x : v)
    for (int k = 0; k < 2; ++k) {
      DragResult r = periodic_drag(phi, sizes[k], 0, tau, x.c, -1, x.magic, 600);
      x.err[k] = 1 - r.K / K_zh;
      std::printf("dense array phi=%.2f tau=%.2f %-8s d=%.2f cells: K=%.3f ref %.1f (K/K_ZH %.3f, momentum balance %.1e)\n",
                  phi, tau, x.name, r.d_cells, r.K, K_zh, r.K / K_zh, r.momentum_balance);
      EXPECT_LT(r.momentum_balance, 1e-3);
    }
  for (const auto& x : v) {
    EXPECT_GT(x.err[0], x.err[1]) << x.name << ": error does not fall with resolution";
    EXPECT_GT(x.err[1], -0.05) << x.name;  // converging from below, no overshoot
  }
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(v[0].err[k], v[1].err[k]) << "BGK vs TRT 0.01 at size " << k;
    EXPECT_LT(v[1].err[k], v[2].err[k]) << "TRT 0.01 vs TRT 3/16 at size " << k;
  }
  EXPECT_LT(v[0].err[1], 0.12);
}

TEST(LbmPsm, MovingSphereDragMatchesFixedSphere) {
  // Galilean check: the same body force on a sphere moving at U_s = 0.01 (lattice) gives the same
  // K (relative superficial velocity), averaged over one cell crossing. Tolerance 3 %.
  DragResult fixed = periodic_drag(0.125, 8, 0);
  DragResult moving = periodic_drag(0.125, 8, 0.01);
  std::printf("Galilean: K fixed %.4f moving %.4f (%.2f %%)\n", fixed.K, moving.K, 100 * (moving.K / fixed.K - 1));
  EXPECT_NEAR(moving.K / fixed.K, 1, 0.03);
  // Re-mapping only after the sphere moved 0.1 cell (every 10th step here) keeps the same K:
  // against the fixed sphere, tolerance 3 % as above.
  DragResult lazy = periodic_drag(0.125, 8, 0.01, 0.8, Collision::BGK, 0.1);
  std::printf("Galilean, remap every 0.1 cell: K %.4f (%.2f %% from fixed)\n", lazy.K, 100 * (lazy.K / fixed.K - 1));
  EXPECT_NEAR(lazy.K / fixed.K, 1, 0.03);
}
