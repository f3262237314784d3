// Plane-Poiseuille / sphere-array rig for the PSM wall-position checks (tests/lbm/test_psm_wall_*.cpp).
// Where does a partially saturated (Noble & Torczynski 1998) wall sit hydrodynamically?
//
// Plane Poiseuille flow, body force g along x, periodic in x, y and z (nx = nz = 3). A solid slab of
// `ns` fully covered nodes (eps_s = 1) at y = 0 .. ns-1, one layer of fractional coverage eps_s = f
// on each side of it (y = ns and y = ny-1, the covered part facing the slab), fluid nodes between.
// Node j spans [j, j+1], so the geometric walls lie at y = ns + f and y = ny - f; channel width
// W_geo = ny - ns - 2 f, centre y_c = (ns + ny) / 2. The solid map is written directly (a slab is
// one "particle" at rest, pid 0, that owns every solid node) and driven through psm_collide exactly
// as the coupled step drives it (stream_collide -> psm_collide -> finish_step).
//
// Steady state in the fluid: u(y) = g/(2 nu) [W^2/4 - (y - y_c)^2], nu = (tau - 1/2)/3. The LBM bulk
// solves this parabola exactly, so the velocity of the eps = 0 nodes is fitted by least squares with
// u = A - a (y - y_c)^2; the effective width is W_fit = 2 sqrt(A/a) (where the fitted profile is 0)
// and the wall offset delta = (W_fit - W_geo)/2 > 0 means the hydrodynamic wall lies INSIDE the solid
// (channel wider, a particle hydrodynamically smaller). a / (g/(2 nu)) checks the fit.
// Reference for the method: halfway bounce-back walls (Bc::NoSlip) give u = g/(2 nu)[y(H - y) + c],
// c = (16 Lambda - 3)/12, Lambda = (tau - 1/2)^2 (BGK) or the TRT magic number (Ginzburg & d'Humieres
// 2003; 3/16 puts the wall exactly halfway): W_fit^2 - H^2 = 4 c.
//
// Also here: a 45-degree inclined channel, a sub-cell gap between two particles, and one sphere in a
// simple-cubic array (hydrodynamic radius from the Sangani-Acrivos drag). The scans behind
// docs/models/psm-wall-position.md are the DISABLED_ tests of test_psm_wall_scans.cpp:
//   test_lbm_wall --gtest_also_run_disabled_tests --gtest_filter='LbmPsmWall.DISABLED_ScanTable'
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "common/correlations.h"
#include "lbm/lattice.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

