// GasSolver on a block of a decomposed lattice (behaviour in decomposed_gas_solver.h).
#include "lbm/decomposed_gas_solver.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "lbm/block_halo.h"
#include "parallel/comm.h"

namespace bedlab::lbm {
namespace {

template <class T>
class DecomposedGasSolverT final : public GasSolver {
 public:
  DecomposedGasSolverT(const LatticeSpec& g, const BlockDecomposition& d, const SolidMapOptions& fr,
                       const PsmOptions& psm, bool split)
      : gspec_(g), dec_(d), grid_(make_grid(g, d)), lat_(local_spec(g)), fraction_(fr), psm_(psm) {
    lat_.fill_equilibrium(0, {});
    if (split) split_.emplace(g.ny);
    plan_sweep();
    for (int a = 0; a < 3; ++a) stats_.grid[a] = d.dims[a];
  }

  void advance(const std::vector<ParticleState>& parts, const Vec3& u_in, std::vector<Vec3>& force,
               std::vector<Vec3>& torque) override {
    lat_.set_inlet_velocity(u_in);
    map(parts);
    lat_.stream_collide();
    psm_collide(lat_, nodes_, pparts_, psm_, fl_, tl_);  // the sweep posts the halo (plan_sweep)
    lat_.finish_step();
    fold(parts.size(), force, torque);  // while the halo is in flight
    complete_halo();
    if (split_ && split_->step()) transfer_split();  // ghosts included, as on the whole lattice
  }
  void probe_forces(const std::vector<ParticleState>& parts, const Vec3& u_in, std::vector<Vec3>& force,
                    std::vector<Vec3>& torque) override {
    lat_.set_inlet_velocity(u_in);
    map(parts);
    psm_collide(lat_, nodes_, pparts_, psm_, fl_, tl_);
    fold(parts.size(), force, torque);
  }
  Vec3 mean_velocity() const override {
    double u[3] = {0, 0, 0};
    for_owned([&](int x, int y, int z) {
      Moments<double> m = lat_.macroscopic(x, y, z);
      u[0] += m.ux; u[1] += m.uy; u[2] += m.uz;
    });
    parallel::allreduce_sum(u, 3);
    const double n = double(gspec_.nx) * gspec_.ny * gspec_.nz;
    return {u[0] / n, u[1] / n, u[2] / n};
  }
  double max_speed(std::size_t* where) const override {
    auto speed2 = [this](std::size_t c) { return lat_.momentum2(c); };  // as Lattice::max_speed
    double m2 = 0;
    for_owned([&](int x, int y, int z) { m2 = std::max(m2, speed2(lat_.cell(x, y, z))); });
    int owner = 0;
    parallel::allreduce_max_loc(m2, owner);
    if (where) {
      double c = 0;
      if (parallel::rank() == owner) {
        bool found = false;
        for_owned([&](int x, int y, int z) {
          if (found || speed2(lat_.cell(x, y, z)) < m2) return;
          found = true;
          c = double(global_cell(x, y, z));
        });
      }
      parallel::broadcast(&c, 1, owner);
      *where = std::size_t(c);
    }
    return std::sqrt(m2);
  }
  long long steps_done() const override { return lat_.steps_done(); }
  Moments<double> macroscopic(int x, int y, int z) const override {
    std::array<int, 3> c{};
    const int v[3] = {x, y, z};
    for (int a = 0; a < 3; ++a)
      while (c[a] + 1 < dec_.dims[a] && v[a] >= dec_.lo(a, c[a] + 1)) ++c[a];
    const int owner = parallel::rank_of(dec_.dims, c);
    double m[4] = {0, 0, 0, 0};
    if (owner == parallel::rank()) {
      Moments<double> q = lat_.macroscopic(x - org_[0], y - org_[1], z - org_[2]);
      m[0] = q.drho; m[1] = q.ux; m[2] = q.uy; m[3] = q.uz;
    }
    parallel::broadcast(m, 4, owner);
    return {m[0], m[1], m[2], m[3]};
  }
  void sample(const std::vector<NodeIndex>& at, std::vector<Moments<double>>& out) const override {
    std::vector<double> v(4 * at.size(), 0.0);
    for (std::size_t k = 0; k < at.size(); ++k) {
      const int x = at[k].x - org_[0], y = at[k].y - org_[1], z = at[k].z - org_[2];
      if (!owned(x, y, z)) continue;
      Moments<double> q = lat_.macroscopic(x, y, z);
      v[4 * k] = q.drho; v[4 * k + 1] = q.ux; v[4 * k + 2] = q.uy; v[4 * k + 3] = q.uz;
    }
    parallel::allreduce_sum(v.data(), v.size());  // one owner per node: the sum is that value
    out.resize(at.size());
    for (std::size_t k = 0; k < at.size(); ++k) out[k] = {v[4 * k], v[4 * k + 1], v[4 * k + 2], v[4 * k + 3]};
  }
  SolidSums solid_sums(Weighting w) const override {
    double s[3] = {double(nodes_.size()), 0, 0};
    for (const SolidNode& nd : nodes_.nodes)
      for (int q = 0; q < nd.count; ++q) {
        s[1] += nd.eps[q];
        s[2] += psm_weight(nd.eps[q], gspec_.tau, w);
      }
    parallel::allreduce_sum(s, 3);
    return {s[0], s[1], s[2]};
  }
  void plane_solid_fraction(int kz, int y0, std::vector<float>& sf) const override {
    const int gnx = gspec_.nx;
    std::vector<float> mine(std::size_t(gnx) * std::size_t(gspec_.ny - y0), 0.f);
    const std::size_t n0 = std::size_t(lat_.nx()), n1 = std::size_t(lat_.ny());
    for (const SolidNode& nd : nodes_.nodes) {
      const std::size_t c = nd.cell;
      const int x = int(c % n0) + org_[0], y = int(c / n0 % n1) + org_[1], z = int(c / (n0 * n1)) + org_[2];
      if (z != kz || y < y0) continue;
      for (int q = 0; q < int(nd.count); ++q) mine[std::size_t(y - y0) * gnx + x] += nd.eps[q];
    }
    std::vector<double> v(mine.begin(), mine.end());
    parallel::allreduce_sum(v.data(), v.size());  // one owner per node
    sf.assign(v.begin(), v.end());
  }
  const SolidNodes& solids() const override { return nodes_; }
  long long map_count() const override { return maps_; }
  const LatticeSpec& spec() const override { return gspec_; }
  void export_state(std::vector<double>& g, long long& steps) const override {
    steps = lat_.steps_done();
    std::vector<double> mine;
    mine.reserve(std::size_t(Q) * own_[0] * own_[1] * own_[2]);
    for (int i = 0; i < Q; ++i) {
      const T* p = lat_.post(i);
      for_owned([&](int x, int y, int z) { mine.push_back(double(p[lat_.cell(x, y, z)])); });
    }
    std::vector<double> all;
    std::vector<long long> counts;
    parallel::gather_to_root(mine, all, counts);
    g.clear();
    if (!parallel::is_root()) return;
    const std::size_t gc = std::size_t(gspec_.nx) * gspec_.ny * gspec_.nz;
    g.assign(std::size_t(Q) * gc, 0.0);
    std::size_t k = 0;
    for (int r = 0; r < parallel::size(); ++r) {
      const std::array<int, 3> c = coords_of(r);
      int lo[3], n[3];
      for (int a = 0; a < 3; ++a) { lo[a] = dec_.lo(a, c[a]); n[a] = dec_.count(a, c[a]); }
      for (int i = 0; i < Q; ++i)
        for (int z = 0; z < n[2]; ++z)
          for (int y = 0; y < n[1]; ++y)
            for (int x = 0; x < n[0]; ++x)
              g[std::size_t(i) * gc + (std::size_t(z + lo[2]) * gspec_.ny + std::size_t(y + lo[1])) * gspec_.nx +
                std::size_t(x + lo[0])] = all[k++];
    }
  }
  void import_state(const std::vector<double>& g, long long steps) override {
    const std::size_t gc = std::size_t(gspec_.nx) * gspec_.ny * gspec_.nz;
    if (g.size() != std::size_t(Q) * gc)
      throw std::invalid_argument("lattice state holds " + std::to_string(g.size()) + " values, expected " +
                                  std::to_string(std::size_t(Q) * gc));
    // Owned and ghost nodes alike from the whole lattice (a ghost holds its owner's populations).
    const std::size_t lc = lat_.cells();
    std::vector<double> loc(std::size_t(Q) * lc);
    for (int z = 0; z < lat_.nz(); ++z)
      for (int y = 0; y < lat_.ny(); ++y)
        for (int x = 0; x < lat_.nx(); ++x) {
          const std::size_t cg = global_cell(x, y, z), cl = lat_.cell(x, y, z);
          for (int i = 0; i < Q; ++i) loc[std::size_t(i) * lc + cl] = g[std::size_t(i) * gc + cg];
        }
    lat_.import_state(loc, steps);
  }
  void remap(const std::vector<ParticleState>& parts) override {
    mapped_ = false;
    map(parts);
  }
  const std::vector<ParticleState>& mapped_particles() const override { return last_; }
  const PressureSplit* pressure_split() const override { return split_ ? &*split_ : nullptr; }
  CommStats comm_stats() const override { return stats_; }
  void import_split_state(const std::vector<double>& s) override {
    if (!split_) throw std::invalid_argument("the lattice has no pressure split");
    split_->import_state(s);
    lat_.set_reference_density(local_layers(split_->reference_density()));
  }

