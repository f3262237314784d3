// Particle -> node solid fractions (see solid_map.h for the formulas).
#include "lbm/solid_map.h"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include "common/errors.h"
#include "lbm/solid_fraction_kernels.h"

namespace bedlab::lbm {

double SolidNodes::volume(int pid) const {
  double v = 0;
  for (const auto& n : nodes)
    for (int s = 0; s < n.count; ++s)
      if (n.pid[s] == pid) v += n.eps[s];
  return v;
}

using namespace solid_kernels;

double cube_fraction(double dx, double dy, double dz, double r, const SolidMapOptions& opt) {
  const double e = cube_fraction_closed(dx, dy, dz, r, opt.method == FractionMethod::ClosedForm);
  if (e >= 0) return e;
  const int s = opt.samples_per_axis;
  double a[16 * 16];
  sample_plane(dy, dz, s, a);
  return sampled_fraction(sample_count(dx, a, s, r * r), s);
}

namespace {

constexpr double kReach = 0.8660254037844386;  // sqrt(3)/2: a cube centre this far outside can still be cut

// Bounding box [lo, hi] (unwrapped node indices) of the cubes particle ps may cut.
inline void bbox(const ParticleState& ps, int lo[3], int hi[3]) {
  for (int a = 0; a < 3; ++a) {
    lo[a] = int(std::ceil(ps.x[a] - ps.r - kReach - 0.5));
    hi[a] = int(std::floor(ps.x[a] + ps.r + kReach - 0.5));
  }
}

// Unwrapped index v on an axis of n nodes -> node index, or -1 off a non-periodic axis.
inline int wrap_index(int v, int n, bool periodic) {
  if (v >= 0 && v < n) return v;
  if (!periodic) return -1;
  return ((v % n) + n) % n;
}

// Slots of one row's nodes while the row is built, the kSlots rule of solid_map.h (plain arrays: the
// packed SolidNode's bitfield and 3-byte stores, read back by a 32-byte copy, stalled on store
// forwarding).
struct RowSlots {
  std::vector<std::uint8_t> count;  // per x
  std::vector<std::int32_t> pid;    // x * kSlots + slot
  std::vector<float> eps;
  explicit RowSlots(int nx) : count(std::size_t(nx), 0), pid(std::size_t(nx) * kSlots), eps(std::size_t(nx) * kSlots) {}
  // Returns the slot p took, or -1 when the node was full (a slot replaced or p dropped).
  int add(int x, int p, float e, double& dropped) {
    std::uint8_t& c = count[std::size_t(x)];
    std::int32_t* pp = pid.data() + std::size_t(x) * kSlots;
    float* ee = eps.data() + std::size_t(x) * kSlots;
    if (c < kSlots) {
      pp[c] = p;
      ee[c] = e;
      return c++;
    }
    int m = 0;
    for (int s = 1; s < kSlots; ++s)
      if (ee[s] < ee[m]) m = s;
    dropped += std::min<double>(e, ee[m]);
    if (e > ee[m]) { pp[m] = p; ee[m] = e; }
    return -1;
  }
  // Node x into the list (cell c), fractions scaled to sum 1 if they sum above 1 (also kept here
  // for the chords).
  void emit(int x, std::uint32_t c, std::vector<SolidNode>& out) {
    const int k = count[std::size_t(x)];
    const std::int32_t* pp = pid.data() + std::size_t(x) * kSlots;
    float* ee = eps.data() + std::size_t(x) * kSlots;
    SolidNode& o = out.emplace_back();
    o.cell = c;
    o.count = std::uint32_t(k);
    double sum = 0;
    for (int q = 0; q < k; ++q) sum += ee[q];
    for (int q = 0; q < k; ++q) {
      o.pid[q] = pp[q];
      o.eps[q] = sum > 1 ? float(ee[q] / sum) : ee[q];
      ee[q] = o.eps[q];
    }
  }
  // Slot of particle p at node x, or -1.
  int find(int x, int p) const {
    const std::int32_t* pp = pid.data() + std::size_t(x) * kSlots;
    for (int s = 0; s < int(count[std::size_t(x)]); ++s)
      if (pp[s] == p) return s;
    return -1;
  }
  void clear(int x0, int x1) { std::fill(count.begin() + x0, count.begin() + x1 + 1, std::uint8_t(0)); }
};

// A row entry's candidate nodes i0 .. i1 (unwrapped), its y / z offsets from the centre, and where
// its closed-form fractions start in the row's buffer.
struct Cand {
  std::int32_t pid, i0, i1;
  double dy, dz;
  std::size_t f;
};

// A row entry's nodes with a slot: unwrapped x range ia .. ib (ib < ia: none).
struct EntryRun {
  std::int32_t pid, ia, ib;
};

// The row's chords (SolidNodes::chords) from its entries' runs, after the nodes were emitted (their
// fractions scaled): a run splits where the node index is not consecutive or the particle has no
// slot (a periodic seam, a gap), and a particle's pieces are put in x order.
void emit_chords(const std::vector<EntryRun>& runs, const RowSlots& row, int nx, bool periodic,
                 std::vector<SolidChord>& chords, std::vector<float>& eps) {
  for (const EntryRun& ru : runs) {
    const std::size_t first = chords.size();
    SolidChord cur{ru.pid, -2, 0, 0};
    for (int i = ru.ia; i <= ru.ib; ++i) {
      const int ix = wrap_index(i, nx, periodic);
      const int s = ix < 0 ? -1 : row.find(ix, ru.pid);
      if (s < 0) continue;
      if (ix != cur.x0 + cur.n) {  // a new piece
        if (cur.n > 0) chords.push_back(cur);
        cur = {ru.pid, ix, 0, std::uint32_t(eps.size())};
      }
      eps.push_back(row.eps[std::size_t(ix) * kSlots + std::size_t(s)]);
      ++cur.n;
    }
    if (cur.n > 0) chords.push_back(cur);
    if (chords.size() - first > 1)
      std::sort(chords.begin() + std::ptrdiff_t(first), chords.end(),
                [](const SolidChord& a, const SolidChord& b) { return a.x0 < b.x0; });
  }
}

}  // namespace

// (1) bin (particle, y, z) by row (serial counting sort, particle order); (2) per row, the
// fractions of its particles into a row of slots, emitted in x order (parallel over contiguous row
// ranges, one list per thread); (3) the lists concatenated in thread order -> cell order, and the
// per-cell node index. The result is the same for any thread count.
void SolidMapper::map(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
                      SolidNodes& out) {
  build(spec, parts, opt, out, nullptr);
}

// Rows touched by a particle: the rows of its bounding box (wrapped as in the bins).
static void mark_rows(const ParticleState& ps, const int n[3], const bool periodic[3], std::vector<char>& dirty) {
  int lo[3], hi[3];
  bbox(ps, lo, hi);
  for (int k = lo[2]; k <= hi[2]; ++k) {
    const int kz = wrap_index(k, n[2], periodic[2]);
    if (kz < 0) continue;
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const int jy = wrap_index(j, n[1], periodic[1]);
      if (jy >= 0) dirty[std::size_t(kz) * n[1] + jy] = 1;
    }
  }
}