namespace psm_wall {
using namespace bedlab::lbm;
using bedlab::sangani_acrivos_K;
using bedlab::Vec3;

struct WallCase {
  SolidTerm term = SolidTerm::NobleTorczynski;
  Weighting weighting = Weighting::NobleTorczynski;
  Collision collision = Collision::BGK;
  double tau = 0.8;
  double f = 0;     // coverage of the fractional layer
  int H = 20;       // fluid nodes (eps = 0) between the two fractional layers
  int ns = 3;       // fully covered layers
  bool bounce_back = false;  // reference: halfway bounce-back walls at y = 0 and y = H, no PSM
};

struct WallResult {
  double W_geo = 0, W_fit = 0, delta = 0;  // widths and offset, cells
  double curv_ratio = 0;                   // fitted a / (g / (2 nu))
  double resid = 0;                        // max |u - fit| / u_max over the fitted nodes
  double delta_flux = 0;                   // offset from the flux: W_Q = (12 nu Q / g)^(1/3)
  double u_partial = 0;                    // u at the fractional layer / u_max
  double force_balance = 0;                // |F_slab + g sum B - g ncells| / (g ncells)
  long steps = 0;
};

inline WallResult run_wall(const WallCase& wc) {
  const int ny = wc.bounce_back ? wc.H : wc.ns + 2 + wc.H;  // ns solid + 2 fractional + H fluid
  LatticeSpec s;
  s.nx = 3;
  s.ny = ny;
  s.nz = 3;
  if (wc.bounce_back) s.bc = {Bc::Periodic, Bc::Periodic, Bc::NoSlip, Bc::NoSlip, Bc::Periodic, Bc::Periodic};
  s.collision = wc.collision;
  s.tau = wc.tau;
  const double nu = (wc.tau - 0.5) / 3;
  const double y0 = wc.bounce_back ? 0 : wc.ns + wc.f, y1 = wc.bounce_back ? ny : ny - wc.f;
  const double Wg = y1 - y0, yc = 0.5 * (y0 + y1), umax = 0.01, g = 8 * nu * umax / (Wg * Wg);
  s.body_force = {g, 0, 0};
  Lattice<double> lat(s);
  // Start from the geometric parabola (equilibrium populations), zero in the solid.
  std::vector<double> pop(std::size_t(Q) * lat.cells(), 0.0);
  for (int z = 0; z < s.nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < s.nx; ++x) {
        const double yy = y + 0.5, u = (yy > y0 && yy < y1) ? g / (2 * nu) * (yy - y0) * (y1 - yy) : 0;
        for (int i = 0; i < Q; ++i) pop[std::size_t(i) * lat.cells() + lat.cell(x, y, z)] = equilibrium<double>(i, 0, u, 0, 0);
      }
  lat.import_state(pop, 0);
  // Solid map: every node of the slab and of both fractional layers, in cell order.
  SolidNodes nodes;
  std::vector<ParticleState> parts{{{1.5, 0.5 * wc.ns, 1.5}, {}, {}, 1.0}};
  if (!wc.bounce_back)
    for (int z = 0; z < s.nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < s.nx; ++x) {
          const double e = y < wc.ns ? 1.0 : ((y == wc.ns || y == ny - 1) ? wc.f : 0.0);
          if (e <= 0) continue;
          SolidNode n;
          n.cell = lat.cell(x, y, z);
          n.count = 1;
          n.eps[0] = float(e);
          nodes.nodes.push_back(n);
        }
  PsmOptions po;
  po.term = wc.term;
  po.weighting = wc.weighting;
  std::vector<Vec3> F, Tq;
  auto step = [&]() {
    lat.stream_collide();
    if (!wc.bounce_back) psm_collide(lat, nodes, parts, po, F, Tq);
    lat.finish_step();
  };
  // Run in quarters of the slowest decay time until the profile changes by < 1e-9 u_max per quarter.
  const double T = Wg * Wg / (std::numbers::pi * std::numbers::pi * nu);
  const long chunk = std::max(200L, long(0.25 * T));
  std::vector<double> prev(ny, 1e9), u(ny, 0);
  WallResult r;
  for (int c = 0; c < 400; ++c) {
    for (long k = 0; k < chunk; ++k) step();
    r.steps += chunk;
    double ch = 0;
    for (int y = 0; y < ny; ++y) {
      u[y] = lat.macroscopic(1, y, 1).ux;
      ch = std::max(ch, std::abs(u[y] - prev[y]));
    }
    prev = u;
    if (!std::isfinite(ch)) break;  // diverged
    if (ch < 1e-9 * umax && c >= 3) break;
  }
  // Fit u = A - a (y - yc)^2 over the eps = 0 nodes (linear least squares in A, a).
  const int ylo = wc.bounce_back ? 0 : wc.ns + 1, yhi = wc.bounce_back ? ny - 1 : ny - 2;
  double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0;
  for (int y = ylo; y <= yhi; ++y) {
    const double X = -(y + 0.5 - yc) * (y + 0.5 - yc);
    s0 += 1; s1 += X; s2 += X * X; t0 += u[y]; t1 += X * u[y];
  }
  const double a = (s0 * t1 - s1 * t0) / (s0 * s2 - s1 * s1), A = (t0 - a * s1) / s0;
  for (int y = ylo; y <= yhi; ++y) {
    const double X = -(y + 0.5 - yc) * (y + 0.5 - yc);
    r.resid = std::max(r.resid, std::abs(u[y] - A - a * X) / umax);
  }
  r.W_geo = Wg;
  r.W_fit = 2 * std::sqrt(A / a);
  r.delta = 0.5 * (r.W_fit - Wg);
  r.curv_ratio = a / (g / (2 * nu));
  double Qf = 0;
  for (int y = 0; y < ny; ++y) Qf += u[y];
  r.delta_flux = 0.5 * (std::cbrt(12 * nu * Qf / g) - Wg);
  r.u_partial = wc.bounce_back ? 0 : u[wc.ns] / umax;
  if (!wc.bounce_back) {
    const double nc = double(lat.cells());
    r.force_balance = std::abs(F[0].x + g * weight_sum(nodes, 0, wc.tau, wc.weighting) - g * nc) / (g * nc);
  }
  return r;
}

// General 2-D geometry (x, y periodic, nz = 3): up to two covering particles per node, body force g
// along the unit tangent t (in the x-y plane); runs from u = u0(x, y) t to steady state.
struct Cover {
  int n = 0;
  int pid[2] = {0, 1};
  double eps[2] = {0, 0};
};
struct Field {
  int nx = 0, ny = 0;
  std::vector<double> ut, un;  // velocity along t and along the in-plane normal, node (x, y) at z = 1
  long steps = 0;
};
template <class CoverFn, class InitFn>
Field run_geometry(int nx, int ny, CoverFn cover, InitFn u0, double tx, double ty, double g, double tau, Collision col,
                   const PsmOptions& po, double T) {
  LatticeSpec s;
  s.nx = nx; s.ny = ny; s.nz = 3;
  s.collision = col;
  s.tau = tau;
  s.body_force = {g * tx, g * ty, 0};
  Lattice<double> lat(s);
  std::vector<double> pop(std::size_t(Q) * lat.cells(), 0.0);
  SolidNodes nodes;
  double umax = 0;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const double u = u0(x, y);
        umax = std::max(umax, std::abs(u));
        for (int i = 0; i < Q; ++i) pop[std::size_t(i) * lat.cells() + lat.cell(x, y, z)] = equilibrium<double>(i, 0, u * tx, u * ty, 0);
        const Cover c = cover(x, y);
        SolidNode n;
        n.cell = lat.cell(x, y, z);
        for (int k = 0; k < c.n; ++k)
          if (c.eps[k] > 0) {
            n.pid[n.count] = c.pid[k];
            n.eps[n.count++] = float(c.eps[k]);
          }
        if (n.count) nodes.nodes.push_back(n);
      }
  lat.import_state(pop, 0);
  std::vector<ParticleState> parts(2, ParticleState{{1.5, 1.5, 1.5}, {}, {}, 1.0});
  std::vector<Vec3> F, Tq;
  const long chunk = std::max(200L, long(0.25 * T));
  Field f;
  f.nx = nx; f.ny = ny;
  f.ut.assign(std::size_t(nx) * ny, 1e9);
  f.un.assign(std::size_t(nx) * ny, 0);
  for (int c = 0; c < 400; ++c) {
    for (long k = 0; k < chunk; ++k) {
      lat.stream_collide();
      psm_collide(lat, nodes, parts, po, F, Tq);
      lat.finish_step();
    }
    f.steps += chunk;
    double ch = 0;
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const Moments<double> m = lat.macroscopic(x, y, 1);
        const double ut = m.ux * tx + m.uy * ty;
        double& old = f.ut[std::size_t(y) * nx + x];
        ch = std::max(ch, std::abs(ut - old));
        old = ut;
        f.un[std::size_t(y) * nx + x] = -m.ux * ty + m.uy * tx;
      }
    if (!std::isfinite(ch)) break;
    if (ch < 1e-9 * umax && c >= 3) break;
  }
  return f;
}

