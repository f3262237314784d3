// Velocity Verlet's per-particle passes on the contacts' sorted copies (ContactEffect's
// resident state), over flat arrays of 3 n doubles (component c of slot k at 3 k + c) so that
// they vectorise: components [j0, j1). The per-component constants (inverse mass and inertia
// times dt / 2) are expanded to 3 n at each list build. The operations are the
// per-slot passes' own, in their order, so the bits agree with them.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/vec3.h"

namespace bedlab::dem::resident {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as flat doubles");
inline double* flat(std::vector<Vec3>& v) { return reinterpret_cast<double*>(v.data()); }

// The box of the displacements seen (the rebuild test's shift): least (l) and greatest (h) per axis.
inline void widen(double& lx, double& ly, double& lz, double& hx, double& hy, double& hz, const Vec3& d) {
  lx = std::min(lx, d.x);
  ly = std::min(ly, d.y);
  lz = std::min(lz, d.z);
  hx = std::max(hx, d.x);
  hy = std::max(hy, d.y);
  hz = std::max(hz, d.z);
}

// First half kick, v += (im dt/2) f, then the drift, x += step v (step: dt, 0 when frozen: im 0).
inline void kick_drift(double* __restrict x, double* __restrict v, const double* __restrict f,
                       const double* __restrict imh, double dt, int j0, int j1) {
  for (int j = j0; j < j1; ++j) {
    const double vj = std::fma(imh[j], f[j], v[j]);
    v[j] = vj;
    x[j] = std::fma(dt * static_cast<double>(imh[j] > 0), vj, x[j]);
  }
}

// Half kick of the velocity, v += (im dt/2) f; returns the sum of x and the new v.
inline double kick(const double* __restrict x, double* __restrict v, const double* __restrict f,
                   const double* __restrict imh, int j0, int j1) {
  double s = 0;  // (finiteness only: the order of the sum does not matter)
#pragma omp simd reduction(+ : s)
  for (int j = j0; j < j1; ++j) {
    const double vj = std::fma(imh[j], f[j], v[j]);
    v[j] = vj;
    s += x[j] + vj;
  }
  return s;
}

// Half kick of the angular velocity, w += (ii dt/2) t, `times` times (2: one step's second half
// kick and the next step's first); returns the sum of w after the first.
template <int times>
inline double spin_times(double* __restrict w, const double* __restrict t, const double* __restrict iih, int j0, int j1) {
  double s = 0;
#pragma omp simd reduction(+ : s)
  for (int j = j0; j < j1; ++j) {
    double wj = std::fma(iih[j], t[j], w[j]);
    s += wj;
    if constexpr (times == 2) wj = std::fma(iih[j], t[j], wj);
    w[j] = wj;
  }
  return s;
}
inline double spin(double* w, const double* t, const double* iih, int j0, int j1) { return spin_times<1>(w, t, iih, j0, j1); }

// Gravity, held forces and the second half kick in one pass: f += g, then f += e (g, e: absent,
// or per component: m g, held forces in slot order), then v += (im dt/2) f; with `drift_next`
// also the next step's first half kick and drift (kick_drift's operations, in their order: the
// same bits). Returns the sum of x and v after the second half kick. One loop per combination,
// with no branch in it, so that each vectorises; the drift's step is dt times (im > 0), which is
// dt or 0 as in kick_drift.
template <bool drift_next, bool with_g, bool with_e>
inline double force_kick_loop(double* __restrict x, double* __restrict v, double* __restrict f,
                              const double* __restrict g, const double* __restrict e, const double* __restrict imh,
                              double dt, int j0, int j1) {
  double s = 0;
#pragma omp simd reduction(+ : s)
  for (int j = j0; j < j1; ++j) {
    double fj = f[j];
    if constexpr (with_g) fj = fj + g[j];
    if constexpr (with_e) fj = fj + e[j];
    f[j] = fj;
    const double vj = std::fma(imh[j], fj, v[j]);
    s += x[j] + vj;
    if constexpr (drift_next) {
      const double vk = std::fma(imh[j], fj, vj);
      v[j] = vk;
      x[j] = std::fma(dt * static_cast<double>(imh[j] > 0), vk, x[j]);
    } else {
      v[j] = vj;
    }
  }
  return s;
}

template <bool drift_next>
inline double force_kick_then(double* x, double* v, double* f, const double* g, const double* e, const double* imh,
                              double dt, int j0, int j1) {
  if (g && e) return force_kick_loop<drift_next, true, true>(x, v, f, g, e, imh, dt, j0, j1);
  if (g) return force_kick_loop<drift_next, true, false>(x, v, f, g, e, imh, dt, j0, j1);
  if (e) return force_kick_loop<drift_next, false, true>(x, v, f, g, e, imh, dt, j0, j1);
  if constexpr (!drift_next) return kick(x, v, f, imh, j0, j1);
  return force_kick_loop<drift_next, false, false>(x, v, f, g, e, imh, dt, j0, j1);
}
inline double force_kick(double* x, double* v, double* f, const double* g, const double* e, const double* imh, int j0,
                         int j1) {
  return force_kick_then<false>(x, v, f, g, e, imh, 0.0, j0, j1);
}
inline double kick_kick_drift(double* x, double* v, double* f, const double* g, const double* e, const double* imh,
                              double dt, int j0, int j1) {
  return force_kick_then<true>(x, v, f, g, e, imh, dt, j0, j1);
}

// spin twice: one step's second half kick of the angular velocity and the next step's first.
inline double spin_spin(double* w, const double* t, const double* iih, int j0, int j1) {
  return spin_times<2>(w, t, iih, j0, j1);
}

inline void copy(double* __restrict a, const double* __restrict b, int j0, int j1) {
  for (int j = j0; j < j1; ++j) a[j] = b[j];
}

inline void add(double* __restrict a, const double* __restrict b, int j0, int j1) {
  for (int j = j0; j < j1; ++j) a[j] += b[j];
}

}  // namespace bedlab::dem::resident
