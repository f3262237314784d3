// Fluid-only lattice tests against analytic solutions and conservation laws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lbm/lattice.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

using namespace bedlab::lbm;
using bedlab::Vec3;

namespace {


// Plane Poiseuille flow between halfway bounce-back walls at z = 0 and z = H (H = nz nodes),
// driven by a body force g along x: u(z) = g z (H - z) / (2 nu), nu = (tau - 1/2)/3.
template <class T>
double poiseuille_error(Collision col, double tau, int H) {
  LatticeSpec s;
  s.nx = 3; s.ny = 3; s.nz = H;
  s.bc = {Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::NoSlip, Bc::NoSlip};
  s.collision = col;
  s.tau = tau;
  const double nu = (tau - 0.5) / 3, umax = 0.05, g = 8 * nu * umax / (H * H);
  s.body_force = {g, 0, 0};
  Lattice<T> lat(s);
  lat.fill_equilibrium(0, {});
  const int steps = int(12 * H * H / (std::numbers::pi * std::numbers::pi * nu));  // 12 slowest-mode decay times
  for (int k = 0; k < steps; ++k) lat.step();
  double err = 0;
  for (int z = 0; z < H; ++z) {
    double zz = z + 0.5, ua = g * zz * (H - zz) / (2 * nu);
    err = std::max(err, std::abs(lat.macroscopic(1, 1, z).ux - ua) / umax);
  }
  return err;
}

}  // namespace

TEST(LbmLattice, PoiseuilleBgkWithinOnePercent) {
  // Independent number: the parabolic profile. Tolerance 1 % of u_max at 24 nodes across.
  for (double tau : {0.6, 0.8, 1.0}) {
    double e = poiseuille_error<double>(Collision::BGK, tau, 24);
    std::printf("Poiseuille BGK tau=%.2f H=24: max error %.3e of u_max\n", tau, e);
    EXPECT_LT(e, 0.01) << "tau " << tau;
  }
}

TEST(LbmLattice, PoiseuilleTrtWithinOnePercentAnyTau) {
  // TRT with Lambda = 3/16 places the bounce-back wall exactly halfway for any tau.
  for (double tau : {0.55, 0.8, 2.0}) {
    double e = poiseuille_error<double>(Collision::TRT, tau, 24);
    std::printf("Poiseuille TRT tau=%.2f H=24: max error %.3e of u_max\n", tau, e);
    EXPECT_LT(e, 0.01) << "tau " << tau;
  }
  double ef = poiseuille_error<float>(Collision::TRT, 0.8, 24);
  std::printf("Poiseuille TRT float tau=0.80 H=24: max error %.3e of u_max\n", ef);
  EXPECT_LT(ef, 0.01);
}

TEST(LbmLattice, FreeSlipWallsGiveUniformShear) {
  // Free-slip (specular) walls at z: a body-force-driven flow has no wall friction, so the
  // velocity stays uniform across z and grows as g t (Newton's law for the whole fluid).
  LatticeSpec s;
  s.nx = 3; s.ny = 3; s.nz = 12;
  s.bc = {Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::FreeSlip, Bc::FreeSlip};
  s.tau = 0.8;
  s.body_force = {1e-5, 0, 0};
  Lattice<double> lat(s);
  lat.fill_equilibrium(0, {});
  const int steps = 500;
  for (int k = 0; k < steps; ++k) lat.step();
  for (int z = 0; z < s.nz; ++z)
    EXPECT_NEAR(lat.macroscopic(1, 1, z).ux, 1e-5 * (steps + 0.5), 1e-10) << "z " << z;
}

