// Solid fraction eps_s of each lattice node covered by each particle (Noble & Torczynski 1998
// partially saturated cells). Lattice units throughout: node (i, j, k) is the unit cube centred at
// (i + 1/2, j + 1/2, k + 1/2); positions are X / dx, radii r / dx.
//
// Methods:
//  closed_form - linear in the signed distance to the sphere surface, with the width of the cube
//                projected on the surface normal n:
//                eps = clamp((r - w^2/(12 r) - |x - X|) / w + 1/2, 0, 1),
//                w = |n_x| + |n_y| + |n_z| (a cube cut by a plane; exact for the half-covered cube,
//                linearised elsewhere), with the surface moved in by w^2 / (12 r) so that the ramp
//                over the curved surface keeps the sphere volume (error O(w^4 / r^4) otherwise).
//  sampling    - cubes that may cut the surface (| |x - X| - r | < sqrt(3)/2) are sampled with
//                s^3 sub-cell midpoints (s = samples_per_axis); others are 0 or 1.
// Built row by row (parallel over contiguous row ranges), so the nodes come out in cell order;
// the slots of a node are in particle order (as a serial pass over the particles would give). Several particles may share a node: each node keeps up to kSlots (particle, eps) pairs; a fifth
// particle replaces the smallest if larger (the lost fraction is counted in `dropped_fraction`). If the
// fractions of a node sum above 1 (overlapping particles) they are scaled to sum to 1.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/vec3.h"
#include "lbm/lattice.h"

namespace bedlab::lbm {

struct ParticleState {  // lattice units
  Vec3 x;      // centre, X / dx
  Vec3 v;      // velocity, V dt / dx
  Vec3 w;      // angular velocity, omega dt
  double r = 0;  // radius / dx
};

enum class FractionMethod { ClosedForm, Sampling };

struct SolidMapOptions {
  FractionMethod method = FractionMethod::ClosedForm;
  int samples_per_axis = 4;
  // map_if_moved(): remap only once some centre has moved more than this (lattice units) since the
  // last map, or a radius / the particle count changed. 0 = whenever anything moved (exact).
  double remap_distance = 0;
};

constexpr int kSlots = 4;

// Particle index of a slot, stored in 3 bytes (< 2^24 particles; SolidMapper::map checks).
struct SlotPid {
  std::uint8_t b[3] = {0, 0, 0};
  SlotPid() = default;
  SlotPid(int v) { *this = v; }  // NOLINT: converts like the int it replaces
  SlotPid& operator=(int v) {
    const auto u = std::uint32_t(v);
    b[0] = std::uint8_t(u); b[1] = std::uint8_t(u >> 8); b[2] = std::uint8_t(u >> 16);
    return *this;
  }
  operator int() const { return int(b[0]) | int(b[1]) << 8 | int(b[2]) << 16; }
};

constexpr std::size_t kMaxCells = std::size_t(1) << 29;  // cell index bits of SolidNode
constexpr int kMaxParticles = 1 << 24;                   // SlotPid range

// 32 bytes: cell (29 bits) and slot count (3 bits) in one word, 4 x (3-byte pid), 4 x float eps.
// The node's x, y, z follow from its cell (x fastest, then y, z).
struct SolidNode {
  std::uint32_t cell : 29 = 0;
  std::uint32_t count : 3 = 0;
  SlotPid pid[kSlots];
  float eps[kSlots] = {0, 0, 0, 0};
};
static_assert(sizeof(SolidNode) == 32);

// One particle's run of consecutive nodes along a row, x0 .. x0 + n - 1 (its fractions, after the
// sum > 1 scaling, at chord_eps[eps .. eps + n)).
struct SolidChord {
  std::int32_t pid, x0, n;
  std::uint32_t eps;
};

struct SolidNodes {
  std::vector<SolidNode> nodes;
  // Chords of row r (y + ny z): chords[row_chord[r] .. row_chord[r + 1]), filled by SolidMapper (the
  // fused PSM sweep reads them; empty row_chord: none). Every slot of the row's nodes is in exactly
  // one chord, the chords of a particle are in x order and at every node the chords covering it
  // come in its slot order. A row with nodes but no chords (a fifth particle replaced a slot, or a
  // particle reaches a node twice) is read node by node.
  std::vector<SolidChord> chords;
  std::vector<std::uint32_t> row_chord;
  std::vector<float> chord_eps;
  // Nodes of row r: nodes[row_node[r] .. row_node[r + 1]), in x order, filled by SolidMapper (the
  // fused PSM sweep reads it instead of scanning cell_node; empty: not known).
  std::vector<std::uint32_t> row_node;
  // Node index per cell (-1: fluid), filled by SolidMapper::map (the fused PSM sweep reads it); a
  // hand-built node list may leave it empty (psm_collide then builds one).
  std::vector<std::int32_t> cell_node;
  double dropped_fraction = 0;  // sum of eps lost to the kSlots limit
  std::size_t size() const { return nodes.size(); }
  double volume(int pid) const;  // sum of eps of particle pid (its discretised volume)
};

// Fraction of the unit cube centred at offset (dx, dy, dz) from a sphere of radius r.
double cube_fraction(double dx, double dy, double dz, double r, const SolidMapOptions& opt);

class SolidMapper {
 public:
  // Rebuilds `out` for the particles on a lattice with the given spec (periodic axes wrap).
  void map(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
           SolidNodes& out);
  // Incremental map(): rebuilds only the rows that a particle whose centre or radius changed since
  // this mapper's last map()/remap() covers (before or now); the other rows are copied from `out`,
  // which must be the list that call wrote. The result equals map() exactly (any row's nodes follow
  // from the particles binned to it, in particle order). Falls back to map() after a change of the
  // particle count, lattice or options.
  void remap(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
             SolidNodes& out);
  // remap() only when the particles moved (see SolidMapOptions::remap_distance); returns whether it did.
  bool map_if_moved(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
                    SolidNodes& out);
  const std::vector<ParticleState>& last_mapped() const { return last_; }