// Fraction of the unit square centred at v0 = x - y (node centre) with va < x - y < vb: v is
// triangular on [v0 - 1, v0 + 1], CDF P(v - v0 < t) = (1 + t)^2 / 2 (t < 0), 1 - (1 - t)^2 / 2.
inline double tri_cdf(double t) {
  if (t <= -1) return 0;
  if (t >= 1) return 1;
  return t < 0 ? 0.5 * (1 + t) * (1 + t) : 1 - 0.5 * (1 - t) * (1 - t);
}

struct InclinedResult {
  double W_geo, W_fit, delta, resid, max_un;
};

// Channel inclined at 45 degrees: solid band va < x - y < vb (period L in x - y), normal
// n = (1, -1, 0)/sqrt2, flow along t = (1, 1, 0)/sqrt2, s = (x - y)/sqrt2 across the channel.
// linear_ramp: the closed-form map's planar rule instead (eps linear in the distance to the plane over
// the projected cube width w = |n_x| + |n_y| = sqrt2, solid_map.h), to isolate the map's effect.
inline InclinedResult run_inclined(int L, double W, double va, double tau, Collision col, const PsmOptions& po,
                            bool linear_ramp = false) {
  const double r2 = std::sqrt(2.0), vb = va + L - W * r2, nu = (tau - 0.5) / 3, umax = 0.01,
               g = 8 * nu * umax / (W * W);
  auto frac = [&](double v0) {
    if (linear_ramp) {
      double v = v0;  // distance (cells along n) into the band [va, vb], periodic in v with period L
      while (v < va - 0.5 * (L - (vb - va))) v += L;
      while (v > vb + 0.5 * (L - (vb - va))) v -= L;
      const double din = std::min(v - va, vb - v) / r2;
      return std::clamp(din / r2 + 0.5, 0.0, 1.0);
    }
    double e = 0;
    for (int k = -2; k <= 2; ++k) e += tri_cdf(vb + k * L - v0) - tri_cdf(va + k * L - v0);
    return e;
  };
  // Fluid-band coordinate of a node: v in (vb, va + L), s = (v - vb)/sqrt2 in (0, W).
  auto sfluid = [&](int x, int y) {
    double v = x - y;
    while (v < vb) v += L;
    while (v >= vb + L) v -= L;
    return (v - vb) / r2;
  };
  auto cover = [&](int x, int y) {
    Cover c;
    c.n = 1;
    c.eps[0] = std::min(1.0, std::max(0.0, frac(x - y)));
    return c;
  };
  auto u0 = [&](int x, int y) {
    const double sv = sfluid(x, y);
    return sv < W ? g / (2 * nu) * sv * (W - sv) : 0.0;
  };
  Field f = run_geometry(L, L, cover, u0, 1 / r2, 1 / r2, g, tau, col, po, W * W / (std::numbers::pi * std::numbers::pi * nu));
  double s0 = 0, s1 = 0, s2 = 0, t0 = 0, t1 = 0, mun = 0;
  for (int y = 0; y < L; ++y)
    for (int x = 0; x < L; ++x) {
      if (frac(x - y) > 0) continue;
      const double X = -(sfluid(x, y) - 0.5 * W) * (sfluid(x, y) - 0.5 * W), u = f.ut[std::size_t(y) * L + x];
      s0 += 1; s1 += X; s2 += X * X; t0 += u; t1 += X * u;
      mun = std::max(mun, std::abs(f.un[std::size_t(y) * L + x]) / umax);
    }
  const double a = (s0 * t1 - s1 * t0) / (s0 * s2 - s1 * s1), A = (t0 - a * s1) / s0;
  double res = 0;
  for (int y = 0; y < L; ++y)
    for (int x = 0; x < L; ++x) {
      if (frac(x - y) > 0) continue;
      const double X = -(sfluid(x, y) - 0.5 * W) * (sfluid(x, y) - 0.5 * W);
      res = std::max(res, std::abs(f.ut[std::size_t(y) * L + x] - A - a * X) / umax);
    }
  const double Wf = 2 * std::sqrt(A / a);
  return {W, Wf, 0.5 * (Wf - W), res, mun};
}