void SolidMapper::remap(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
                        SolidNodes& out) {
  const int n[3] = {spec.nx, spec.ny, spec.nz};
  const std::size_t ncell = std::size_t(spec.nx) * spec.ny * spec.nz;
  const bool same_setup = have_prev_ && prev_parts_.size() == parts.size() && n[0] == prev_n_[0] &&
                          n[1] == prev_n_[1] && n[2] == prev_n_[2] && opt.method == prev_opt_.method &&
                          opt.samples_per_axis == prev_opt_.samples_per_axis && out.cell_node.size() == ncell &&
                          out.nodes.size() == row_node_.back() && out.chords.size() == row_chord_.back();
  if (!same_setup) {
    map(spec, parts, opt, out);
    return;
  }
  const bool periodic[3] = {spec.bc[0] == Bc::Periodic, spec.bc[2] == Bc::Periodic, spec.bc[4] == Bc::Periodic};
  dirty_.assign(std::size_t(n[1]) * n[2], 0);
  bool any = false;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const ParticleState &a = parts[i], &b = prev_parts_[i];
    if (a.x.x == b.x.x && a.x.y == b.x.y && a.x.z == b.x.z && a.r == b.r) continue;
    mark_rows(b, n, periodic, dirty_);
    mark_rows(a, n, periodic, dirty_);
    any = true;
  }
  if (!any) return;
  prev_nodes_.swap(out.nodes);
  prev_chords_.swap(out.chords);
  prev_chord_eps_.swap(out.chord_eps);
  build(spec, parts, opt, out, &dirty_);
}