 private:
  static parallel::CartGrid make_grid(const LatticeSpec& g, const BlockDecomposition& d) {
    return parallel::cart_grid(d.dims, {g.bc[0] == Bc::Periodic, g.bc[2] == Bc::Periodic, g.bc[4] == Bc::Periodic});
  }
  // The block's lattice: owned nodes plus a ghost layer on every face with a neighbour; such a
  // face is a stand-in no-slip face (only the ghost nodes see it).
  LatticeSpec local_spec(const LatticeSpec& g) {
    LatticeSpec s = g;
    mspec_ = g;
    int* n[3] = {&s.nx, &s.ny, &s.nz};
    int* m[3] = {&mspec_.nx, &mspec_.ny, &mspec_.nz};
    for (int a = 0; a < 3; ++a) {
      lo_[a] = dec_.lo(a, grid_.coords[a]);
      own_[a] = dec_.count(a, grid_.coords[a]);
      ghost_lo_[a] = grid_.neighbour[a][0] >= 0 ? 1 : 0;
      const int ghi = grid_.neighbour[a][1] >= 0 ? 1 : 0;
      org_[a] = lo_[a] - ghost_lo_[a];
      *n[a] = own_[a] + ghost_lo_[a] + ghi;
      *m[a] = own_[a];
      for (int side = 0; side < 2; ++side) {
        if (grid_.neighbour[a][side] >= 0) s.bc[2 * a + side] = Bc::NoSlip;
        // The mapper sees the owned nodes only: a cut axis is not periodic for it (images instead).
        if (dec_.dims[a] > 1) mspec_.bc[2 * a + side] = Bc::NoSlip;
      }
    }
    return s;
  }
  bool owned(int x, int y, int z) const {
    return x >= ghost_lo_[0] && x < ghost_lo_[0] + own_[0] && y >= ghost_lo_[1] && y < ghost_lo_[1] + own_[1] &&
           z >= ghost_lo_[2] && z < ghost_lo_[2] + own_[2];
  }
  template <class F>
  void for_owned(F&& f) const {
    for (int z = ghost_lo_[2]; z < ghost_lo_[2] + own_[2]; ++z)
      for (int y = ghost_lo_[1]; y < ghost_lo_[1] + own_[1]; ++y)
        for (int x = ghost_lo_[0]; x < ghost_lo_[0] + own_[0]; ++x) f(x, y, z);
  }
  // Whole-lattice cell of local node (x, y, z) (a ghost across a cut periodic axis wraps).
  std::size_t global_cell(int x, int y, int z) const {
    int v[3] = {x + org_[0], y + org_[1], z + org_[2]};
    const int n[3] = {gspec_.nx, gspec_.ny, gspec_.nz};
    for (int a = 0; a < 3; ++a) v[a] = (v[a] % n[a] + n[a]) % n[a];
    return (std::size_t(v[2]) * gspec_.ny + std::size_t(v[1])) * gspec_.nx + std::size_t(v[0]);
  }
  std::array<int, 3> coords_of(int r) const {
    const std::array<int, 3>& d = dec_.dims;
    return {r / (d[1] * d[2]), r / d[2] % d[1], r % d[2]};
  }
  // A per-layer profile of the whole lattice (size ny) on this block's layers, ghosts included.
  std::vector<double> local_layers(const std::vector<double>& whole) const {
    if (whole.empty()) return {};
    std::vector<double> v(std::size_t(lat_.ny()));
    for (int y = 0; y < lat_.ny(); ++y) v[std::size_t(y)] = whole[std::size_t(y + org_[1])];
    return v;
  }