 private:
  std::vector<ParticleState> last_;  // the particles of the last map_if_moved() that mapped
  bool mapped_ = false;
  // Row bins: every (particle, unwrapped y, unwrapped z) whose bounding box reaches row (y, z),
  // counting-sorted by row (particle order kept inside a row).
  struct RowEntry {
    std::int32_t pid, j, k;
  };
  std::vector<std::size_t> row_start_;
  std::vector<RowEntry> row_entries_;
  std::vector<std::size_t> slab_start_, slab_cursor_;  // the first sort, by z slab
  std::vector<RowEntry> slab_entries_;
  struct ThreadOut {
    std::vector<SolidNode> nodes;
    std::vector<SolidChord> chords;
    std::vector<float> chord_eps;
    double dropped = 0;
  };
  std::vector<ThreadOut> thread_out_;
  std::size_t last_size_[3] = {0, 0, 0};  // nodes, chords, chord fractions of the last build
  // State of the last map()/remap() for remap(): its particles, lattice and options, the first node
  // of each row (nrow + 1) and each row's dropped fraction; the previous node list while a remap runs.
  void build(const LatticeSpec& spec, const std::vector<ParticleState>& parts, const SolidMapOptions& opt,
             SolidNodes& out, const std::vector<char>* dirty);
  void join_chords(int used, std::size_t nrow, SolidNodes& out);
  std::vector<ParticleState> prev_parts_;
  int prev_n_[3] = {0, 0, 0};
  SolidMapOptions prev_opt_;
  bool have_prev_ = false;
  std::vector<std::size_t> row_node_, old_row_node_, row_chord_, old_row_chord_;
  std::vector<double> row_dropped_;
  std::vector<SolidNode> prev_nodes_;
  std::vector<SolidChord> prev_chords_;
  std::vector<float> prev_chord_eps_;
  std::vector<char> dirty_;
};

}  // namespace bedlab::lbm
