#include "dem/neighbor_list.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <tuple>

#include "common/errors.h"
#include "dem/parallel.h"

namespace bedlab::dem {

void CellGrid::setup(const Vec3& box, double min_cell) {
  auto dim = [&](double L, int& n, double& h) {
    n = std::max(1, static_cast<int>(std::floor(L / min_cell)));
    n = std::min(n, 1 << 10);
    h = L / n;
  };
  dim(box.x, nx, hx);
  dim(box.y, ny, hy);
  dim(box.z, nz, hz);
}

int CellGrid::cell_index(const Vec3& x, int& ix, int& iy, int& iz) const {
  auto clampi = [](double v, int n) {  // clamp in double first: casting a huge or NaN value is UB
    if (!(v >= 0)) return 0;
    if (v >= n) return n - 1;
    return static_cast<int>(v);
  };
  ix = clampi(x.x / hx, nx);
  iy = clampi(x.y / hy, ny);
  iz = clampi(x.z / hz, nz);
  return (iz * ny + iy) * nx + ix;  // x fastest: slabs of x-rows, sorted order follows
}

void NeighborList::configure(const Vec3& box, double skin_m, int layer_axis) {
  if (!(skin_m > 0)) throw InputError("run.neighbour_skin_m", "must be > 0 (0 selects 0.15 d)");
  box_ = box;
  layer_axis_ = layer_axis;
  skin_ = skin_m;
  builds_ = 0;
  perm.clear();
  pos_at_build_.clear();
}

bool NeighborList::needs_rebuild(const Particles& p) const {
  const std::size_t n = p.size();
  if (builds_ == 0 || n != pos_at_build_.size()) return true;
  const double lim2 = 0.25 * skin_ * skin_;
  const Vec3* x = p.pos.data();
  const Vec3* x0 = pos_at_build_.data();
  int moved = 0;
#pragma omp parallel for schedule(static) reduction(| : moved) if (parallel(static_cast<long>(n)))
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = x[i] - x0[i];
    moved |= dot(d, d) > lim2 ? 1 : 0;
  }
  return moved != 0;
}

bool NeighborList::stale_against(const Particles& p, std::size_t n, const Vec3& shift, Vec3& lo, Vec3& hi) const {
  lo = {1e300, 1e300, 1e300};
  hi = {-1e300, -1e300, -1e300};
  if (builds_ == 0 || p.size() != pos_at_build_.size()) return true;
  const RebuildTest test(shift, skin_);
  bool stale = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 d = p.pos[i] - pos_at_build_[i];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], d[a]);
      hi[a] = std::max(hi[a], d[a]);
    }
    stale = stale || test.stale(d);
  }
  return stale;
}

bool NeighborList::same_particles(const Particles& p) const {
  const std::size_t n = p.size();
  if (builds_ == 0 || n != sorted_ids_.size() || n != perm.size()) return false;
  for (std::size_t k = 0; k < n; ++k)
    if (p.id[perm[k]] != sorted_ids_[k]) return false;
  return true;
}

void NeighborList::build(const Particles& p, int threads, const std::vector<double>& extra) {
  if (extra.empty() && same_particles(p)) {  // the particle array as at the last build
    std::swap(perm, old_perm_);
    std::swap(row_start, old_row_start_);
    std::swap(nbr, old_nbr_);
    std::swap(shear, old_shear_);
    build_from(p, p.pos, threads, {}, true);
    return;
  }
  std::vector<HistoryEntry> old = history_entries();
  if (!extra.empty()) {  // merge: the list's own entry first, so it wins over a carried one
    std::vector<HistoryEntry> add = parse_records(extra), merged;
    merged.reserve(old.size() + add.size());
    auto less = [](const HistoryEntry& u, const HistoryEntry& v) { return std::tie(u.lo, u.hi) < std::tie(v.lo, v.hi); };
    std::merge(old.begin(), old.end(), add.begin(), add.end(), std::back_inserter(merged), less);
    auto same = [](const HistoryEntry& u, const HistoryEntry& v) { return u.lo == v.lo && u.hi == v.hi; };
    merged.erase(std::unique(merged.begin(), merged.end(), same), merged.end());
    old = std::move(merged);
  }
  build_from(p, p.pos, threads, std::move(old));
}