// Narrow gap of width G (cells) between two slabs owned by two particles (or by one, `one_owner`):
// particle 0 covers 0 < y < y_a, particle 1 covers y_a + G < y < ny (they touch across the periodic
// seam). Returns the gap flux Q = sum_y u over g G^3 / (12 nu) (plane Poiseuille through the gap).
inline double gap_flux_ratio(double G, double ya, int ny, double tau, Collision col, const PsmOptions& po, bool one_owner) {
  const double nu = (tau - 0.5) / 3, umax = 0.01, g = 8 * nu * umax / (G * G);
  auto overlap = [](double a0, double a1, double b0, double b1) { return std::max(0.0, std::min(a1, b1) - std::max(a0, b0)); };
  auto cover = [&](int, int y) {
    Cover c;
    const double e0 = overlap(y, y + 1, 0, ya), e1 = overlap(y, y + 1, ya + G, ny);
    if (one_owner) {
      c.n = 1;
      c.eps[0] = std::min(1.0, e0 + e1);
    } else {
      c.n = 2;
      c.eps[0] = e0;
      c.eps[1] = e1;
    }
    return c;
  };
  auto u0 = [&](int, int y) {
    const double yy = y + 0.5;
    return (yy > ya && yy < ya + G) ? g / (2 * nu) * (yy - ya) * (ya + G - yy) : 0.0;
  };
  const double Wt = std::max(G, 4.0);
  Field f = run_geometry(3, ny, cover, u0, 1, 0, g, tau, col, po, Wt * Wt / (std::numbers::pi * std::numbers::pi * nu));
  // Flux through the nodes that hold fluid (eps_0 + eps_1 < 1): a fully covered node's u = j + g/2 is
  // the body force's half-step shift, not a flow (the Guo source is off there, keep = 1 - B = 0).
  double Qf = 0;
  for (int y = 0; y < ny; ++y) {
    const Cover c = cover(0, y);
    if (c.eps[0] + (c.n > 1 ? c.eps[1] : 0) < 1 - 1e-12) Qf += f.ut[std::size_t(y) * 3 + 1];
  }
  return Qf / (g * G * G * G / (12 * nu));
}

