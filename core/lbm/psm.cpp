// Partially saturated cells: solid-node collision and particle force/torque (see psm.h).
#include "lbm/psm.h"

#include <omp.h>

#include <algorithm>
#include <cstdint>

#include "lbm/lattice_sweep.h"
#include "lbm/psm_slot_kernel.h"

namespace bedlab::lbm {

double psm_weight(double eps, double tau, Weighting w) {
  if (w == Weighting::SolidFraction) return eps;
  const double t = tau - 0.5;
  return eps * t / ((1.0 - eps) + t);
}

double weight_sum(const SolidNodes& nodes, int pid, double tau, Weighting w) {
  double s = 0;
  for (const auto& n : nodes.nodes)
    for (int q = 0; q < n.count; ++q)
      if (n.pid[q] == pid) s += psm_weight(n.eps[q], tau, w);
  return s;
}

namespace {
using namespace psm_detail;

// The Noble-Torczynski solid term folded into TRT's pair loop (relax's `extra`), per opposite
// pair (i, j = -i), with g^eq_{+-i}(u) = even +- odd and S_{+-i} = Sa +- Sb (psm_slot_kernel.h):
//   B < 1:  Omega_i = B (g_j - g_i - even + odd) + Sa + Sb = x + y,  Omega_j = x - y,
//           x = Sa - B even,  y = B (g_j - g_i + odd) + Sb;
//   B = 1 (fully covered, linear part only, psm.h):  Omega_i = g_j - g_i + 3 w (e.u + e.P) = y,
//           Omega_j = -y, i.e. x = 0.
template <class T>
struct NtTerm {
  T B, trM;
  const T* P;
  const T* M;
  bool full;
  inline __attribute__((always_inline)) void rest(const Moments<T>& m, T, T eq0, T& g0) const {
    g0 += full ? T(0) : T(W[0]) * (B * m.drho - T(1.5) * trM) - B * eq0;
  }
  inline __attribute__((always_inline)) void pair(int i, const Moments<T>& m, T gi0, T gj0, T, T even, T odd, T& gi,
                                                  T& gj) const {
    const T w = T(W[i]);
    const T eP = T(EX[i]) * P[0] + T(EY[i]) * P[1] + T(EZ[i]) * P[2];
    // e.M.e: an axis direction's diagonal entry, or an edge direction's two entries +- twice the
    // off-diagonal one (sums shared by the pairs that need them).
    T eMe;
    if (EX[i] && EY[i]) eMe = (M[0] + M[1]) + T(2 * EX[i] * EY[i]) * M[3];
    else if (EX[i] && EZ[i]) eMe = (M[0] + M[2]) + T(2 * EX[i] * EZ[i]) * M[4];
    else if (EY[i] && EZ[i]) eMe = (M[1] + M[2]) + T(2 * EY[i] * EZ[i]) * M[5];
    else eMe = EX[i] ? M[0] : (EY[i] ? M[1] : M[2]);
    // (B drho - 3/2 tr M) is the same for every pair
    const T Sa = w * ((B * m.drho - T(1.5) * trM) + T(4.5) * eMe), Sb = w * T(3) * eP;
    const T y = B * (gj0 - gi0 + odd) + Sb;
    const T x = full ? T(0) : Sa - B * even;
    gi += x + y;
    gj += x - y;
  }
};

// One node's population update from its gathered g (formulas in psm_slot_kernel.h; used by the
// vector runs and the scalar boundary path alike): writes g* + sum_s B_s Omega^s into g, the
// moments into u, j. TRT with NT folds the solid term into the collision's pair loop (NtTerm);
// the other combinations collect Omega in om first.
template <class T, Collision C, bool F, SolidTerm K>
inline __attribute__((always_inline)) void node_update(T* __restrict g, T* __restrict om, T B, const T* P, const T* M,
                                                       T wp, T wm, T fx, T fy, T fz, T& ux, T& uy, T& uz, T& jx,
                                                       T& jy, T& jz) {
  const T trM = M[0] + M[1] + M[2];
  auto out = [&](const Moments<T>& m) {
    ux = m.ux; uy = m.uy; uz = m.uz;
    jx = F ? m.ux - T(0.5) * fx : m.ux;
    jy = F ? m.uy - T(0.5) * fy : m.uy;
    jz = F ? m.uz - T(0.5) * fz : m.uz;
  };
  if constexpr (C == Collision::TRT && K == SolidTerm::NobleTorczynski) {
    out(relax<T, C, F>(g, wp, wm, fx, fy, fz, T(1) - B, NtTerm<T>{B, trM, P, M, B >= T(1)}));
  } else {
    const Moments<T> m = moments<T>(g, F ? fx : T(0), F ? fy : T(0), F ? fz : T(0));
    out(m);
    const T usq = m.ux * m.ux + m.uy * m.uy + m.uz * m.uz;
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) {
      const int o = opp(i);
      const T eP = T(EX[i]) * P[0] + T(EY[i]) * P[1] + T(EZ[i]) * P[2];
      const T eMe = T(EX[i] * EX[i]) * M[0] + T(EY[i] * EY[i]) * M[1] + T(EZ[i] * EZ[i]) * M[2] +
                    T(2 * EX[i] * EY[i]) * M[3] + T(2 * EX[i] * EZ[i]) * M[4] + T(2 * EY[i] * EZ[i]) * M[5];
      const T S = T(W[i]) * (B * m.drho + T(3) * eP + T(4.5) * eMe - T(1.5) * trM);
      const T eu = T(EX[i]) * m.ux + T(EY[i]) * m.uy + T(EZ[i]) * m.uz;
      // g^eq_i(u) and g^eq_-i(u) share the even part: w (drho + 9/2 (e.u)^2 - 3/2 u^2) +- 3 w e.u.
      const T even = T(W[i]) * (m.drho + T(4.5) * eu * eu - T(1.5) * usq), odd = T(W[i]) * T(3) * eu;
      if constexpr (K == SolidTerm::NobleTorczynski) {
        // A fully covered node (B = 1) keeps only the linear part of NT's equilibria (psm.h): their
        // quadratic terms pumped gas into the particle.
        om[i] = B >= T(1) ? g[o] - g[i] + T(3) * T(W[i]) * (eu + eP) : B * (g[o] - g[i] - (even - odd)) + S;
      }
      else if constexpr (K == SolidTerm::OwenSC2) om[i] = S - B * g[i] + B * (T(1) - wp) * (g[i] - (even + odd));
      else {
        const T So = T(W[i]) * (B * m.drho - T(3) * eP + T(4.5) * eMe - T(1.5) * trM);
        om[i] = B * (g[o] - g[i]) + S - So;
      }
    }
    relax<T, C, F>(g, wp, wm, fx, fy, fz, T(1) - B);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) g[i] += om[i];
  }
}

