// Linked cells + Verlet half list with skin, in cell-sorted order, with per-pair contact history.
//
// On each build the particles are counting-sorted by cell (the axis with the most cells
// slowest, the one with the fewest fastest): `perm[k]` is the particle index of sorted slot k. Pairs are stored in that sorted space (a < b, CSR row a), so a kernel that
// gathers positions/velocities into sorted order walks memory almost sequentially.
// Cutoff of a pair: r_a + r_b + skin. The list stays valid until some particle has moved more
// than skin / 2 since the build (then no pair can have come into contact unseen).
// Contact history (the tangential displacement delta_t per pair) survives rebuilds: it is
// carried over keyed by the pair's global particle ids, so re-sorting never loses it.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "common/vec3.h"
#include "model/particles.h"

namespace bedlab::dem {

// The fused step's rebuild test: the list is stale when some particle moved more than skin/2
// relative to a common shift c (then two particles may have closed the skin between them), or
// more than the skin itself (then it may have reached a wall it was not listed at). Any c will do;
// the midrange of the last step's displacements since the build follows a bed that falls or
// rises as a whole.
struct RebuildTest {
  Vec3 c;
  double lim2, wall2;
  RebuildTest(const Vec3& shift, double skin) : c(shift), lim2(0.25 * skin * skin), wall2(skin * skin) {}
  // |v|^2 with one rounding order (fma(z, z, fma(y, y, x x))) on every path, vectorised or not.
  static double norm2(double x, double y, double z) { return std::fma(z, z, std::fma(y, y, x * x)); }
  // No branch, so that a loop of it vectorises.
  bool stale(double dx, double dy, double dz) const {
    return (norm2(dx - c.x, dy - c.y, dz - c.z) > lim2) | (norm2(dx, dy, dz) > wall2);
  }
  bool stale(const Vec3& d) const { return stale(d.x, d.y, d.z); }
  // Over slots [k0, k1) of flat arrays (slot k's component a at 3 k + a): whether any is stale,
  // with the box of the displacements x - x0 (least and greatest per axis) widened into lo, hi.
  bool any_stale(const double* __restrict x, const double* __restrict x0, int k0, int k1, double lo[3],
                 double hi[3]) const {
    double lx = lo[0], ly = lo[1], lz = lo[2], hx = hi[0], hy = hi[1], hz = hi[2];
    int moved = 0;
#pragma omp simd reduction(min : lx, ly, lz) reduction(max : hx, hy, hz) reduction(| : moved)
    for (int k = k0; k < k1; ++k) {
      const double dx = x[3 * k] - x0[3 * k], dy = x[3 * k + 1] - x0[3 * k + 1], dz = x[3 * k + 2] - x0[3 * k + 2];
      lx = std::min(lx, dx), ly = std::min(ly, dy), lz = std::min(lz, dz);
      hx = std::max(hx, dx), hy = std::max(hy, dy), hz = std::max(hz, dz);
      moved |= static_cast<int>(stale(dx, dy, dz));
    }
    lo[0] = lx, lo[1] = ly, lo[2] = lz, hi[0] = hx, hi[1] = hy, hi[2] = hz;
    return moved != 0;
  }
};

class NeighborList {
 public:
  // box: domain size (origin at 0; particles outside are binned into the edge cells).
  // layer_axis: the axis a bed is layered along (gravity's, 0..2), or -1 (see build_from).
  void configure(const Vec3& box, double skin_m, int layer_axis = -1);
  double skin() const { return skin_; }
  // The box faces are walls: their contacts count in the threads' row chunks (see build).
  void set_walls_in_cost(bool on) { walls_in_cost_ = on; }

  // Never built, particle count changed, or some particle moved > skin/2 since the build.
  bool needs_rebuild(const Particles& p) const;
  // RebuildTest(shift, skin) over particles [0, n) (a decomposed DEM: the owned ones); lo, hi:
  // their least and greatest displacement since the build per axis (for the next shift).
  bool stale_against(const Particles& p, std::size_t n, const Vec3& shift, Vec3& lo, Vec3& hi) const;
  // Sort, bin, find pairs; carry the history of pairs that existed before (by particle id).
  // `threads`: number of row chunks for the kernels (balanced by pair count). Particles from
  // p.n_local on are ghosts (a decomposed DEM): no pair of two ghosts is listed.
  // `extra`: history records (as history_records()) for pairs this list did not hold, e.g.
  // carried by particles that migrated from another rank; the list's own records win.
  void build(const Particles& p, int threads, const std::vector<double>& extra = {});

