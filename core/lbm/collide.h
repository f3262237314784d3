// Per-node collision kernels, inlined into the stream-collide loops.
//
// Populations are stored as deviations g_i = f_i - w_i rho0 (rho0 = 1 in lattice units); this
// keeps float round-off small and changes nothing else, since every operator below is affine
// with the same offset on both sides (w_i = w_-i).
//
// Equilibrium: He & Luo (1997) incompressible model, exactly as in the seed paper:
//   f_i^eq = w_i { rho + rho0 [3 e.u + 9/2 (e.u)^2 - 3/2 u^2] }   -> with rho = rho0 + drho,
//   g_i^eq = w_i { drho + 3 e.u + 9/2 (e.u)^2 - 3/2 u^2 }          (rho0 = 1)
// Moments: drho = sum g_i, rho0 u = sum g_i e_i + F/2 (Guo, Zheng & Shi 2002 forcing).
// BGK:  g_i* = g_i - (g_i - g_i^eq)/tau + (1 - 1/(2 tau)) S_i
// TRT (Ginzburg 2008): symmetric/antisymmetric parts relaxed with omega+ = 1/tau and
//   omega- from the magic parameter Lambda = (1/omega+ - 1/2)(1/omega- - 1/2) (3/16 default).
// Guo source: S_i = w_i [3 (e_i - u) + 9 (e_i.u) e_i] . F ; S+ = w_i [9 (e.u)(e.F) - 3 u.F],
//   S- = 3 w_i e.F, each scaled by (1 - omega+-/2).
#pragma once
#include <type_traits>

#include "lbm/d3q19.h"

namespace bedlab::lbm {

enum class Collision { BGK, TRT };

template <class T>
struct Moments {
  T drho, ux, uy, uz;
};

// drho and the velocity u (including the Guo half-force shift) of gathered populations g.
template <class T>
inline __attribute__((always_inline)) Moments<T> moments(const T* g, T fx, T fy, T fz) {
  T rho = 0, jx = 0, jy = 0, jz = 0;
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    rho += g[i];
    if (EX[i]) jx += EX[i] > 0 ? g[i] : -g[i];
    if (EY[i]) jy += EY[i] > 0 ? g[i] : -g[i];
    if (EZ[i]) jz += EZ[i] > 0 ? g[i] : -g[i];
  }
  return {rho, jx + T(0.5) * fx, jy + T(0.5) * fy, jz + T(0.5) * fz};
}

// Equilibrium deviation g_i^eq(drho, u) for one direction.
template <class T>
inline __attribute__((always_inline)) T equilibrium(int i, T drho, T ux, T uy, T uz) {
  T eu = T(EX[i]) * ux + T(EY[i]) * uy + T(EZ[i]) * uz;
  T usq = ux * ux + uy * uy + uz * uz;
  return T(W[i]) * (drho + T(3) * eu + T(4.5) * eu * eu - T(1.5) * usq);
}

struct RelaxRates {
  double omega_plus = 1;   // 1/tau
  double omega_minus = 1;  // TRT only
};

// Terms added to the post-collision populations inside TRT's loop over opposite pairs, from the
// pre-collision g and the equilibrium parts (the partially saturated solid term, psm.cpp): none.
struct NoExtra {
  template <class T>
  void rest(const Moments<T>&, T, T, T&) const {}
  template <class T>
  void pair(int, const Moments<T>&, T, T, T, T, T, T&, T&) const {}
};

// In-place collision of g. `keep` in [0, 1] scales the relaxation and the source (1 - sum B in
// a partially saturated node; 1 in a fluid node). TRT only: `extra` adds its terms per direction
// (rest(m, g_0, g^eq_0, g_0*) and pair(i, m, g_i, g_-i, e_i.u, even, odd, g_i*, g_-i*) with
// g^eq_{+-i} = even +- odd). Returns the moments used.
template <class T, Collision C, bool Force, class X = NoExtra>
inline __attribute__((always_inline)) Moments<T> relax(T* g, T wp, T wm, T fx, T fy, T fz, T keep = T(1),
                                                       const X& extra = X{}) {
  Moments<T> m = moments<T>(g, Force ? fx : T(0), Force ? fy : T(0), Force ? fz : T(0));
  const T usq = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
  const T uf = Force ? (m.ux * fx + m.uy * fy + m.uz * fz) : T(0);
  if constexpr (C == Collision::BGK) {
    static_assert(std::is_same_v<X, NoExtra>, "relax: per-pair terms are TRT's only");
    const T a = keep * wp, s = keep * (T(1) - T(0.5) * wp);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) {
      T eu = T(EX[i]) * m.ux + T(EY[i]) * m.uy + T(EZ[i]) * m.uz;
      T geq = T(W[i]) * (m.drho + T(3) * eu + T(4.5) * eu * eu - T(1.5) * usq);
      g[i] -= a * (g[i] - geq);
      if constexpr (Force) {
        T ef = T(EX[i]) * fx + T(EY[i]) * fy + T(EZ[i]) * fz;
        g[i] += s * T(W[i]) * (T(3) * (ef - uf) + T(9) * eu * ef);
      }
    }
  } else {
    const T ap = keep * wp, am = keep * wm;
    const T sp = keep * (T(1) - T(0.5) * wp), sm = keep * (T(1) - T(0.5) * wm);
    {
      T geq = T(W[0]) * (m.drho - T(1.5) * usq);
      const T g0 = g[0];
      g[0] -= ap * (g[0] - geq);
      if constexpr (Force) g[0] += sp * T(W[0]) * (T(-3) * uf);
      extra.rest(m, g0, geq, g[0]);
    }
#pragma GCC unroll 9
    for (int i = 1; i < Q; i += 2) {
      const int j = i + 1;
      T eu = T(EX[i]) * m.ux + T(EY[i]) * m.uy + T(EZ[i]) * m.uz;
      T eqp = T(W[i]) * (m.drho + T(4.5) * eu * eu - T(1.5) * usq);
      T eqm = T(W[i]) * T(3) * eu;
      T gp = T(0.5) * (g[i] + g[j]), gm = T(0.5) * (g[i] - g[j]);
      T dp = ap * (gp - eqp), dm = am * (gm - eqm);
      T gi = g[i] - dp - dm, gj = g[j] - dp + dm;
      if constexpr (Force) {
        T ef = T(EX[i]) * fx + T(EY[i]) * fy + T(EZ[i]) * fz;
        T srcp = sp * T(W[i]) * (T(9) * eu * ef - T(3) * uf), srcm = sm * T(W[i]) * T(3) * ef;
        gi += srcp + srcm;
        gj += srcp - srcm;
      }
      extra.pair(i, m, g[i], g[j], eu, eqp, eqm, gi, gj);
      g[i] = gi;
      g[j] = gj;
    }
  }
  return m;
}

}  // namespace bedlab::lbm
