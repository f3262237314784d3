// Per-slot kinematics and forces of the partially-saturated coupling (see psm.h), shared by the
// node-by-node path of psm.cpp and its chord path (one particle's run of nodes along a row,
// SolidNodes::chords, vectorised along the chord with the same operations, so the same numbers).
// Internal to psm.cpp.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>
#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

#include "common/vec3.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

namespace bedlab::lbm::psm_detail {

// Minimal image of a lattice displacement along periodic axes.
inline double wrap(double d, int n, bool periodic) {
  if (!periodic) return d;
  if (d > 0.5 * n) return d - n;
  if (d < -0.5 * n) return d + n;
  return d;
}

// Sum over the covering particles s of B_s Omega_i^s, collapsed to one pass per node: with
// S_i = sum_s B_s f_i^eq(rho, U_s) = w_i [B drho + 3 e_i.P + 9/2 e_i.M.e_i - 3/2 tr M]
// (B = sum B_s, P = sum B_s U_s, M = sum B_s U_s U_s^T; He-Luo equilibrium, rho0 = 1), every term is
//   NT:   B (g_-i - g_i - g^eq_-i(u)) + S_i
//   SC2:  S_i - B g_i + B (1 - omega) (g_i - g^eq_i(u))      SC3: B (g_-i - g_i) + S_i - S_-i
// and the momentum each particle takes, sum_i Omega_i^s e_i, needs only the node's moments
// (j = sum g_i e_i before the Guo shift, u after it; sum_i e_i g^eq_i(u) = u, sum_i e_i f^eq_i(U_s) = U_s):
//   NT: U_s + u - 2 j    SC2: U_s - j + (1 - omega)(j - u)    SC3: 2 U_s - 2 j
// Slot kinematics (particle pid covering a node with weight b): displacement r from its centre
// (minimal image) and its velocity U_s = V + w x r at the node.
struct SlotKin {
  Vec3 r, us;
  double b;
  int pid;
};

struct SlotGeometry {
  const std::vector<ParticleState>* parts;
  bool per[3];
  int n3[3];
  double tau;
  Weighting wt;
  // pos: the node centre (x + 1/2, y + 1/2, z + 1/2); the record holds only the cell.
  // Writes the slot's kinematics field by field into k (in place: building a local SlotKin and
  // copying it stalled on store forwarding, the 8-byte stores read back as 32-byte loads).
  inline __attribute__((always_inline)) void fill(const SolidNode& nd, int s, const double pos[3], SlotKin& k) const {
    const ParticleState& ps = (*parts)[nd.pid[s]];
    for (int a = 0; a < 3; ++a) k.r[a] = wrap(pos[a] - ps.x[a], n3[a], per[a]);
    k.us = ps.v + cross(ps.w, k.r);
    k.b = psm_weight(nd.eps[s], tau, wt);
    k.pid = nd.pid[s];
  }
  inline __attribute__((always_inline)) SlotKin operator()(const SolidNode& nd, int s, const double pos[3]) const {
    SlotKin k;
    fill(nd, s, pos, k);
    return k;
  }
};

// One component of sum_i Omega_i^s e_i at a node (formulas above).
// (The B = 1 form of NT in psm.h carries the same momentum.)
template <SolidTerm K>
inline __attribute__((always_inline)) double slot_moment(double us, double u, double j, double wpd) {
  if constexpr (K == SolidTerm::NobleTorczynski) return us + u - 2 * j;
  else if constexpr (K == SolidTerm::OwenSC2) return us - j + (1 - wpd) * (j - u);
  else return 2 * us - 2 * j;
}

// Force on the slot's particle from its node: -B_s sum_i Omega_i^s e_i.
template <SolidTerm K>
inline Vec3 slot_force(const SlotKin& k, const double u[3], const double j[3], double wpd) {
  Vec3 e;
  for (int a = 0; a < 3; ++a) e[a] = slot_moment<K>(k.us[a], u[a], j[a], wpd);
  return e * (-k.b);
}

// Kinematics of chord lane k of particle ps (SlotGeometry::fill for node x0 + k of the row, same
// operations): displacement r, velocity us, weight b.
struct ChordLane {
  const ParticleState& ps;
  const SlotGeometry& geo;
  double ry, rz, t;  // r.y, r.z of the row; tau - 1/2
  bool nt;          // NT weighting (else B = eps)
  inline __attribute__((always_inline)) void at(int x, float eps, double& rx, double& ux, double& uy, double& uz,
                                                double& b) const {
    // wrap() with both sides computed first, so the loop has selects only (vectorisable)
    const double d = x + 0.5 - ps.x.x, n = geo.n3[0], dm = d - n, dp = d + n;
    rx = geo.per[0] ? (d > 0.5 * n ? dm : (d < -0.5 * n ? dp : d)) : d;
    ux = ps.v.x + (ps.w.y * rz - ps.w.z * ry);
    uy = ps.v.y + (ps.w.z * rx - ps.w.x * rz);
    uz = ps.v.z + (ps.w.x * ry - ps.w.y * rx);
    const double e = eps, bn = e * t / ((1.0 - e) + t);  // psm_weight
    b = nt ? bn : e;
  }
};

inline ChordLane chord_lane(const SolidChord& c, const SlotGeometry& geo, std::size_t yz) {
  const ParticleState& ps = (*geo.parts)[std::size_t(c.pid)];
  const double py = double(yz % std::size_t(geo.n3[1])) + 0.5, pz = double(yz / std::size_t(geo.n3[1])) + 0.5;
  return {ps, geo, wrap(py - ps.x.y, geo.n3[1], geo.per[1]), wrap(pz - ps.x.z, geo.n3[2], geo.per[2]), geo.tau - 0.5,
          geo.wt == Weighting::NobleTorczynski};
}

// Chord lanes go in groups of kChordGroup, each a fixed-length vector loop (chords average about 6
// nodes at N = 8, so a loop over the chord's own length ran most lanes in its scalar remainder).
// A lane past the chord's end has eps 0, hence b = 0: it adds +-0 to the row sums (which start
// at +0, so their bits stay) and its force is never summed. Arrays indexed by x therefore reach
// kChordGroup - 1 cells past the row (chord_stride; psm.cpp's row arrays have V >= 8 cells of
// padding on each side).
constexpr int kChordGroup = 8;
// The particle (and its force sums) of the chord this many ahead is fetched early: a row's chords
// name particles in any order, and their loads stalled the chord loops.
constexpr std::uint32_t kChordAhead = 4;
inline std::size_t chord_stride(int nx) { return std::size_t(nx) + kChordGroup; }

// Fractions k0 .. k0 + 7 of a chord of n lanes (zero past n; no read past it).
inline void chord_group_eps(const float* e, int k0, int n, float* __restrict ep) {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  const unsigned m = (1u << std::min(kChordGroup, n - k0)) - 1u;
  _mm256_storeu_ps(ep, _mm256_maskz_loadu_ps(__mmask8(m), e + k0));
#else
  for (int k = 0; k < kChordGroup; ++k) ep[k] = k0 + k < n ? e[k0 + k] : 0.f;
#endif
}

// Phase A from the row's chords (SolidNodes::chords): B/P/M summed per node over the chords in
// their order (= each node's slot order, so the same sums as the node-by-node path), vectorised
// along each chord, then stored as T into the row arrays ra (all nx cells; acc left zero).
// acc: 10 arrays of chord_stride(nx).
template <class T>
void chord_row_begin(const SolidNodes& nodes, const SlotGeometry& geo, std::size_t yz, int nx, double* __restrict acc,
                     T* __restrict ra, std::size_t L) {
  const std::size_t n = chord_stride(nx);
  double *__restrict B = acc, *__restrict P0 = acc + n, *__restrict P1 = acc + 2 * n, *__restrict P2 = acc + 3 * n;
  double *__restrict M0 = acc + 4 * n, *__restrict M1 = acc + 5 * n, *__restrict M2 = acc + 6 * n,
         *__restrict M3 = acc + 7 * n, *__restrict M4 = acc + 8 * n, *__restrict M5 = acc + 9 * n;
  const std::uint32_t q0 = nodes.row_chord[yz], q1 = nodes.row_chord[yz + 1];
  // The next row's chords and fractions follow this row's in memory: fetch them while this row
  // runs (their loads stalled the chord loops: ~30 % of this pass's samples on the eps load).
  if (q1 < nodes.chords.size()) {
    const char* cp = reinterpret_cast<const char*>(nodes.chords.data() + q1);
    const char* ep = reinterpret_cast<const char*>(nodes.chord_eps.data() + nodes.chords[q1].eps);
    for (int l = 0; l < 16; ++l) {
      __builtin_prefetch(cp + 64 * l);
      __builtin_prefetch(ep + 64 * l);
    }
  }
  for (std::uint32_t q = q0; q < q1; ++q) {
    const SolidChord& c = nodes.chords[q];
    if (q + kChordAhead < q1) __builtin_prefetch(&(*geo.parts)[std::size_t(nodes.chords[q + kChordAhead].pid)]);
    const ChordLane cl = chord_lane(c, geo, yz);
    const float* e = nodes.chord_eps.data() + c.eps;
    for (int k0 = 0; k0 < c.n; k0 += kChordGroup) {
      alignas(32) float ep[kChordGroup];
      chord_group_eps(e, k0, c.n, ep);
#pragma omp simd
      for (int k = 0; k < kChordGroup; ++k) {
        const int x = c.x0 + k0 + k;
        double rx, ux, uy, uz, b;
        cl.at(x, ep[k], rx, ux, uy, uz, b);
        B[x] += b;
        P0[x] += b * ux; P1[x] += b * uy; P2[x] += b * uz;
        M0[x] += b * ux * ux; M1[x] += b * uy * uy; M2[x] += b * uz * uz;
        M3[x] += b * ux * uy; M4[x] += b * ux * uz; M5[x] += b * uy * uz;
      }
    }
  }
  for (int j = 0; j < 10; ++j) {
    double* __restrict aj = acc + std::size_t(j) * n;
    T* __restrict rj = ra + std::size_t(j) * L;
#pragma omp simd
    for (std::size_t x = 0; x < std::size_t(nx); ++x) {
      rj[x] = T(aj[x]);
      aj[x] = 0;
    }
    for (std::size_t x = std::size_t(nx); x < n; ++x) aj[x] = 0;
  }
}

// Phase C from the row's chords: each lane's force -B_s sum_i Omega_i^s e_i and torque r x F
// (vectorised along the chord in groups), then added to its particle lane by lane in x order (the
// node-by-node path's order, so the same sums). lane: 6 arrays of nl >= chord_stride(nx).
template <class T, SolidTerm K>
void chord_row_end(const SolidNodes& nodes, const SlotGeometry& geo, std::size_t yz, const T* __restrict ra,
                   std::size_t L, double wpd, double* __restrict lane, std::size_t nl, std::vector<Vec3>& f,
                   std::vector<Vec3>& tq) {
  const T *__restrict U0 = ra + 10 * L, *__restrict U1 = ra + 11 * L, *__restrict U2 = ra + 12 * L;
  const T *__restrict J0 = ra + 13 * L, *__restrict J1 = ra + 14 * L, *__restrict J2 = ra + 15 * L;
  double *__restrict fx = lane, *__restrict fy = lane + nl, *__restrict fz = lane + 2 * nl;
  double *__restrict tx = lane + 3 * nl, *__restrict ty = lane + 4 * nl, *__restrict tz = lane + 5 * nl;
  const std::uint32_t q1 = nodes.row_chord[yz + 1];
  for (std::uint32_t q = nodes.row_chord[yz]; q < q1; ++q) {
    const SolidChord& c = nodes.chords[q];
    if (q + kChordAhead < q1) {
      const std::size_t pa = std::size_t(nodes.chords[q + kChordAhead].pid);
      __builtin_prefetch(&(*geo.parts)[pa]);
      __builtin_prefetch(&f[pa]);
      __builtin_prefetch(&tq[pa]);
    }
    const ChordLane cl = chord_lane(c, geo, yz);
    const float* e = nodes.chord_eps.data() + c.eps;
    for (int k0 = 0; k0 < c.n; k0 += kChordGroup) {
      alignas(32) float ep[kChordGroup];
      chord_group_eps(e, k0, c.n, ep);
#pragma omp simd
      for (int k = 0; k < kChordGroup; ++k) {
        const int x = c.x0 + k0 + k;
        double rx, ux, uy, uz, b;
        cl.at(x, ep[k], rx, ux, uy, uz, b);
        // slot_force and cross(r, F), written out component by component
        const double gx = slot_moment<K>(ux, double(U0[x]), double(J0[x]), wpd) * (-b);
        const double gy = slot_moment<K>(uy, double(U1[x]), double(J1[x]), wpd) * (-b);
        const double gz = slot_moment<K>(uz, double(U2[x]), double(J2[x]), wpd) * (-b);
        fx[k0 + k] = gx; fy[k0 + k] = gy; fz[k0 + k] = gz;
        tx[k0 + k] = cl.ry * gz - cl.rz * gy;
        ty[k0 + k] = cl.rz * gx - rx * gz;
        tz[k0 + k] = rx * gy - cl.ry * gx;
      }
    }
    Vec3 fp = f[std::size_t(c.pid)], tp = tq[std::size_t(c.pid)];  // in registers over the chord
    for (int k = 0; k < c.n; ++k) {
      fp += Vec3{fx[k], fy[k], fz[k]};
      tp += Vec3{tx[k], ty[k], tz[k]};
    }
    f[std::size_t(c.pid)] = fp;
    tq[std::size_t(c.pid)] = tp;
  }
}

}  // namespace bedlab::lbm::psm_detail