// Simple-cubic array (one sphere of diameter N cells in a periodic cube of L = 2N, phi = pi/48 =
// 0.0654), body force g along x. K = F / (6 pi mu a U) with F = g L^3 (steady momentum balance) and U
// the mean velocity over all nodes. Sangani & Acrivos (1982) series for the simple-cubic array,
// chi = phi^(1/3): 1/K = 1 - 1.7601 chi + phi - 1.5593 phi^2 + 3.9799 chi^8 - 3.0734 chi^10 (matches
// Zick & Homsy's 2.810 at phi = 0.064). The hydrodynamic radius a_h solves
// K_LBM = (a_h / a) K_SA(phi (a_h / a)^3), i.e. the drag of a sphere of radius a_h in the same array.
struct SphereResult {
  double K, K_ref, delta;  // delta = a - a_h (cells), > 0: hydrodynamically smaller
};
inline SphereResult sphere_array(double N, double tau, Collision col, const PsmOptions& po, const SolidMapOptions& mo,
                          int L = 0) {
  if (L == 0) L = int(std::lround(2 * N));
  const double a = 0.5 * N, phi = 4.0 / 3 * std::numbers::pi * a * a * a / (double(L) * L * L), nu = (tau - 0.5) / 3;
  const double Kref = sangani_acrivos_K(phi), U0 = 2e-3, g = 6 * std::numbers::pi * nu * a * Kref * U0 / (double(L) * L * L);
  LatticeSpec s;
  s.nx = s.ny = s.nz = L;
  s.collision = col;
  s.tau = tau;
  s.body_force = {g, 0, 0};
  Lattice<double> lat(s);
  lat.fill_equilibrium(0, {U0, 0, 0});
  std::vector<ParticleState> parts{{{0.5 * L + 0.1, 0.5 * L - 0.2, 0.5 * L + 0.3}, {}, {}, a}};
  SolidMapper mapper;
  SolidNodes nodes;
  mapper.map(s, parts, mo, nodes);
  std::vector<Vec3> F, Tq;
  const long chunk = std::max(100L, long(0.25 * L * L / (4 * std::numbers::pi * std::numbers::pi * nu)));
  double Uold = 1e9, U = 0;
  for (int c = 0; c < 400; ++c) {
    for (long k = 0; k < chunk; ++k) {
      lat.stream_collide();
      psm_collide(lat, nodes, parts, po, F, Tq);
      lat.finish_step();
    }
    U = 0;
    for (int z = 0; z < L; ++z)
      for (int y = 0; y < L; ++y)
        for (int x = 0; x < L; ++x) U += lat.macroscopic(x, y, z).ux;
    U /= double(L) * L * L;
    if (std::abs(U - Uold) < 1e-7 * U && c >= 3) break;
    Uold = U;
  }
  const double K = g * L * L * L / (6 * std::numbers::pi * nu * a * U);
  double lo = -0.5 * a, hi = 0.9 * a;  // (a_h/a) K_SA(phi (a_h/a)^3) falls monotonically with delta
  for (int it = 0; it < 60; ++it) {
    const double m = 0.5 * (lo + hi), r = (a - m) / a;
    (r * sangani_acrivos_K(phi * r * r * r) > K ? lo : hi) = m;
  }
  return {K, Kref, 0.5 * (lo + hi)};
}

inline const char* term_name(SolidTerm t) {
  switch (t) {
    case SolidTerm::NobleTorczynski: return "NT";
    case SolidTerm::OwenSC2: return "SC2";
    default: return "SC3";
  }
}
}  // namespace psm_wall
