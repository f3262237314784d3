// Particle -> node solid fractions (see solid_map.h for the formulas).
#include "lbm/solid_map.h"

#include <algorithm>
#include <cmath>

#include <omp.h>

namespace bedlab::lbm {

double SolidNodes::volume(int pid) const {
  double v = 0;
  for (const auto& n : nodes)
    for (int s = 0; s < n.count; ++s)
      if (n.pid[s] == pid) v += n.eps[s];
  return v;
}

double cube_fraction(double dx, double dy, double dz, double r, const SolidMapOptions& opt) {
  constexpr double kHalfDiag = 0.8660254037844386;  // sqrt(3)/2
  const double d2 = dx * dx + dy * dy + dz * dz;
  // Cubes entirely outside / inside first, without the square root (most of a bounding box).
  if (d2 >= (r + kHalfDiag) * (r + kHalfDiag)) return 0;
  if (r > kHalfDiag && d2 <= (r - kHalfDiag) * (r - kHalfDiag)) return 1;
  const double d = std::sqrt(d2);
  if (d >= r + kHalfDiag) return 0;
  if (d <= r - kHalfDiag) return 1;
  if (opt.method == FractionMethod::ClosedForm) {
    double w = d > 1e-12 ? (std::abs(dx) + std::abs(dy) + std::abs(dz)) / d : 1.0;
    // The ramp over a curved surface adds 4 pi r (w/2)^2 / 3 of volume; the shift w^2 / (12 r)
    // of the surface removes it.
    return std::clamp((r - w * w / (12 * r) - d) / w + 0.5, 0.0, 1.0);
  }
  const int s = opt.samples_per_axis;
  const double h = 1.0 / s, r2 = r * r;
  int inside = 0;
  for (int k = 0; k < s; ++k) {
    double pz = dz - 0.5 + (k + 0.5) * h;
    for (int j = 0; j < s; ++j) {
      double py = dy - 0.5 + (j + 0.5) * h;
      double a = py * py + pz * pz;
      for (int i = 0; i < s; ++i) {
        double px = dx - 0.5 + (i + 0.5) * h;
        inside += (px * px + a <= r2);
      }
    }
  }
  return double(inside) / (double(s) * s * s);
}

// Nonzero (cell, eps) of particle p, appended to `out` in (z, y, x) order of its bounding box.
void SolidMapper::particle_entries(const ParticleState& ps, int p, const int n[3], const bool periodic[3],
                      const SolidMapOptions& opt, std::vector<Entry>& out) {
  constexpr double kReach = 0.8660254037844386;
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = int(std::ceil(ps.x[a] - ps.r - kReach - 0.5));
    hi[a] = int(std::floor(ps.x[a] + ps.r + kReach - 0.5));
  }
  for (int k = lo[2]; k <= hi[2]; ++k) {
    int kz = k;
    if (kz < 0 || kz >= n[2]) {
      if (!periodic[2]) continue;
      kz = ((kz % n[2]) + n[2]) % n[2];
    }
    for (int j = lo[1]; j <= hi[1]; ++j) {
      int jy = j;
      if (jy < 0 || jy >= n[1]) {
        if (!periodic[1]) continue;
        jy = ((jy % n[1]) + n[1]) % n[1];
      }
      for (int i = lo[0]; i <= hi[0]; ++i) {
        int ix = i;
        if (ix < 0 || ix >= n[0]) {
          if (!periodic[0]) continue;
          ix = ((ix % n[0]) + n[0]) % n[0];
        }
        double e = cube_fraction(i + 0.5 - ps.x.x, j + 0.5 - ps.x.y, k + 0.5 - ps.x.z, ps.r, opt);
        if (e <= 0) continue;
        out.push_back({(std::size_t(kz) * n[1] + jy) * n[0] + ix, ix, jy, kz, p, float(e)});
      }
    }
  }
}