  // Pressure split transfer: layer sums over the owned nodes, summed over the ranks (the same
  // per-row sums as Lattice::layer_mean_density).
  void transfer_split() {
    std::vector<double> sums(std::size_t(gspec_.ny), 0.0);
    for (int y = ghost_lo_[1]; y < ghost_lo_[1] + own_[1]; ++y) {
      double s = 0;
      for (int z = ghost_lo_[2]; z < ghost_lo_[2] + own_[2]; ++z)
        for (int i = 0; i < Q; ++i) {
          const T* p = lat_.post(i) + lat_.cell(ghost_lo_[0], y, z);
          T r = 0;
          for (int x = 0; x < own_[0]; ++x) r += p[x];
          s += double(r);
        }
      sums[std::size_t(y + org_[1])] = s;
    }
    const double t0 = omp_get_wtime();
    parallel::allreduce_sum(sums.data(), sums.size());
    stats_.reduce_s += omp_get_wtime() - t0;
    for (double& s : sums) s /= double(gspec_.nx) * gspec_.nz;
    split_->transfer(sums);
    lat_.shift_layer_density(local_layers(split_->shift()));
    lat_.set_reference_density(local_layers(split_->reference_density()));
  }

  // The halo (block_halo.h), planned once with the block's place in the rank grid.
  void plan_sweep() {
    typename BlockHalo<T>::Block b;
    b.dims = dec_.dims;
    b.coords = grid_.coords;
    b.neighbour = grid_.neighbour;
    b.periodic = {gspec_.bc[0] == Bc::Periodic, gspec_.bc[2] == Bc::Periodic, gspec_.bc[4] == Bc::Periodic};
    for (int a = 0; a < 3; ++a) {
      b.ghost_lo[a] = ghost_lo_[a];
      b.own[a] = own_[a];
    }
    halo_.plan(lat_, b, stats_);
  }
  void complete_halo() { halo_.complete(); }

