// Partially saturated cells: solid fractions, periodic-array drag vs Zick & Homsy, rest and
// Galilean checks, the seed's printed solid term.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lbm/lattice.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

using namespace bedlab::lbm;
using bedlab::Vec3;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct DragResult {
  double K, momentum_balance, d_cells;
};

// One sphere (centre at the box centre, moving with velocity us) in a periodic cube of L cells,
// solid fraction phi, driven by a body force g along x. K = F / (6 pi mu a U) with U the
// superficial velocity relative to the sphere (mean over all nodes of u - U_s) and F the total
// force on the sphere (hydrodynamic exchange + the body force on its own nodes, = g L^3 at steady state).
// remap < 0: the solid fractions are re-mapped every step; >= 0: map_if_moved with that distance.
DragResult periodic_drag(double phi, double N, double us = 0, double tau = 0.8, Collision col = Collision::BGK,
                         double remap = -1) {
  const int L = int(std::lround(N * std::cbrt(kPi / (6 * phi))));
  const double d = L * std::cbrt(6 * phi / kPi), a = 0.5 * d, nu = (tau - 0.5) / 3;
  const double Kguess = 1 / (1 - 1.7601 * std::cbrt(phi) + phi);
  const double Utarget = 2e-3 / N * 8;  // keeps the particle Reynolds number ~ 0.1
  const double g = 6 * kPi * nu * a * Kguess * Utarget / (double(L) * L * L);
  LatticeSpec s;
  s.nx = s.ny = s.nz = L;
  s.collision = col;
  s.tau = tau;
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
  for (int block = 0; block < 60; ++block) {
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
    K = (fsum / period) / (6 * kPi * nu * a * (usum / period));
    bal = std::abs(bsum / period) / (g * L * L * L);
    if (block > 3 && std::abs(K - Kold) < 2e-5 * K) break;
    Kold = K;
  }
  return {K, bal, d};
}

// Zick & Homsy (1982), simple cubic array, Table 2 (K = F / (6 pi mu a U)).
struct ZH { double phi, K; };
constexpr ZH kZickHomsy[] = {{0.064, 2.810}, {0.125, 4.292}, {0.216, 7.442}};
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
    double v = nodes.volume(0), exact = 4.0 / 3 * kPi * 64;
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

TEST(LbmPsm, SeedPrintedTermGivesSpuriousForceInUniformStream) {
  // A sphere carried by a uniform stream (U_s = u) must feel no force. The original NT term gives
  // exactly 0; the seed's printed term gives F = 2 rho0 u sum B (from -sum B (f_-i^eq - f_i^eq) e_i).
  for (SolidTerm t : {SolidTerm::NobleTorczynski, SolidTerm::SeedPrinted, SolidTerm::OwenSC2, SolidTerm::OwenSC3}) {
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
    if (t == SolidTerm::SeedPrinted)
      EXPECT_NEAR(F[0].x, 2 * u * weight_sum(nodes, 0, s.tau, po.weighting), 1e-12);
    else
      EXPECT_LT(norm(F[0]), 1e-13) << int(t);
  }
}

TEST(LbmPsm, PeriodicArrayDragApproachesZickHomsy) {
  // Independent numbers: Zick & Homsy (1982) K for a simple-cubic array. Error must fall as the
  // resolution rises (4 -> 8 -> 16 cells per diameter) and be below 8 % at 16 (measured 2.2, 3.4, 6.0 %).
  for (const ZH& zh : kZickHomsy) {
    double prev = 1e9;
    for (double N : {4.0, 8.0, 16.0}) {
      DragResult r = periodic_drag(zh.phi, N);
      double err = std::abs(r.K / zh.K - 1);
      std::printf("Zick-Homsy phi=%.3f N=%.0f (d=%.2f cells): K=%.4f ref %.3f error %.2f %% (momentum balance %.1e)\n",
                  zh.phi, N, r.d_cells, r.K, zh.K, 100 * err, r.momentum_balance);
      EXPECT_LT(err, prev) << "phi " << zh.phi << " N " << N;
      EXPECT_LT(r.momentum_balance, 1e-3);
      prev = err;
    }
    EXPECT_LT(prev, 0.08) << "phi " << zh.phi;
  }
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