void SolidMapper::build(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
                        SolidNodes& out, const std::vector<char>* dirty) {
  const int n[3] = {spec.nx, spec.ny, spec.nz};
  const std::size_t ncell = std::size_t(spec.nx) * spec.ny * spec.nz;
  const std::size_t nrow = std::size_t(spec.ny) * spec.nz;
  const bool periodic[3] = {spec.bc[0] == Bc::Periodic, spec.bc[2] == Bc::Periodic, spec.bc[4] == Bc::Periodic};
  const int np = int(parts.size());
  const bool closed = opt.method == FractionMethod::ClosedForm;
  if (ncell > kMaxCells) throw InputError("gas.lbm", "solid map: at most 2^29 lattice cells");
  if (np > kMaxParticles) throw InputError("particles", "solid map: at most 2^24 particles");
  // (1) Two stable counting sorts, by z slab and then by y row inside each slab (parallel over the
  // slabs): the scattered writes of each stay within a few streams or one slab's entries in cache
  // (particles come in any spatial order), and the rows come out in particle order as one sort by
  // row would give.
  const int nthreads = np >= 64 ? std::max(1, omp_get_max_threads()) : 1;
  slab_start_.assign(std::size_t(n[2]) + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1) {
      for (int k = 0; k < n[2]; ++k) slab_start_[std::size_t(k) + 1] += slab_start_[std::size_t(k)];
      slab_entries_.resize(slab_start_[std::size_t(n[2])]);
      slab_cursor_.assign(slab_start_.begin(), slab_start_.end() - 1);
    }
    for (int p = 0; p < np; ++p) {
      int lo[3], hi[3];
      bbox(parts[p], lo, hi);
      // The j of the bounding box on the lattice (all of them on a periodic axis).
      const int j0 = periodic[1] ? lo[1] : std::max(lo[1], 0), j1 = periodic[1] ? hi[1] : std::min(hi[1], n[1] - 1);
      if (j1 < j0) continue;
      for (int k = lo[2]; k <= hi[2]; ++k) {
        const int kz = wrap_index(k, n[2], periodic[2]);
        if (kz < 0) continue;
        std::size_t& c = pass == 0 ? slab_start_[std::size_t(kz) + 1] : slab_cursor_[std::size_t(kz)];
        if (pass == 1)
          for (int j = j0; j <= j1; ++j) slab_entries_[c + std::size_t(j - j0)] = {p, j, k};
        c += std::size_t(j1 - j0 + 1);
      }
    }
  }
  row_entries_.resize(slab_start_[std::size_t(n[2])]);
  row_start_.resize(nrow + 1);
  row_start_[nrow] = slab_start_[std::size_t(n[2])];
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
  {
    std::vector<std::size_t> pos(std::size_t(n[1]) + 1);
#pragma omp for schedule(static)
    for (int kz = 0; kz < n[2]; ++kz) {
      std::fill(pos.begin(), pos.end(), 0);
      const std::size_t q0 = slab_start_[std::size_t(kz)], q1 = slab_start_[std::size_t(kz) + 1];
      for (std::size_t q = q0; q < q1; ++q) ++pos[std::size_t(wrap_index(slab_entries_[q].j, n[1], periodic[1])) + 1];
      pos[0] = q0;
      for (int j = 0; j < n[1]; ++j) pos[std::size_t(j) + 1] += pos[std::size_t(j)];
      std::copy(pos.begin(), pos.end() - 1, row_start_.begin() + std::ptrdiff_t(std::size_t(kz) * std::size_t(n[1])));
      for (std::size_t q = q0; q < q1; ++q) {
        const RowEntry& en = slab_entries_[q];
        row_entries_[pos[std::size_t(wrap_index(en.j, n[1], periodic[1]))]++] = en;
      }
    }
  }
  // (2)
  if (int(thread_out_.size()) < nthreads) thread_out_.resize(nthreads);
  if (out.cell_node.size() != ncell) out.cell_node.assign(ncell, -1);
  std::int32_t* cn = out.cell_node.data();
  old_row_node_.swap(row_node_);
  row_node_.resize(nrow + 1);
  old_row_chord_.swap(row_chord_);
  row_chord_.resize(nrow + 1);
  row_dropped_.resize(nrow);
  const char* dirt = dirty ? dirty->data() : nullptr;
  int used = 1;  // threads the region really got