// Per-thread row state of the fused sweep: 16 arrays of L = nx + 2 V values, cell x of the row at
// index V + x (zero pads for the lanes of a 64-byte line outside the row): B = sum B_s,
// P = sum B_s U_s (3), M = sum B_s U_s U_s^T (xx yy zz xy xz yz), then the node moments the update
// leaves, U = u (Guo-shifted, 3) and J = sum g e (3); the slots of the row's nodes in x order; this
// thread's force / torque per particle.
template <class T>
struct RowScratch {
  int L = 0;
  std::vector<T> a;
  std::vector<SlotKin> slots;
  // chord path: B/P/M sums (10 arrays of chord_stride(nx), zero between rows), per-lane force/torque (6 arrays)
  std::vector<double> acc, lane;
  std::vector<Vec3> f, t;
  std::size_t rb = 0;
  int xlo = 0, xhi = 0;  // the row's nodes lie in cells x = xlo .. xhi - 1 (with SolidNodes::row_node)
  bool any = false, chords = false;
  T* arr(int j) { return a.data() + std::size_t(j) * std::size_t(L); }
};

// n consecutive cells of one pull class (see lattice_sweep.h) with the partially-saturated update;
// ra: the row arrays at lane 0 (fluid lanes have B = P = M = 0, so their update is the fluid one).
template <class T, Collision C, bool F, SolidTerm K, bool A = false>
__attribute__((noinline)) void psm_run(const T* __restrict src, T* __restrict dst, std::size_t stride, int n,
                                       const std::ptrdiff_t* __restrict offs, T* ra, int L, T wp, T wm, T fx, T fy,
                                       T fz, const T* __restrict add = nullptr) {
  std::ptrdiff_t o[Q];
  T ad[Q];  // the row's reference-density source (lattice.h), A only
#pragma GCC unroll 19
  for (int i = 0; i < Q; ++i) {
    o[i] = offs[i];
    ad[i] = A ? add[i] : T(0);
  }
  const T* __restrict Bv = ra;
  const T *__restrict P0 = ra + L, *__restrict P1 = ra + 2 * L, *__restrict P2 = ra + 3 * L;
  const T *__restrict M0 = ra + 4 * L, *__restrict M1 = ra + 5 * L, *__restrict M2 = ra + 6 * L,
          *__restrict M3 = ra + 7 * L, *__restrict M4 = ra + 8 * L, *__restrict M5 = ra + 9 * L;
  T *__restrict U0 = ra + 10 * L, *__restrict U1 = ra + 11 * L, *__restrict U2 = ra + 12 * L;
  T *__restrict J0 = ra + 13 * L, *__restrict J1 = ra + 14 * L, *__restrict J2 = ra + 15 * L;
  T g[Q], om[Q], P[3], M[6];  // outside the loop on purpose (see lattice_sweep.h)
#pragma omp simd
  for (int k = 0; k < n; ++k) {
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) g[i] = A ? src[k + o[i]] + ad[i] : src[k + o[i]];
    P[0] = P0[k]; P[1] = P1[k]; P[2] = P2[k];
    M[0] = M0[k]; M[1] = M1[k]; M[2] = M2[k]; M[3] = M3[k]; M[4] = M4[k]; M[5] = M5[k];
    node_update<T, C, F, K>(g, om, Bv[k], P, M, wp, wm, fx, fy, fz, U0[k], U1[k], U2[k], J0[k], J1[k], J2[k]);
#pragma GCC unroll 19
    for (int i = 0; i < Q; ++i) dst[i * stride + k] = g[i];
  }
}

