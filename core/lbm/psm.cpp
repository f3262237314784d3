// Partially saturated cells: solid-node collision and particle force/torque (see psm.h).
#include "lbm/psm.h"

#include <omp.h>

#include <algorithm>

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
//   NT:   B (g_-i - g_i - g^eq_-i(u)) + S_i       seed: B (g_-i - g_i - g^eq_i(u)) + S_i
//   SC2:  S_i - B g_i + B (1 - omega) (g_i - g^eq_i(u))      SC3: B (g_-i - g_i) + S_i - S_-i
// and the momentum each particle takes, sum_i Omega_i^s e_i, needs only the node's moments
// (j = sum g_i e_i before the Guo shift, u after it; sum_i e_i g^eq_i(u) = u, sum_i e_i f^eq_i(U_s) = U_s):
//   NT: U_s + u - 2 j    seed: U_s - u - 2 j    SC2: U_s - j + (1 - omega)(j - u)    SC3: 2 U_s - 2 j
template <class T, Collision C, bool F, SolidTerm K>
void solid_pass(Lattice<T>& lat, const SolidNodes& nodes, const std::vector<ParticleState>& parts,
                const PsmOptions& opt, std::vector<Vec3>& force, std::vector<Vec3>& torque) {
  const LatticeSpec& sp = lat.spec();
  const T wp = T(lat.rates().omega_plus), wm = T(lat.rates().omega_minus);
  const T fx = T(sp.body_force.x), fy = T(sp.body_force.y), fz = T(sp.body_force.z);
  const bool per[3] = {sp.bc[0] == Bc::Periodic, sp.bc[2] == Bc::Periodic, sp.bc[4] == Bc::Periodic};
  const int n3[3] = {sp.nx, sp.ny, sp.nz};
  const std::size_t np = parts.size();
  const long long nn = (long long)nodes.size();
  const double tau = sp.tau, wpd = lat.rates().omega_plus;
  const Weighting wt = opt.weighting;
  T* dst[Q];
  for (int i = 0; i < Q; ++i) dst[i] = lat.next(i);
  // Per-thread force/torque sums, added in thread order afterwards (deterministic for a given
  // thread count; static schedule).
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
      lat.gather(nd.x, nd.y, nd.z, g);
      const Moments<T> m = moments<T>(g, F ? fx : T(0), F ? fy : T(0), F ? fz : T(0));
      const double u[3] = {double(m.ux), double(m.uy), double(m.uz)};
      const double j[3] = {u[0] - (F ? 0.5 * double(fx) : 0), u[1] - (F ? 0.5 * double(fy) : 0),
                           u[2] - (F ? 0.5 * double(fz) : 0)};
      const double pos[3] = {nd.x + 0.5, nd.y + 0.5, nd.z + 0.5};
      double bsum = 0, P[3] = {0, 0, 0}, M[6] = {0, 0, 0, 0, 0, 0};  // M: xx yy zz xy xz yz
      for (int s = 0; s < nd.count; ++s) {
        const ParticleState& ps = parts[nd.pid[s]];
        Vec3 r;
        for (int a = 0; a < 3; ++a) r[a] = wrap(pos[a] - ps.x[a], n3[a], per[a]);
        const Vec3 us = ps.v + cross(ps.w, r);
        const double b = psm_weight(nd.eps[s], tau, wt);
        bsum += b;
        for (int a = 0; a < 3; ++a) P[a] += b * us[a];
        M[0] += b * us.x * us.x; M[1] += b * us.y * us.y; M[2] += b * us.z * us.z;
        M[3] += b * us.x * us.y; M[4] += b * us.x * us.z; M[5] += b * us.y * us.z;
        Vec3 e;  // sum_i Omega_i^s e_i
        for (int a = 0; a < 3; ++a) {
          if constexpr (K == SolidTerm::NobleTorczynski) e[a] = us[a] + u[a] - 2 * j[a];
          else if constexpr (K == SolidTerm::SeedPrinted) e[a] = us[a] - u[a] - 2 * j[a];
          else if constexpr (K == SolidTerm::OwenSC2) e[a] = us[a] - j[a] + (1 - wpd) * (j[a] - u[a]);
          else e[a] = 2 * us[a] - 2 * j[a];
        }
        const Vec3 fn = e * (-b);
        fl[nd.pid[s]] += fn;
        tl[nd.pid[s]] += cross(r, fn);
      }
      const T B = T(bsum), trM = T(M[0] + M[1] + M[2]);
      T om[Q], S[Q];
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) {
        const T eP = T(EX[i] * P[0] + EY[i] * P[1] + EZ[i] * P[2]);
        const T eMe = T(EX[i] * EX[i] * M[0] + EY[i] * EY[i] * M[1] + EZ[i] * EZ[i] * M[2] +
                        2 * (EX[i] * EY[i] * M[3] + EX[i] * EZ[i] * M[4] + EY[i] * EZ[i] * M[5]));
        S[i] = T(W[i]) * (B * m.drho + T(3) * eP + T(4.5) * eMe - T(1.5) * trM);
      }
#pragma GCC unroll 19
      for (int i = 0; i < Q; ++i) {
        const int o = opp(i);
        if constexpr (K == SolidTerm::NobleTorczynski)
          om[i] = B * (g[o] - g[i] - equilibrium<T>(o, m.drho, m.ux, m.uy, m.uz)) + S[i];
        else if constexpr (K == SolidTerm::SeedPrinted)
          om[i] = B * (g[o] - g[i] - equilibrium<T>(i, m.drho, m.ux, m.uy, m.uz)) + S[i];
        else if constexpr (K == SolidTerm::OwenSC2)
          om[i] = S[i] - B * g[i] + B * (T(1) - wp) * (g[i] - equilibrium<T>(i, m.drho, m.ux, m.uy, m.uz));
        else
          om[i] = B * (g[o] - g[i]) + S[i] - S[o];
      }
      relax<T, C, F>(g, wp, wm, fx, fy, fz, T(1) - B);
      for (int i = 0; i < Q; ++i) dst[i][nd.cell] = g[i] + om[i];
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
    case SolidTerm::SeedPrinted: solid_pass<T, C, F, SolidTerm::SeedPrinted>(lat, nodes, parts, opt, force, torque); break;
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