TEST(LbmLattice, SquareDuctMatchesSeriesSolution) {
  // Square duct (walls at y = 0, H and z = 0, H), force along x. Series solution (e.g. White,
  // Viscous Fluid Flow, eq. 3-48) for -b < y, z < b:
  // u = 16 b^2 G/(mu pi^3) sum_{n odd} (-1)^((n-1)/2)/n^3 [1 - cosh(n pi z/2b)/cosh(n pi/2)] cos(n pi y/2b)
  const int H = 24;
  LatticeSpec s;
  s.nx = 3; s.ny = H; s.nz = H;
  s.bc = {Bc::Periodic, Bc::Periodic, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip};
  s.collision = Collision::TRT;
  s.tau = 0.8;
  const double nu = (s.tau - 0.5) / 3, g = 2e-5;
  s.body_force = {g, 0, 0};
  Lattice<double> lat(s);
  lat.fill_equilibrium(0, {});
  const int steps = int(12 * H * H / (2 * std::numbers::pi * std::numbers::pi * nu));
  for (int k = 0; k < steps; ++k) lat.step();
  const double b = 0.5 * H;
  auto exact = [&](double y, double z) {
    double sum = 0;
    for (int n = 1; n < 80; n += 2) {
      double sgn = ((n - 1) / 2) % 2 == 0 ? 1 : -1;
      sum += sgn / (n * n * n) * (1 - std::cosh(n * std::numbers::pi * z / (2 * b)) / std::cosh(n * std::numbers::pi / 2)) *
             std::cos(n * std::numbers::pi * y / (2 * b));
    }
    return 16 * b * b * g / (nu * std::numbers::pi * std::numbers::pi * std::numbers::pi) * sum;
  };
  const double umax = exact(0, 0);
  double err = 0;
  for (int z = 0; z < H; ++z)
    for (int y = 0; y < H; ++y)
      err = std::max(err, std::abs(lat.macroscopic(1, y, z).ux - exact(y + 0.5 - b, z + 0.5 - b)) / umax);
  std::printf("Square duct TRT tau=0.8 H=24: max error %.3e of u_max\n", err);
  EXPECT_LT(err, 0.01);
}

TEST(LbmLattice, ZouHeFluxEqualsInletFluxThroughEveryPlane) {
  // Channel with no-slip x/z walls, Zou-He velocity inlet (y_min) and pressure outlet (y_max),
  // and a fixed sphere (PSM, r = 3) in the middle. In steady state the mass crossing every plane
  // equals the inlet flux rho0 U A (conservation of mass; Zou-He imposes rho0 U at the inlet).
  // Exact (1e-6) with Owen's SC3 term; Noble-Torczynski's original term keeps a slow mass drift
  // into fully covered nodes (its non-equilibrium is reflected there, never relaxed): measured
  // 6e-4 of the inlet flux here, tolerance 2e-3.
  struct Case { Collision col; SolidTerm term; double tol; const char* name; };
  for (Case c : {Case{Collision::BGK, SolidTerm::OwenSC3, 1e-6, "BGK/SC3"}, Case{Collision::TRT, SolidTerm::OwenSC3, 1e-6, "TRT/SC3"},
                 Case{Collision::BGK, SolidTerm::NobleTorczynski, 2e-3, "BGK/NT"}}) {
    LatticeSpec s;
    s.nx = 12; s.ny = 24; s.nz = 12;
    s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::NoSlip, Bc::NoSlip};
    s.collision = c.col;
    s.tau = 0.8;
    const double U = 0.02;
    Lattice<double> lat(s);
    lat.fill_equilibrium(0, {});  // at rest: an SC3 interior keeps whatever it starts with
    lat.set_inlet_velocity({0, U, 0});
    std::vector<ParticleState> parts{{{6, 12, 6}, {}, {}, 3.0}};
    SolidMapper mapper;
    SolidNodes nodes;
    mapper.map(s, parts, {}, nodes);
    PsmOptions po;
    po.term = c.term;
    std::vector<Vec3> F, Tq;
    for (int k = 0; k < 6000; ++k) {
      lat.stream_collide();
      psm_collide(lat, nodes, parts, po, F, Tq);
      lat.finish_step();
    }
    const double in = U * s.nx * s.nz;
    double lo = 1e9, hi = -1e9, mom_err = 0;
    for (int y = 0; y < s.ny - 1; ++y) {
      double f = lat.plane_flux_y(y);
      lo = std::min(lo, f);
      hi = std::max(hi, f);
      if (std::abs(y - 12) < 6) continue;  // node momentum is a flux only where no node is solid
      double m = 0;
      for (int z = 0; z < s.nz; ++z)
        for (int x = 0; x < s.nx; ++x) m += lat.macroscopic(x, y, z).uy;
      mom_err = std::max(mom_err, std::abs(m - in) / in);
    }
    const double worst = std::max(std::abs(lo - in), std::abs(hi - in)) / in;
    std::printf("Zou-He %s: plane flux in [%.7f, %.7f], inlet %.7f: worst plane %.2e of the inlet flux; "
                "node-momentum plane sums (fluid planes) within %.2e\n", c.name, lo, hi, in, worst, mom_err);
    EXPECT_LT(worst, c.tol) << c.name;
    EXPECT_LT(mom_err, 0.01) << c.name;
  }
}
