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

template <class T, Collision C, bool F>
void solid_pass(Lattice<T>& lat, const SolidNodes& nodes, const std::vector<ParticleState>& parts,
                const PsmOptions& opt, std::vector<Vec3>& force, std::vector<Vec3>& torque) {
  const LatticeSpec& sp = lat.spec();
  const T wp = T(lat.rates().omega_plus), wm = T(lat.rates().omega_minus);
  const T fx = T(sp.body_force.x), fy = T(sp.body_force.y), fz = T(sp.body_force.z);
  const bool per[3] = {sp.bc[0] == Bc::Periodic, sp.bc[2] == Bc::Periodic, sp.bc[4] == Bc::Periodic};
  const int n3[3] = {sp.nx, sp.ny, sp.nz};
  const std::size_t np = parts.size();
  const long long nn = (long long)nodes.size();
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
      T geq[Q], om[Q];
      for (int i = 0; i < Q; ++i) {
        geq[i] = equilibrium<T>(i, m.drho, m.ux, m.uy, m.uz);
        om[i] = 0;
      }
      T bsum = 0;
      const double pos[3] = {nd.x + 0.5, nd.y + 0.5, nd.z + 0.5};
      for (int s = 0; s < nd.count; ++s) {
        const ParticleState& ps = parts[nd.pid[s]];
        Vec3 r;
        for (int a = 0; a < 3; ++a) r[a] = wrap(pos[a] - ps.x[a], n3[a], per[a]);
        const Vec3 us = ps.v + cross(ps.w, r);
        const T b = T(psm_weight(nd.eps[s], sp.tau, opt.weighting));
        bsum += b;
        T es[Q];
        for (int i = 0; i < Q; ++i) es[i] = equilibrium<T>(i, m.drho, T(us.x), T(us.y), T(us.z));
        Vec3 fn;
        for (int i = 0; i < Q; ++i) {
          const int o = opp(i);
          T w;
          switch (opt.term) {
            case SolidTerm::NobleTorczynski: w = g[o] - g[i] + es[i] - geq[o]; break;
            case SolidTerm::SeedPrinted: w = g[o] - g[i] + es[i] - geq[i]; break;
            case SolidTerm::OwenSC2: w = es[i] - g[i] + (T(1) - wp) * (g[i] - geq[i]); break;
            default: w = g[o] - es[o] + es[i] - g[i]; break;
          }
          const T bw = b * w;
          om[i] += bw;
          fn.x -= double(bw) * EX[i];
          fn.y -= double(bw) * EY[i];
          fn.z -= double(bw) * EZ[i];
        }
        fl[nd.pid[s]] += fn;
        tl[nd.pid[s]] += cross(r, fn);
      }
      relax<T, C, F>(g, wp, wm, fx, fy, fz, T(1) - bsum);
      for (int i = 0; i < Q; ++i) dst[i][nd.cell] = g[i] + om[i];
    }
  }
  for (int t = 0; t < nthreads; ++t)
    for (std::size_t p = 0; p < fth[t].size(); ++p) {
      force[p] += fth[t][p];
      torque[p] += tth[t][p];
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
    if (fo) solid_pass<T, Collision::BGK, true>(lat, nodes, parts, opt, force, torque);
    else solid_pass<T, Collision::BGK, false>(lat, nodes, parts, opt, force, torque);
  } else {
    if (fo) solid_pass<T, Collision::TRT, true>(lat, nodes, parts, opt, force, torque);
    else solid_pass<T, Collision::TRT, false>(lat, nodes, parts, opt, force, torque);
  }
}

template void psm_collide<float>(Lattice<float>&, const SolidNodes&, const std::vector<ParticleState>&,
                                 const PsmOptions&, std::vector<Vec3>&, std::vector<Vec3>&);
template void psm_collide<double>(Lattice<double>&, const SolidNodes&, const std::vector<ParticleState>&,
                                  const PsmOptions&, std::vector<Vec3>&, std::vector<Vec3>&);

}  // namespace bedlab::lbm