  // Maps the particles (whole-lattice units) onto this block when any moved (SolidMapper's rule):
  // every particle in the owned frame, plus its images across a cut periodic axis that reach the
  // block; then the node list is moved into the ghosted lattice's cells.
  void map(const std::vector<ParticleState>& parts) {
    bool same = mapped_ && parts.size() == last_.size();
    const double lim2 = fraction_.remap_distance * fraction_.remap_distance;
    for (std::size_t i = 0; same && i < parts.size(); ++i) {
      const Vec3 d = parts[i].x - last_[i].x;
      same = parts[i].r == last_[i].r && (lim2 > 0 ? dot(d, d) <= lim2 : (d.x == 0 && d.y == 0 && d.z == 0));
    }
    if (same) return;
    mparts_.clear();
    pparts_.clear();
    origin_.clear();
    const int n[3] = {gspec_.nx, gspec_.ny, gspec_.nz};
    const bool wrap[3] = {dec_.dims[0] > 1 && gspec_.bc[0] == Bc::Periodic, dec_.dims[1] > 1 && gspec_.bc[2] == Bc::Periodic,
                          dec_.dims[2] > 1 && gspec_.bc[4] == Bc::Periodic};
    for (std::size_t p = 0; p < parts.size(); ++p)
      for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy)
          for (int sz = -1; sz <= 1; ++sz) {
            const int s[3] = {sx, sy, sz};
            ParticleState q = parts[p];
            bool keep = true;
            for (int a = 0; a < 3 && keep; ++a) {
              if (s[a] == 0) continue;
              if (!wrap[a]) { keep = false; break; }
              const double c = q.x[a] + s[a] * n[a];
              keep = c + q.r + 2 >= lo_[a] && c - q.r - 2 <= lo_[a] + own_[a];  // the image reaches the block
              q.x[a] = c;
            }
            if (!keep) continue;
            ParticleState m = q;
            m.x = q.x - Vec3{double(lo_[0]), double(lo_[1]), double(lo_[2])};
            mparts_.push_back(m);
            q.x = q.x - Vec3{double(org_[0]), double(org_[1]), double(org_[2])};
            pparts_.push_back(q);
            origin_.push_back(p);
          }
    mapper_.remap(mspec_, mparts_, fraction_, mnodes_);
    embed();
    ++maps_;
    last_ = parts;
    mapped_ = true;
  }
  // The owned-frame node list (mnodes_) in the ghosted lattice's cells and rows.
  void embed() {
    const std::size_t o0 = std::size_t(own_[0]), o1 = std::size_t(own_[1]);
    const std::size_t n0 = std::size_t(lat_.nx()), n1 = std::size_t(lat_.ny()), n2 = std::size_t(lat_.nz());
    const std::size_t g0 = std::size_t(ghost_lo_[0]), g1 = std::size_t(ghost_lo_[1]), g2 = std::size_t(ghost_lo_[2]);
    nodes_.nodes = mnodes_.nodes;
    nodes_.cell_node.assign(lat_.cells(), -1);
    for (std::size_t k = 0; k < nodes_.nodes.size(); ++k) {
      SolidNode& nd = nodes_.nodes[k];
      const std::size_t c = nd.cell, x = c % o0, y = c / o0 % o1, z = c / (o0 * o1);
      nd.cell = std::uint32_t(((z + g2) * n1 + (y + g1)) * n0 + (x + g0)) & ((1u << 29) - 1);
      nodes_.cell_node[nd.cell] = std::int32_t(k);
    }
    nodes_.chords = mnodes_.chords;
    for (SolidChord& ch : nodes_.chords) ch.x0 += ghost_lo_[0];
    nodes_.chord_eps = mnodes_.chord_eps;
    nodes_.dropped_fraction = mnodes_.dropped_fraction;
    nodes_.row_chord.clear();
    if (mnodes_.row_chord.size() == o1 * std::size_t(own_[2]) + 1) {
      nodes_.row_chord.assign(n1 * n2 + 1, 0);
      for (std::size_t r = 0; r < n1 * n2; ++r) {
        const std::size_t y = r % n1, z = r / n1;
        std::uint32_t k = 0;
        if (y >= g1 && y < g1 + o1 && z >= g2 && z < g2 + std::size_t(own_[2])) {
          const std::size_t ro = (y - g1) + o1 * (z - g2);
          k = mnodes_.row_chord[ro + 1] - mnodes_.row_chord[ro];
        }
        nodes_.row_chord[r + 1] = nodes_.row_chord[r] + k;
      }
    }
  }
  // Force and torque per particle: this block's share of each image summed onto its particle, then
  // summed over the ranks.
  void fold(std::size_t np, std::vector<Vec3>& force, std::vector<Vec3>& torque) {
    red_.assign(6 * np, 0.0);
    for (std::size_t k = 0; k < origin_.size(); ++k) {
      double* r = &red_[6 * origin_[k]];
      r[0] += fl_[k].x; r[1] += fl_[k].y; r[2] += fl_[k].z;
      r[3] += tl_[k].x; r[4] += tl_[k].y; r[5] += tl_[k].z;
    }
    const double t0 = omp_get_wtime();
    parallel::allreduce_sum(red_.data(), red_.size());
    stats_.reduce_s += omp_get_wtime() - t0;
    force.resize(np);
    torque.resize(np);
    for (std::size_t p = 0; p < np; ++p) {
      const double* r = &red_[6 * p];
      force[p] = {r[0], r[1], r[2]};
      torque[p] = {r[3], r[4], r[5]};
    }
  }