std::vector<NeighborList::HistoryEntry> NeighborList::parse_records(const std::vector<double>& r) {
  if (r.size() % 5 != 0) throw NumericalError("contact history: " + std::to_string(r.size()) + " values is not a multiple of 5");
  std::vector<HistoryEntry> in;
  in.reserve(r.size() / 5);
  constexpr double kMaxId = 9007199254740992.0;  // 2^53: ids above are not exact as doubles
  for (std::size_t k = 0; k < r.size(); k += 5) {
    const double lo = r[k], hi = r[k + 1];
    if (!(lo >= 0 && hi > lo && hi < kMaxId) || lo != std::floor(lo) || hi != std::floor(hi))
      throw NumericalError("contact history record " + std::to_string(k / 5) + " has bad particle ids");
    HistoryEntry e{static_cast<std::int64_t>(lo), static_cast<std::int64_t>(hi), {r[k + 2], r[k + 3], r[k + 4]}};
    if (!in.empty() && std::tie(in.back().lo, in.back().hi) >= std::tie(e.lo, e.hi))
      throw NumericalError("contact history records are not sorted by particle ids");
    in.push_back(e);
  }
  return in;
}

void NeighborList::restore(const Particles& p, const std::vector<Vec3>& build_pos, const std::vector<double>& r,
                           int threads) {
  if (build_pos.size() != p.size())
    throw NumericalError("neighbour list: " + std::to_string(build_pos.size()) + " build positions for " +
                         std::to_string(p.size()) + " particles");
  build_from(p, build_pos, threads, parse_records(r));
}