// Whether any of the cells lo .. hi - 1 is solid (node index >= 0; fluid is -1): the AND of the
// indices is negative only when all are -1 (a vectorised reduction; std::max in `omp simd
// reduction(max)` stayed scalar, ~5 % of the coupled step in perf).
inline bool any_solid(const std::int32_t* __restrict id, int lo, int hi) {
  std::int32_t a = -1;
#pragma omp simd reduction(& : a)
  for (int k = lo; k < hi; ++k) a &= id[k];
  return a >= 0;
}

// Sweep kernel (lattice_sweep.h) with the whole coupling fused in, per row: row_begin computes
// B/P/M of the row's nodes from their slots (phase A), run/node update the populations (fluid
// chunks take the fluid kernel unchanged), row_end adds each slot's force and torque (phase C).
template <class T, Collision C, bool F, SolidTerm K>
struct PsmKernel {
  static constexpr int V = 64 / int(sizeof(T));
  static_assert(V >= kChordGroup - 1, "the row arrays' padding holds a chord group's lanes past the row");
  const std::int32_t* idx;  // node index per cell, -1 for fluid
  const std::uint32_t* row_node;  // SolidNodes::row_node, or null (then the rows' idx are scanned)
  const SolidNodes* nodes;
  SlotGeometry geo;
  int nx;
  double wpd;
  std::vector<RowScratch<T>>* rs;
  T wp, wm, fx, fy, fz;
  bool chords;  // the node list has chords for this lattice's rows (a mapper's list)
  RowScratch<T>& me() const { return (*rs)[std::size_t(omp_get_thread_num())]; }
  void row_begin(std::size_t rb) const {
    RowScratch<T>& s = me();
    s.rb = rb;
    const std::int32_t* id = idx + rb;
    const std::size_t yz = rb / std::size_t(nx);
    if (row_node) {
      const std::uint32_t n0 = row_node[yz], n1 = row_node[yz + 1];
      s.any = n1 > n0;
      if (s.any) {
        s.xlo = int(nodes->nodes[n0].cell - rb);
        s.xhi = int(nodes->nodes[n1 - 1].cell - rb) + 1;
      }
    } else {
      s.any = any_solid(id, 0, nx);
      s.xlo = 0;
      s.xhi = nx;
    }
    if (!s.any) return;
    T* ra = s.a.data() + V;
    const std::size_t L = std::size_t(s.L);
    s.chords = chords && nodes->row_chord[yz + 1] > nodes->row_chord[yz];
    if (s.chords) {
      chord_row_begin<T>(*nodes, geo, yz, nx, s.acc.data(), ra, L);
      return;
    }
    SlotKin* slots = s.slots.data();  // nx * kSlots entries
    double pos[3] = {0, double(yz % std::size_t(geo.n3[1])) + 0.5, double(yz / std::size_t(geo.n3[1])) + 0.5};
    for (int x = 0; x < nx; ++x) {
      const std::int32_t q = id[x];
      double bsum = 0, P[3] = {0, 0, 0}, M[6] = {0, 0, 0, 0, 0, 0};
      if (q >= 0) {
        const SolidNode& nd = nodes->nodes[std::size_t(q)];
        pos[0] = x + 0.5;
        for (int sl = 0; sl < int(nd.count); ++sl) {
          SlotKin& k = *slots++;
          geo.fill(nd, sl, pos, k);
          const double b = k.b;
          const Vec3& us = k.us;
          bsum += b;
          for (int a = 0; a < 3; ++a) P[a] += b * us[a];
          M[0] += b * us.x * us.x; M[1] += b * us.y * us.y; M[2] += b * us.z * us.z;
          M[3] += b * us.x * us.y; M[4] += b * us.x * us.z; M[5] += b * us.y * us.z;
        }
      }
      ra[x] = T(bsum);
      for (int a = 0; a < 3; ++a) ra[(1 + a) * L + x] = T(P[a]);
      for (int a = 0; a < 6; ++a) ra[(4 + a) * L + x] = T(M[a]);
    }
  }
  void run(const T* src, T* dst, std::size_t dstride, int n, const std::ptrdiff_t* off, std::size_t c0, int lo,
           int hi, const T* add) const {
    RowScratch<T>& s = me();
    // Cells c0 + lo .. c0 + hi - 1 hold a node: surely when they span the row's node range, never
    // when they miss it, else by a scan.
    const std::ptrdiff_t a = std::ptrdiff_t(c0) + lo - std::ptrdiff_t(s.rb), b = std::ptrdiff_t(c0) + hi - std::ptrdiff_t(s.rb);
    const bool solid = s.any && b > s.xlo && a < s.xhi && ((a <= s.xlo && b >= s.xhi) || any_solid(idx + c0, lo, hi));
    if (!solid) {
      if (add) detail::fluid_run<T, C, F, true>(src, dst, dstride, n, off, wp, wm, fx, fy, fz, add);
      else detail::fluid_run<T, C, F>(src, dst, dstride, n, off, wp, wm, fx, fy, fz);
      return;
    }
    T* ra = s.a.data() + (std::ptrdiff_t(V) + std::ptrdiff_t(c0) - std::ptrdiff_t(s.rb));
    if (add) psm_run<T, C, F, K, true>(src, dst, dstride, n, off, ra, s.L, wp, wm, fx, fy, fz, add);
    else psm_run<T, C, F, K>(src, dst, dstride, n, off, ra, s.L, wp, wm, fx, fy, fz);
  }
  void node(T* g, std::size_t c) const {
    const std::int32_t q = idx[c];
    if (q < 0) {
      relax<T, C, F>(g, wp, wm, fx, fy, fz);
      return;
    }
    RowScratch<T>& s = me();
    const std::size_t L = std::size_t(s.L);
    T* ra = s.a.data() + V + (c - s.rb);
    T om[Q], P[3], M[6];
    for (int a = 0; a < 3; ++a) P[a] = ra[(1 + a) * L];
    for (int a = 0; a < 6; ++a) M[a] = ra[(4 + a) * L];
    node_update<T, C, F, K>(g, om, ra[0], P, M, wp, wm, fx, fy, fz, ra[10 * L], ra[11 * L], ra[12 * L], ra[13 * L],
                            ra[14 * L], ra[15 * L]);
  }
  void row_end() const {
    RowScratch<T>& s = me();
    if (!s.any) return;
    const std::size_t L = std::size_t(s.L);
    const T* ra = s.a.data() + V;
    if (s.chords) {
      chord_row_end<T, K>(*nodes, geo, s.rb / std::size_t(nx), ra, L, wpd, s.lane.data(), chord_stride(nx), s.f, s.t);
      return;
    }
    std::size_t k = 0;
    for (int x = 0; x < nx; ++x) {
      const std::int32_t q = idx[s.rb + std::size_t(x)];
      if (q < 0) continue;
      const int count = int(nodes->nodes[std::size_t(q)].count);
      const double u[3] = {double(ra[10 * L + x]), double(ra[11 * L + x]), double(ra[12 * L + x])};
      const double j[3] = {double(ra[13 * L + x]), double(ra[14 * L + x]), double(ra[15 * L + x])};
      for (int sl = 0; sl < count; ++sl, ++k) {
        const SlotKin& sk = s.slots[k];
        const Vec3 fn = slot_force<K>(sk, u, j, wpd);
        s.f[std::size_t(sk.pid)] += fn;
        s.t[std::size_t(sk.pid)] += cross(sk.r, fn);
      }
    }
  }
};