  std::size_t size() const { return perm.size(); }
  std::size_t pair_count() const { return nbr.size(); }
  long long builds() const { return builds_; }

  // Contact history for a checkpoint: one record (id_lo, id_hi, s_x, s_y, s_z) per pair with a
  // nonzero delta_t, oriented from the lower to the higher particle id, sorted by (id_lo, id_hi).
  // Ids are stored as doubles (exact below 2^53).
  std::vector<double> history_records() const;
  // Positions the list was built at (the rebuild test measures displacements from them).
  const std::vector<Vec3>& build_positions() const { return pos_at_build_; }
  // Checkpoint restore: build the list exactly as build() did at `build_pos` (same pairs, order
  // and chunks) and give its pairs the history in `records` (see history_records()). Throws
  // NumericalError for malformed input (sizes, non-integer or unordered ids).
  void restore(const Particles& p, const std::vector<Vec3>& build_pos, const std::vector<double>& records, int threads);

  std::vector<int> perm;        // sorted slot -> particle index
  std::vector<int> row_start;   // CSR: pairs of row a are [row_start[a], row_start[a+1])
  std::vector<int> nbr;         // partner b (> a) of each pair, sorted space
  std::vector<Vec3> shear;      // delta_t per pair (m), zero when not touching
  std::vector<int> chunk;       // rows of thread t: [chunk[t], chunk[t+1])
  // Several threads: the rows' balancing cost summed up to each row (n + 1 values, see build),
  // from which the contacts move the chunks by the threads' measured speed (chunk_balance.h).
  std::vector<double> cost_prefix;

 private:
  struct HistoryEntry {
    std::int64_t lo, hi;
    Vec3 s;  // oriented lo -> hi
  };
  // History of the current list, sorted by (lo, hi).
  std::vector<HistoryEntry> history_entries() const;
  // Records -> entries (sorted by (lo, hi), validated; see restore).
  static std::vector<HistoryEntry> parse_records(const std::vector<double>& r);
  // carry: the history by the particles' old slots (carry_row; the same particle array as the
  // list swapped into old_*), else from `old` by id (carry_history).
  void build_from(const Particles& p, const std::vector<Vec3>& X, int threads, std::vector<HistoryEntry> old,
                  bool carry = false);
  void carry_history(std::vector<HistoryEntry> old, const std::vector<std::int64_t>& ids);
  // The particle array holds the particles of the last build at the same indices.
  bool same_particles(const Particles& p) const;
  // carry_history's result for row a, by the particles' slots in the list before (old_*,
  // swapped out by build; old_slot_: old slot of each particle index).
  void carry_row(int a);
  std::vector<int> old_perm_, old_row_start_, old_nbr_, old_slot_;
  std::vector<Vec3> old_shear_;
  Vec3 box_;
  double skin_ = 0;
  int layer_axis_ = -1;
  bool walls_in_cost_ = false;
  std::vector<Vec3> pos_at_build_;  // index space
  std::vector<std::int64_t> sorted_ids_;  // particle ids of the sorted slots at the last build
  std::vector<int> cell_start_, cell_of_, count_, touching_, faces_near_;
  std::vector<Vec3> xs_;                 // build scratch: sorted positions and radii
  std::vector<double> rs_;
  std::vector<std::vector<int>> part_;   // build scratch: partners found in each block of rows
  std::vector<std::size_t> part_used_;   // ... how many of part_[t] are
  long long builds_ = 0;
};

// Bins the particles into cells of at least `min_cell` and returns a stable counting sort
// order (used by the neighbour list and by the packing generator's overlap checks).
struct CellGrid {
  int nx = 1, ny = 1, nz = 1;
  double hx = 1, hy = 1, hz = 1;
  void setup(const Vec3& box, double min_cell);
  int cell_index(const Vec3& x, int& ix, int& iy, int& iz) const;
  int count() const { return nx * ny * nz; }
};

}  // namespace bedlab::dem