void NeighborList::build_from(const Particles& p, const std::vector<Vec3>& X, int threads, std::vector<HistoryEntry> old,
                              bool carry) {
  const int n = static_cast<int>(p.size());
  threads = std::max(1, threads);

  double rmax = 0;
  for (int i = 0; i < n; ++i) rmax = std::max(rmax, p.radius[i]);
  CellGrid g;
  g.setup(box_, 2 * rmax + skin_);
  const int nc = g.count();
  // Sorted order: cells by (slow, mid, fast) axis with the axis of most cells slowest and the
  // one of fewest fastest, except that the layer axis (gravity's: a bed is layered along it,
  // its contacts at the bottom) is not the slowest. A pair's partner b > a then lies at most
  // one slow layer ahead, so the rows of one thread touch few slots of another's; the threads'
  // row chunks are slabs across the bed, alike in contacts; and the fast axis's three cells of
  // the stencil are one contiguous range of slots.
  const int ncell[3] = {g.nx, g.ny, g.nz};
  int ax[3] = {0, 1, 2};  // ax[0] slowest ... ax[2] fastest
  std::stable_sort(ax, ax + 3, [&](int u, int v) { return ncell[u] > ncell[v]; });
  if (layer_axis_ >= 0 && ax[0] == layer_axis_ && ncell[ax[1]] > 1) std::swap(ax[0], ax[1]);
  // When the particle index order follows one axis (a lattice built layer by layer, or a bed
  // settled from it), that axis goes slowest: the threads' slot chunks are then also nearly
  // index ranges, and the per-particle arrays (index space) are written by one thread per
  // cache line. Measure per axis: how often consecutive indices fall on opposite sides of
  // the mean plane (about the two-thread split; the same choice for every thread count).
  if (n > 64) {
    long flips[3] = {0, 0, 0};
    Vec3 mean;
    for (int i = 0; i < n; ++i) mean += X[i];
    mean *= 1.0 / n;
    for (int i = 1; i < n; ++i)
      for (int a = 0; a < 3; ++a) flips[a] += (X[i][a] < mean[a]) != (X[i - 1][a] < mean[a]);
    int best = ax[0];
    for (int a = 0; a < 3; ++a)
      if (ncell[a] > 1 && 4 * flips[a] < flips[best]) best = a;
    if (best != ax[0]) {
      int rest[2], m = 0;
      for (int a = 0; a < 3; ++a)
        if (a != best) rest[m++] = a;
      if (ncell[rest[0]] < ncell[rest[1]]) std::swap(rest[0], rest[1]);
      ax[0] = best;
      ax[1] = rest[0];
      ax[2] = rest[1];
    }
  }
  const int ns = ncell[ax[0]], nm = ncell[ax[1]], nf = ncell[ax[2]];
  auto key_of = [&](const Vec3& x, int c[3]) {
    int i3[3];
    g.cell_index(x, i3[0], i3[1], i3[2]);
    c[0] = i3[ax[0]];
    c[1] = i3[ax[1]];
    c[2] = i3[ax[2]];
    return (c[0] * nm + c[1]) * nf + c[2];
  };

  // One parallel region for the whole build (each fork wakes the other threads): the cells,
  // a stable counting sort by cell (deterministic: ties keep index order), the sorted copies,
  // the pairs, then the rows in order.
  cell_of_.resize(n);
  cell_start_.assign(nc + 1, 0);
  perm.resize(n);
  xs_.resize(n);
  rs_.resize(n);
  const Vec3* xs = xs_.data();
  const double* rs = rs_.data();
  const int n_owned = static_cast<int>(p.n_local);

  // Pairs b > a within r_a + r_b + skin, over the 27-cell stencil walked in slot order (so
  // each row's partners ascend). Rows are split into blocks built in parallel, taken by the
  // threads as they come free (a bed is denser below), and concatenated in order (deterministic).
  constexpr int kBlockRows = 256;
  const int blocks = threads > 1 ? std::max(threads, (n + kBlockRows - 1) / kBlockRows) : 1;
  if (static_cast<int>(part_.size()) < blocks) part_.resize(blocks);
  part_used_.resize(part_.size());
  count_.assign(n + 1, 0);
  touching_.assign(n, 0);
  faces_near_.assign(n, 0);
  row_start.resize(n + 1);
  int* count = count_.data();
  int* touching = touching_.data();
  if (carry) old_slot_.resize(n);
#pragma omp parallel num_threads(threads) if (threads > 1)
  {
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      int cc[3];
      cell_of_[i] = key_of(X[i], cc);
    }
#pragma omp single
    {
      for (int i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
      for (int c = 0; c < nc; ++c) cell_start_[c + 1] += cell_start_[c];
      std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
      for (int i = 0; i < n; ++i) perm[fill[cell_of_[i]]++] = i;
    }
#pragma omp for schedule(static)
    for (int a = 0; a < n; ++a) {
      xs_[a] = X[perm[a]];
      rs_[a] = p.radius[perm[a]];
      if (carry) old_slot_[old_perm_[a]] = a;
    }
#pragma omp for schedule(dynamic, 1)
    for (int t = 0; t < blocks; ++t) {
      const int a0 = static_cast<int>(static_cast<long long>(n) * t / blocks);
      const int a1 = static_cast<int>(static_cast<long long>(n) * (t + 1) / blocks);
      // Each candidate is written and kept by a count (no branch on the distance test).
      std::vector<int>& out = part_[t];
      std::size_t used = 0;
      if (out.size() < static_cast<std::size_t>(a1 - a0) * 8) out.resize(static_cast<std::size_t>(a1 - a0) * 8);
      int c[3];
      for (int a = a0; a < a1; ++a) {
        key_of(xs[a], c);
        const bool ghost_a = perm[a] >= n_owned;  // then only owned partners b
        const Vec3 xa = xs[a];
        const double ra = rs[a];
        int lo[9], hi[9], m = 0;  // the stencil's slot ranges: 3 x 3 rows of 3 fast-axis cells
        std::size_t room = 0;
        for (int cs = std::max(0, c[0] - 1); cs <= std::min(ns - 1, c[0] + 1); ++cs)
          for (int cm = std::max(0, c[1] - 1); cm <= std::min(nm - 1, c[1] + 1); ++cm) {
            const int row = (cs * nm + cm) * nf;
            lo[m] = std::max(a + 1, cell_start_[row + std::max(0, c[2] - 1)]);
            hi[m] = cell_start_[row + std::min(nf - 1, c[2] + 1) + 1];
            room += static_cast<std::size_t>(std::max(0, hi[m] - lo[m]));
            ++m;
          }
        if (used + room > out.size()) out.resize(std::max(2 * out.size(), used + room));
        int* o = out.data() + used;
        int cnt = 0, tch = 0;
        for (int r = 0; r < m; ++r)
          for (int b = lo[r]; b < hi[r]; ++b) {
            const Vec3 d = xa - xs[b];
            const double touch = ra + rs[b];
            const double cut = touch + skin_;
            const double r2 = dot(d, d);
            const bool in = (r2 < cut * cut) & !(ghost_a && perm[b] >= n_owned);
            o[cnt] = b;
            cnt += in;
            tch += in & (r2 < touch * touch);
          }
        touching[a] = tch;
        count[a + 1] = cnt;
        used += static_cast<std::size_t>(cnt);
        if (walls_in_cost_ && threads > 1) {  // (the passes' cost below)
          const double reach = ra + 0.5 * skin_;
          int faces = 0;
          for (int e = 0; e < 3; ++e) faces += (xa[e] < reach) + (xa[e] > box_[e] - reach);
          faces_near_[a] = faces;
        }
      }
      part_used_[t] = used;
    }
#pragma omp single
    {
      row_start[0] = 0;
      for (int a = 0; a < n; ++a) row_start[a + 1] = row_start[a] + count[a + 1];
      nbr.resize(static_cast<std::size_t>(row_start[n]));
      shear.resize(nbr.size());
    }
#pragma omp for schedule(static)
    for (int t = 0; t < blocks; ++t) {  // the blocks' rows in order, their history cleared
      const int a0 = static_cast<int>(static_cast<long long>(n) * t / blocks);
      const int a1 = static_cast<int>(static_cast<long long>(n) * (t + 1) / blocks);
      std::copy(part_[t].begin(), part_[t].begin() + static_cast<std::ptrdiff_t>(part_used_[t]),
                nbr.begin() + row_start[a0]);
      std::fill(shear.begin() + row_start[a0], shear.begin() + row_start[a1], Vec3{});
      if (carry)
        for (int a = a0; a < a1; ++a) carry_row(a);
    }
  }

  // Row chunks for the threads, balanced by a step's cost of each slot as measured on a
  // settling and a settled bed: its row in the pair kernel (a listed pair 1, a touching one 3
  // more, the row 0.25) and its per-particle passes (kicks, drift, rebuild test: 1; walls: 2
  // more for each box face within half a skin). The fused step's passes take the same chunks.
  chunk.assign(threads + 1, n);
  chunk[0] = 0;
  if (threads > 1) {
    std::vector<double>& cum = cost_prefix;
    cum.assign(n + 1, 0.0);
    for (int a = 0; a < n; ++a)
      cum[a + 1] = cum[a] + (row_start[a + 1] - row_start[a]) + 3.0 * touching[a] + 1.25 + 2.0 * faces_near_[a];
    for (int t = 1, a = 0; t < threads; ++t) {
      const double target = cum[n] * t / threads;
      while (a < n && cum[a] < target) ++a;
      chunk[t] = a;
    }
  } else {
    cost_prefix.clear();
  }

  sorted_ids_.resize(n);
  for (int a = 0; a < n; ++a) sorted_ids_[a] = p.id[perm[a]];
  carry_history(std::move(old), sorted_ids_);
  pos_at_build_ = X;
  ++builds_;
}