#pragma omp parallel num_threads(nthreads) if (nthreads > 1)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    if (t == 0) used = nt;
    ThreadOut& to = thread_out_[t];
    to.nodes.clear();
    to.chords.clear();
    to.chord_eps.clear();
    to.dropped = 0;
    // Capacity for this thread's share of the last list (thread 0's list becomes the whole list in
    // (3)), so that no step reallocates (and page-faults) the large arrays.
    auto room = [&](auto& v, std::size_t last) {
      const std::size_t want = (t == 0 ? last : last / std::size_t(nt)) + last / 16 + 1024;
      if (v.capacity() < want) v.reserve(want);
    };
    room(to.nodes, last_size_[0]);
    room(to.chords, last_size_[1]);
    room(to.chord_eps, last_size_[2]);
    RowSlots row(n[0]);
    std::vector<EntryRun> runs;  // this row's entries, for its chords
    std::vector<double> chord;  // closed-form fractions of the row's chords (Cand::f on)
    std::vector<double> plane;  // sampling: each entry's sample_plane() values (s^2 per entry)
    const int ss = opt.samples_per_axis * opt.samples_per_axis;
    std::vector<Cand> cands;    // the row's entries with candidate nodes
    const std::size_t r0 = nrow * t / nt, r1 = nrow * (t + 1) / nt;
    for (std::size_t r = r0; r < r1; ++r) {
      const std::size_t rb = r * std::size_t(n[0]);
      std::fill(cn + rb, cn + rb + n[0], -1);  // this thread's rows: fluid unless a node follows
      row_node_[r] = to.nodes.size();  // in this thread's list, shifted in (3)
      row_chord_[r] = to.chords.size();
      if (dirt && !dirt[r]) {  // untouched: the previous nodes and chords of the row
        for (std::size_t q = old_row_node_[r]; q < old_row_node_[r + 1]; ++q) {
          cn[prev_nodes_[q].cell] = std::int32_t(to.nodes.size());
          to.nodes.push_back(prev_nodes_[q]);
        }
        for (std::size_t q = old_row_chord_[r]; q < old_row_chord_[r + 1]; ++q) {
          SolidChord ch = prev_chords_[q];
          const auto e0 = prev_chord_eps_.begin() + std::ptrdiff_t(ch.eps);
          ch.eps = std::uint32_t(to.chord_eps.size());
          to.chord_eps.insert(to.chord_eps.end(), e0, e0 + ch.n);
          to.chords.push_back(ch);
        }
        to.dropped += row_dropped_[r];
        continue;
      }
      double rd = 0;  // this row's dropped fraction
      const std::size_t e0 = row_start_[r], e1 = row_start_[r + 1];
      if (e0 == e1) {
        row_dropped_[r] = 0;
        continue;
      }
      int xmin = n[0], xmax = -1;
      bool plain = true;  // the row can be read as chords (SolidNodes::chords)
      runs.clear();
      // Pass 1: every entry's candidate x range and (closed form) its fractions, all before the
      // slots: the vector work of the entries is independent, so its divisions overlap instead of
      // each entry's slot loop waiting on its own.
      cands.clear();
      std::size_t nf = 0;
      for (std::size_t q = e0; q < e1; ++q) {
        const RowEntry& en = row_entries_[q];
        if (q > e0 && row_entries_[q - 1].pid == en.pid) plain = false;  // a particle twice in the row
        const ParticleState& ps = parts[en.pid];
        const double dy = en.j + 0.5 - ps.x.y, dz = en.k + 0.5 - ps.x.z;
        // Cubes with (dx^2 + dy^2 + dz^2) >= (r + sqrt(3)/2)^2 have eps = 0: x range of the rest
        // (one node of slack each side), inside the bounding box.
        const double R2 = (ps.r + kReach) * (ps.r + kReach) - dy * dy - dz * dz;
        if (R2 <= 0) continue;
        const double h = std::sqrt(R2);
        int lo[3], hi[3];
        bbox(ps, lo, hi);
        const int i0 = std::max(lo[0], int(std::ceil(ps.x.x - h - 0.5)) - 1);
        const int i1 = std::min(hi[0], int(std::floor(ps.x.x + h - 0.5)) + 1);
        if (i1 < i0) continue;
        if (i1 - i0 >= n[0]) plain = false;  // wraps onto its own nodes
        cands.push_back({en.pid, i0, i1, dy, dz, nf});
        nf += std::size_t(i1 - i0 + 1);
      }
      if (!closed) {
        if (plane.size() < cands.size() * std::size_t(ss)) plane.resize(cands.size() * std::size_t(ss));
        for (std::size_t q = 0; q < cands.size(); ++q)
          sample_plane(cands[q].dy, cands[q].dz, opt.samples_per_axis, plane.data() + q * std::size_t(ss));
      }
      if (chord.size() < nf) chord.resize(nf);
      for (const Cand& cd : cands) {  // closed form: the fractions; sampling: the classes
        const ParticleState& ps = parts[cd.pid];
        if (closed) chord_fractions(cd.i0, ps.x.x, cd.dy, cd.dz, ps.r, cd.i1 - cd.i0 + 1, chord.data() + cd.f);
        else chord_fractions<true>(cd.i0, ps.x.x, cd.dy, cd.dz, ps.r, cd.i1 - cd.i0 + 1, chord.data() + cd.f);
      }
      // Pass 2: the slots, entry by entry (particle order).
      for (const Cand& cd : cands) {
        const ParticleState& ps = parts[cd.pid];
        const double* pl = closed ? nullptr : plane.data() + std::size_t(&cd - cands.data()) * std::size_t(ss);
        const double r2 = ps.r * ps.r;
        EntryRun ru{cd.pid, cd.i1 + 1, cd.i0 - 1};
        for (int i = cd.i0; i <= cd.i1; ++i) {
          const int ix = wrap_index(i, n[0], periodic[0]);
          if (ix < 0) continue;
          double e = chord[cd.f + std::size_t(i - cd.i0)];
          if (e < 0) e = sampled_fraction(sample_count(i + 0.5 - ps.x.x, pl, opt.samples_per_axis, r2), opt.samples_per_axis);
          if (e <= 0) continue;
          if (row.add(ix, cd.pid, float(e), rd) < 0) plain = false;
          ru.ia = std::min(ru.ia, i);
          ru.ib = i;
          xmin = std::min(xmin, ix);
          xmax = std::max(xmax, ix);
        }
        if (ru.ia <= ru.ib) runs.push_back(ru);
      }
      for (int x = xmin; x <= xmax; ++x) {
        if (row.count[std::size_t(x)] == 0) continue;
        cn[rb + std::size_t(x)] = std::int32_t(to.nodes.size());  // index in this thread's list, shifted in (3)
        row.emit(x, std::uint32_t(rb + std::size_t(x)), to.nodes);
      }
      if (plain) emit_chords(runs, row, n[0], periodic[0], to.chords, to.chord_eps);
      if (xmax >= xmin) row.clear(xmin, xmax);
      row_dropped_[r] = rd;
      to.dropped += rd;
    }
  }
  // (3) thread 0's list becomes the node list (no copy), the others are appended; their cells'
  // node indices shift by the nodes before them.
  std::vector<std::size_t> off(std::size_t(used) + 1, 0);
  out.dropped_fraction = 0;
  for (int t = 0; t < used; ++t) {
    off[t + 1] = off[t] + thread_out_[t].nodes.size();
    out.dropped_fraction += thread_out_[t].dropped;
  }
  out.nodes.swap(thread_out_[0].nodes);
  out.nodes.resize(off[used]);