// Node index per cell: the mapper's (SolidNodes::cell_node) or, for a hand-built node list, one
// built here.
inline const std::int32_t* cell_index(const SolidNodes& nodes, std::size_t ncell) {
  if (nodes.cell_node.size() == ncell) return nodes.cell_node.data();
  static thread_local std::vector<std::int32_t> idx;
  idx.assign(ncell, -1);
  for (std::size_t k = 0; k < nodes.size(); ++k) idx[nodes.nodes[k].cell] = std::int32_t(k);
  return idx.data();
}

// With a step pending on the lattice: one fused sweep (every population read and written once;
// B/P/M, the update and the forces per row, see PsmKernel), per-thread force sums added in thread
// order. Without (a force probe): the node moments from gather() and the force sums only.
template <class T, Collision C, bool F, SolidTerm K>
void solid_pass(Lattice<T>& lat, const SolidNodes& nodes, const std::vector<ParticleState>& parts,
                const PsmOptions& opt, std::vector<Vec3>& force, std::vector<Vec3>& torque) {
  const LatticeSpec& sp = lat.spec();
  const T wp = T(lat.rates().omega_plus), wm = T(lat.rates().omega_minus);
  const T fx = T(sp.body_force.x), fy = T(sp.body_force.y), fz = T(sp.body_force.z);
  const std::size_t np = parts.size();
  const double wpd = lat.rates().omega_plus;
  const SlotGeometry geo{&parts,
                         {sp.bc[0] == Bc::Periodic, sp.bc[2] == Bc::Periodic, sp.bc[4] == Bc::Periodic},
                         {sp.nx, sp.ny, sp.nz},
                         sp.tau,
                         opt.weighting};
  if (lat.step_pending()) {
    static thread_local std::vector<RowScratch<T>> rs;
    constexpr int V = 64 / int(sizeof(T));
    const std::size_t nt = std::size_t(std::max(1, omp_get_max_threads()));
    if (rs.size() < nt) rs.resize(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      RowScratch<T>& r = rs[t];
      if (r.L != sp.nx + 2 * V) {
        r.L = sp.nx + 2 * V;
        r.a.assign(16 * std::size_t(r.L), T(0));
        r.slots.resize(std::size_t(sp.nx) * kSlots);
        r.acc.assign(10 * chord_stride(sp.nx), 0.0);
        r.lane.assign(6 * chord_stride(sp.nx), 0.0);
      }
      r.f.assign(np, Vec3{});
      r.t.assign(np, Vec3{});
    }
    const bool chords = nodes.row_chord.size() == std::size_t(sp.ny) * std::size_t(sp.nz) + 1 &&
                        nodes.cell_node.size() == lat.cells();
    const std::uint32_t* row_node =
        nodes.row_node.size() == std::size_t(sp.ny) * std::size_t(sp.nz) + 1 && nodes.cell_node.size() == lat.cells()
            ? nodes.row_node.data()
            : nullptr;
    lat.sweep_with(PsmKernel<T, C, F, K>{cell_index(nodes, lat.cells()), row_node, &nodes, geo, sp.nx, wpd, &rs, wp, wm,
                                         fx, fy, fz, chords});
    for (std::size_t t = 0; t < nt; ++t)
      for (std::size_t p = 0; p < np; ++p) {
        force[p] += rs[t].f[p];
        torque[p] += rs[t].t[p];
      }
    return;
  }
  const long long nn = (long long)nodes.size();
  const int nthreads = nn >= 4096 ? std::max(1, omp_get_max_threads()) : 1;
  std::vector<std::vector<Vec3>> fth(nthreads), tth(nthreads);
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
  {
    std::vector<Vec3>& fl = fth[omp_get_thread_num()];
    std::vector<Vec3>& tl = tth[omp_get_thread_num()];
    fl.assign(np, Vec3{});
    tl.assign(np, Vec3{});
#pragma omp for schedule(static)
    for (long long k = 0; k < nn; ++k) {
      const SolidNode& nd = nodes.nodes[k];
      T g[Q];
      const std::size_t c = nd.cell, nxy = std::size_t(sp.nx) * std::size_t(sp.ny);
      const int x = int(c % std::size_t(sp.nx)), y = int(c / std::size_t(sp.nx) % std::size_t(sp.ny)), z = int(c / nxy);
      const double pos[3] = {x + 0.5, y + 0.5, z + 0.5};
      lat.gather(x, y, z, g);
      const Moments<T> m = moments<T>(g, F ? fx : T(0), F ? fy : T(0), F ? fz : T(0));
      const double u[3] = {double(m.ux), double(m.uy), double(m.uz)};
      const double j[3] = {double(F ? m.ux - T(0.5) * fx : m.ux), double(F ? m.uy - T(0.5) * fy : m.uy),
                           double(F ? m.uz - T(0.5) * fz : m.uz)};
      for (int s = 0; s < int(nd.count); ++s) {
        const SlotKin sk = geo(nd, s, pos);
        const Vec3 fn = slot_force<K>(sk, u, j, wpd);
        fl[std::size_t(sk.pid)] += fn;
        tl[std::size_t(sk.pid)] += cross(sk.r, fn);
      }
    }
  }
  for (int t = 0; t < nthreads; ++t)
    for (std::size_t p = 0; p < fth[t].size(); ++p) {
      force[p] += fth[t][p];
      torque[p] += tth[t][p];
    }
}