void NeighborList::carry_row(int a) {
  // As carry_history, with the particles' old slots for their ids: a pair's record is in the old
  // row of its lower old slot, oriented from that slot's particle.
  const int* os = old_slot_.data();
  const int* ostart = old_row_start_.data();
  const int* onbr = old_nbr_.data();
  const int oa = os[perm[a]];
  for (int k = row_start[a]; k < row_start[a + 1]; ++k) {
    const int ob = os[perm[nbr[k]]];
    const int lo = std::min(oa, ob), hi = std::max(oa, ob);
    const int* q = std::lower_bound(onbr + ostart[lo], onbr + ostart[lo + 1], hi);
    if (q == onbr + ostart[lo + 1] || *q != hi) continue;
    const Vec3& s = old_shear_[q - onbr];
    if (s.x == 0 && s.y == 0 && s.z == 0) continue;  // (as history_entries: no record)
    shear[k] = oa < ob ? s : -s;
  }
}

std::vector<NeighborList::HistoryEntry> NeighborList::history_entries() const {
  // Keyed by (lower id, higher id), oriented lower -> higher. The ids are those of the last
  // build (sorted_ids_), so a changed particle array cannot mix pairs up.
  std::vector<HistoryEntry> old;
  const int n_old = static_cast<int>(row_start.size()) - 1;
  for (int a = 0; a < n_old; ++a)
    for (int k = row_start[a]; k < row_start[a + 1]; ++k) {
      const Vec3& s = shear[k];
      if (s.x == 0 && s.y == 0 && s.z == 0) continue;
      const std::int64_t ia = sorted_ids_[a], ib = sorted_ids_[nbr[k]];
      old.push_back(ia < ib ? HistoryEntry{ia, ib, s} : HistoryEntry{ib, ia, -s});
    }
  std::sort(old.begin(), old.end(),
            [](const HistoryEntry& u, const HistoryEntry& v) { return std::tie(u.lo, u.hi) < std::tie(v.lo, v.hi); });
  return old;
}

std::vector<double> NeighborList::history_records() const {
  std::vector<double> out;
  for (const HistoryEntry& e : history_entries()) {
    out.insert(out.end(), {static_cast<double>(e.lo), static_cast<double>(e.hi), e.s.x, e.s.y, e.s.z});
  }
  return out;
}

void NeighborList::carry_history(std::vector<HistoryEntry> old, const std::vector<std::int64_t>& ids) {
  if (old.empty()) return;
  const int n = static_cast<int>(perm.size());
  auto less = [](const HistoryEntry& u, const HistoryEntry& v) { return std::tie(u.lo, u.hi) < std::tie(v.lo, v.hi); };
#pragma omp parallel for schedule(static) if (parallel(n))
  for (int a = 0; a < n; ++a)
    for (int k = row_start[a]; k < row_start[a + 1]; ++k) {
      const std::int64_t ia = ids[a], ib = ids[nbr[k]];
      const HistoryEntry key{std::min(ia, ib), std::max(ia, ib), {}};
      auto it = std::lower_bound(old.begin(), old.end(), key, less);
      if (it != old.end() && it->lo == key.lo && it->hi == key.hi) shear[k] = ia < ib ? it->s : -it->s;
    }
}

}  // namespace bedlab::dem