#pragma omp parallel for schedule(static, 1) num_threads(used) if (used > 1)
  for (int t = 1; t < used; ++t) {
    const std::vector<SolidNode>& src = thread_out_[t].nodes;
    std::copy(src.begin(), src.end(), out.nodes.begin() + std::ptrdiff_t(off[t]));
    const std::int32_t shift = std::int32_t(off[t]);
    const std::size_t c0 = nrow * t / used * std::size_t(n[0]), c1 = nrow * (t + 1) / used * std::size_t(n[0]);
    for (std::size_t c = c0; c < c1; ++c) cn[c] += cn[c] >= 0 ? shift : 0;
  }
  for (int t = 1; t < used; ++t)
    for (std::size_t r = nrow * t / used; r < nrow * (t + 1) / used; ++r) row_node_[r] += off[t];
  row_node_[nrow] = off[used];
  out.row_node.assign(row_node_.begin(), row_node_.end());
  join_chords(used, nrow, out);
  last_size_[0] = out.nodes.size();
  last_size_[1] = out.chords.size();
  last_size_[2] = out.chord_eps.size();
  prev_parts_ = parts;
  prev_n_[0] = n[0]; prev_n_[1] = n[1]; prev_n_[2] = n[2];
  prev_opt_ = opt;
  have_prev_ = true;
}