template <class T, Collision C, bool F>
void solid_pass_term(Lattice<T>& lat, const SolidNodes& nodes, const std::vector<ParticleState>& parts,
                     const PsmOptions& opt, std::vector<Vec3>& force, std::vector<Vec3>& torque) {
  switch (opt.term) {
    case SolidTerm::NobleTorczynski: solid_pass<T, C, F, SolidTerm::NobleTorczynski>(lat, nodes, parts, opt, force, torque); break;
    case SolidTerm::OwenSC2: solid_pass<T, C, F, SolidTerm::OwenSC2>(lat, nodes, parts, opt, force, torque); break;
    default: solid_pass<T, C, F, SolidTerm::OwenSC3>(lat, nodes, parts, opt, force, torque); break;
  }
}

}  // namespace

template <class T>
void psm_collide(Lattice<T>& lat, const SolidNodes& nodes, const std::vector<ParticleState>& parts,
                 const PsmOptions& opt, std::vector<Vec3>& force, std::vector<Vec3>& torque) {
  force.assign(parts.size(), Vec3{});
  torque.assign(parts.size(), Vec3{});
  const Vec3& f = lat.spec().body_force;
  const bool fo = f.x != 0 || f.y != 0 || f.z != 0;
  if (lat.spec().collision == Collision::BGK) {
    if (fo) solid_pass_term<T, Collision::BGK, true>(lat, nodes, parts, opt, force, torque);
    else solid_pass_term<T, Collision::BGK, false>(lat, nodes, parts, opt, force, torque);
  } else {
    if (fo) solid_pass_term<T, Collision::TRT, true>(lat, nodes, parts, opt, force, torque);
    else solid_pass_term<T, Collision::TRT, false>(lat, nodes, parts, opt, force, torque);
  }
}

template void psm_collide<float>(Lattice<float>&, const SolidNodes&, const std::vector<ParticleState>&,
                                 const PsmOptions&, std::vector<Vec3>&, std::vector<Vec3>&);
template void psm_collide<double>(Lattice<double>&, const SolidNodes&, const std::vector<ParticleState>&,
                                  const PsmOptions&, std::vector<Vec3>&, std::vector<Vec3>&);

}  // namespace bedlab::lbm
