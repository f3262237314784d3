// Velocity Verlet's per-particle passes on the contacts' sorted copies (ContactEffect's
// resident state), over flat arrays of 3 n doubles (component c of slot k at 3 k + c) so that
// they vectorise: components [j0, j1). The per-component constants (inverse mass and inertia
// times dt / 2) are expanded to 3 n at each list build. The operations are the
// per-slot passes' own, in their order, so the bits agree with them.
#pragma once

namespace bedlab::dem::resident {

// First half kick, v += (im dt/2) f, then the drift, x += step v (step: dt, 0 when frozen: im 0).
inline void kick_drift(double* __restrict x, double* __restrict v, const double* __restrict f,
                       const double* __restrict imh, double dt, int j0, int j1) {
  for (int j = j0; j < j1; ++j) {
    const double vj = v[j] + imh[j] * f[j];
    v[j] = vj;
    x[j] += (imh[j] > 0 ? dt : 0.0) * vj;
  }
}

// Half kick of the velocity, v += (im dt/2) f; returns the sum of x and the new v.
inline double kick(const double* __restrict x, double* __restrict v, const double* __restrict f,
                   const double* __restrict imh, int j0, int j1) {
  double s = 0;  // (finiteness only: the order of the sum does not matter)
#pragma omp simd reduction(+ : s)
  for (int j = j0; j < j1; ++j) {
    const double vj = v[j] + imh[j] * f[j];
    v[j] = vj;
    s += x[j] + vj;
  }
  return s;
}

// Half kick of the angular velocity, w += (ii dt/2) t; returns the sum of the new w.
inline double spin(double* __restrict w, const double* __restrict t, const double* __restrict iih, int j0, int j1) {
  double s = 0;
#pragma omp simd reduction(+ : s)
  for (int j = j0; j < j1; ++j) {
    const double wj = w[j] + iih[j] * t[j];
    w[j] = wj;
    s += wj;
  }
  return s;
}

// Gravity and the second half kick in one pass: f += g (g: nullptr, or m g per component), then
// v += (im dt/2) f; returns the sum of x and the new v.
inline double force_kick(const double* __restrict x, double* __restrict v, double* __restrict f,
                         const double* __restrict g, const double* __restrict imh, int j0, int j1) {
  double s = 0;
  if (g) {
#pragma omp simd reduction(+ : s)
    for (int j = j0; j < j1; ++j) {
      const double fj = f[j] + g[j];
      f[j] = fj;
      const double vj = v[j] + imh[j] * fj;
      v[j] = vj;
      s += x[j] + vj;
    }
    return s;
  }
  return kick(x, v, f, imh, j0, j1);
}

inline void copy(double* __restrict a, const double* __restrict b, int j0, int j1) {
  for (int j = j0; j < j1; ++j) a[j] = b[j];
}

inline void add(double* __restrict a, const double* __restrict b, int j0, int j1) {
  for (int j = j0; j < j1; ++j) a[j] += b[j];
}

}  // namespace bedlab::dem::resident