  LatticeSpec gspec_, mspec_;
  BlockDecomposition dec_;
  parallel::CartGrid grid_;
  int lo_[3] = {0, 0, 0}, own_[3] = {0, 0, 0}, ghost_lo_[3] = {0, 0, 0}, org_[3] = {0, 0, 0};
  Lattice<T> lat_;
  SolidMapOptions fraction_;
  PsmOptions psm_;
  SolidMapper mapper_;
  SolidNodes mnodes_, nodes_;
  std::vector<ParticleState> last_, mparts_, pparts_;
  std::vector<std::size_t> origin_;
  bool mapped_ = false;
  long long maps_ = 0;
  std::vector<Vec3> fl_, tl_;
  std::vector<double> red_;
  std::optional<PressureSplit> split_;
  BlockHalo<T> halo_;
  CommStats stats_;
};

}  // namespace

std::unique_ptr<GasSolver> make_decomposed_gas_solver(const LatticeSpec& global, const BlockDecomposition& d,
                                                      bool single_precision, const SolidMapOptions& fraction,
                                                      const PsmOptions& psm, bool pressure_split) {
  if (single_precision) return std::make_unique<DecomposedGasSolverT<float>>(global, d, fraction, psm, pressure_split);
  return std::make_unique<DecomposedGasSolverT<double>>(global, d, fraction, psm, pressure_split);
}

}  // namespace bedlab::lbm