// (3) for the chords: thread 0's lists become the chord lists, the others are appended (their
// fraction offsets shift by the fractions before them), the per-row first chord likewise.
void SolidMapper::join_chords(int used, std::size_t nrow, SolidNodes& out) {
  std::vector<std::size_t> co(std::size_t(used) + 1, 0), eo(std::size_t(used) + 1, 0);
  for (int t = 0; t < used; ++t) {
    co[t + 1] = co[t] + thread_out_[t].chords.size();
    eo[t + 1] = eo[t] + thread_out_[t].chord_eps.size();
  }
  out.chords.swap(thread_out_[0].chords);
  out.chords.resize(co[used]);
  out.chord_eps.swap(thread_out_[0].chord_eps);
  out.chord_eps.resize(eo[used]);
  for (int t = 1; t < used; ++t) {
    const ThreadOut& to = thread_out_[t];
    for (std::size_t q = 0; q < to.chords.size(); ++q) {
      SolidChord ch = to.chords[q];
      ch.eps += std::uint32_t(eo[t]);
      out.chords[co[t] + q] = ch;
    }
    std::copy(to.chord_eps.begin(), to.chord_eps.end(), out.chord_eps.begin() + std::ptrdiff_t(eo[t]));
    for (std::size_t r = nrow * t / used; r < nrow * (t + 1) / used; ++r) row_chord_[r] += co[t];
  }
  row_chord_[nrow] = co[used];
  out.row_chord.assign(row_chord_.begin(), row_chord_.end());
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
  remap(spec, parts, opt, out);
  last_ = parts;
  mapped_ = true;
  return true;
}

}  // namespace bedlab::lbm