// Two phases: (1) the fractions of each particle, in parallel over contiguous particle ranges
// (one list per thread); (2) a serial merge of the lists in particle order into nodes. The
// result is the same as a serial pass over the particles, for any thread count.
void SolidMapper::map(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
                      SolidNodes& out) {
  const std::size_t ncell = std::size_t(spec.nx) * spec.ny * spec.nz;
  if (head_.size() != ncell) head_.assign(ncell, -1);
  out.nodes.clear();
  out.dropped_fraction = 0;
  const int n[3] = {spec.nx, spec.ny, spec.nz};
  const bool periodic[3] = {spec.bc[0] == Bc::Periodic, spec.bc[2] == Bc::Periodic, spec.bc[4] == Bc::Periodic};
  const int np = int(parts.size());
  const int nthreads = np >= 64 ? std::max(1, omp_get_max_threads()) : 1;
  if (int(lists_.size()) < nthreads) lists_.resize(nthreads);
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    std::vector<Entry>& list = lists_[t];
    list.clear();
    const int p0 = int((long long)np * t / nt), p1 = int((long long)np * (t + 1) / nt);
    for (int p = p0; p < p1; ++p) particle_entries(parts[p], p, n, periodic, opt, list);
  }
  for (int t = 0; t < nthreads; ++t)
    for (const Entry& en : lists_[t]) {
      std::int32_t h = head_[en.cell];
      if (h < 0) {
        h = std::int32_t(out.nodes.size());
        head_[en.cell] = h;
        SolidNode nd;
        nd.cell = en.cell;
        nd.x = en.x; nd.y = en.y; nd.z = en.z;
        out.nodes.push_back(nd);
      }
      SolidNode& nd = out.nodes[h];
      if (nd.count < kSlots) {
        nd.pid[nd.count] = en.pid;
        nd.eps[nd.count] = en.eps;
        ++nd.count;
      } else {
        int m = 0;
        for (int s = 1; s < kSlots; ++s)
          if (nd.eps[s] < nd.eps[m]) m = s;
        double lost = std::min<double>(en.eps, nd.eps[m]);
        if (en.eps > nd.eps[m]) { nd.pid[m] = en.pid; nd.eps[m] = en.eps; }
        out.dropped_fraction += lost;
      }
    }
  // Nodes in cell order (a scan of head_): the partially-saturated pass then reads and writes the
  // lattice in long contiguous runs, as the fluid sweep does, instead of particle by particle.
  sorted_.clear();
  sorted_.reserve(out.nodes.size());
  for (std::size_t c = 0; c < ncell; ++c)
    if (head_[c] >= 0) {
      sorted_.push_back(out.nodes[std::size_t(head_[c])]);
      head_[c] = -1;
    }
  out.nodes.swap(sorted_);
  const long long nn = (long long)out.nodes.size();
#pragma omp parallel for schedule(static) if (nn >= 65536)
  for (long long k = 0; k < nn; ++k) {
    SolidNode& nd = out.nodes[k];
    double s = 0;
    for (int q = 0; q < nd.count; ++q) s += nd.eps[q];
    if (s > 1)
      for (int q = 0; q < nd.count; ++q) nd.eps[q] = float(nd.eps[q] / s);
  }
}

bool SolidMapper::map_if_moved(const LatticeSpec& spec, const std::vector<ParticleState>& parts,
                               const SolidMapOptions& opt, SolidNodes& out) {
  bool same = mapped_ && parts.size() == last_.size();
  const double lim2 = opt.remap_distance * opt.remap_distance;
  for (std::size_t i = 0; same && i < parts.size(); ++i) {
    const Vec3 d = parts[i].x - last_[i].x;
    same = parts[i].r == last_[i].r && (lim2 > 0 ? dot(d, d) <= lim2 : (d.x == 0 && d.y == 0 && d.z == 0));
  }
  if (same) return false;
  map(spec, parts, opt, out);
  last_ = parts;
  mapped_ = true;
  return true;
}

}  // namespace bedlab::lbm
