// The halo of one block of a decomposed lattice (decomposed_gas_solver.h): which populations go to
// which neighbour, the sweep's stages that let them travel while the rest is swept, and the
// ghost cells they land in.
#pragma once
#include <omp.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

#include "lbm/d3q19.h"
#include "lbm/gas_solver.h"
#include "lbm/lattice.h"
#include "parallel/comm.h"

namespace bedlab::lbm {

// One message per neighbour in each direction D (a face: one cut axis, the 5
// populations crossing it; an edge: two cut axes, the one population crossing both), with the
// populations of the owned cells next to that face or edge, into the ghost cells on the other
// side. Edge messages go straight to the diagonal neighbour, so every message can be posted
// as soon as its cells are swept. The sweep runs in stages (Lattice::set_sweep_plan), ghost
// rows never swept: first the boundary rows of the cut row axes (y, z), after which every
// message but the x faces is posted; then the interior rows, in kXSlabs slabs along z (or y)
// when x is cut, each slab's part of the x faces posted once it is swept. Everything is
// received after the sweep (complete). A block thinner than 3 layers along a cut row axis
// sweeps all rows first and posts everything then.
template <class T>
class BlockHalo {
 public:
  // The block in its rank grid: grid shape and place, face neighbours (-1: none), which axes
  // wrap, and per axis the ghost layers below the owned nodes (0 or 1) and the owned count.
  struct Block {
    std::array<int, 3> dims{1, 1, 1}, coords{0, 0, 0};
    std::array<std::array<int, 2>, 3> neighbour{{{-1, -1}, {-1, -1}, {-1, -1}}};
    std::array<bool, 3> periodic{false, false, false};
    int ghost_lo[3] = {0, 0, 0}, own[3] = {0, 0, 0};
  };

  // Builds the messages and installs the sweep's stages on `lat` (whose post() callbacks need
  // this object where it is: do not move it afterwards); halo bytes and seconds go to `stats`.
  void plan(Lattice<T>& lat, const Block& block, CommStats& stats) {
    lat_ = &lat;
    b_ = block;
    stats_ = &stats;
    using Box = typename Lattice<T>::RowBox;
    using Stage = typename Lattice<T>::SweepStage;
    const int y0 = b_.ghost_lo[1], y1 = y0 + b_.own[1], z0 = b_.ghost_lo[2], z1 = z0 + b_.own[2];
    const bool cut[3] = {b_.dims[0] > 1, b_.dims[1] > 1, b_.dims[2] > 1};
    // Row stages: the boundary rows of the cut row axes, then the interior (in slabs if x is cut).
    const bool ylo = cut[1] && b_.neighbour[1][0] >= 0, yhi = cut[1] && b_.neighbour[1][1] >= 0;
    const bool zlo = cut[2] && b_.neighbour[2][0] >= 0, zhi = cut[2] && b_.neighbour[2][1] >= 0;
    const bool thin = (cut[1] && b_.own[1] < 3) || (cut[2] && b_.own[2] < 3);
    std::vector<std::vector<Box>> rows;
    if (thin) {
      rows.push_back({Box{y0, y1, z0, z1}});
    } else {
      const int iy0 = y0 + ylo, iy1 = y1 - yhi, iz0 = z0 + zlo, iz1 = z1 - zhi;
      std::vector<Box> edge;
      if (ylo) edge.push_back(Box{y0, y0 + 1, z0, z1});
      if (yhi) edge.push_back(Box{y1 - 1, y1, z0, z1});
      if (zlo) edge.push_back(Box{iy0, iy1, z0, z0 + 1});
      if (zhi) edge.push_back(Box{iy0, iy1, z1 - 1, z1});
      if (!edge.empty()) rows.push_back(edge);
      const bool by_z = (iz1 - iz0) >= (iy1 - iy0) || (iz1 - iz0) >= kXSlabs;
      const int n = by_z ? iz1 - iz0 : iy1 - iy0, k = cut[0] ? std::min(kXSlabs, n) : 1;
      for (int c = 0; c < k; ++c) {
        const int s0 = n * c / k, s1 = n * (c + 1) / k;
        rows.push_back({by_z ? Box{iy0, iy1, iz0 + s0, iz0 + s1} : Box{iy0 + s0, iy0 + s1, iz0, iz1}});
      }
    }
    auto stage_of = [&](int y, int z) {
      for (std::size_t k = 0; k < rows.size(); ++k)
        for (const Box& b : rows[k])
          if (y >= b.y0 && y < b.y1 && z >= b.z0 && z < b.z1) return int(k);
      return -1;
    };
    // The messages: every direction over the cut axes with one or two nonzero components.
    sends_.clear();
    recvs_.clear();
    int dir = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz, ++dir) {
          const std::array<int, 3> d{dx, dy, dz};
          const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
          if (nonzero == 0 || nonzero == 3 || (dx && !cut[0]) || (dy && !cut[1]) || (dz && !cut[2])) continue;
          std::vector<int> pops;
          for (int i = 0; i < Q; ++i) {
            bool in = true;
            for (int a = 0; a < 3; ++a)
              if (d[a] != 0 && component(i, a) != d[a]) in = false;
            if (in) pops.push_back(i);
          }
          const int dest = rank_at(d), src = rank_at({-dx, -dy, -dz});
          // An x face spans every row: one part per stage. Any other message lies in the
          // boundary rows (stage 0), or in every row of a thin block (stage 0 too).
          const bool x_face = dx != 0 && dy == 0 && dz == 0;
          const int parts = x_face ? int(rows.size()) : 1;
          for (int part = 0; part < parts; ++part) {
            auto keep = [&](int y, int z) { return !x_face || stage_of(y, z) == part; };
            const int tag = 1000 + 64 * dir + part;
            const int stage = x_face ? part : 0;
            if (dest >= 0) sends_.push_back({dest, tag, stage, pops, cells_toward(d, true, keep), {}});
            if (src >= 0) recvs_.push_back({src, tag, stage, pops, cells_toward(d, false, keep), {}});
          }
        }
    for (std::vector<Message>* m : {&sends_, &recvs_})
      for (Message& msg : *m) msg.buf.resize(msg.pops.size() * msg.cells.size());
    std::vector<Stage> stages;
    posting_stages_ = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      bool posts = false;
      for (const Message& m : sends_) posts = posts || m.stage == int(k);
      posting_stages_ += posts;
      stages.push_back({rows[k], [this, k] { post(int(k)); }});
    }
    stats_->halo_parts_in_sweep = posting_stages_;
    lat_->set_sweep_plan(std::move(stages));
  }
  int parts_in_sweep() const { return posting_stages_; }
  // Part 1 (inside the sweep, master thread, after stage `k`): the receives are posted with the
  // first stage, then stage k's messages packed from the next copy and sent.
  void post(int k) {
    const double t0 = omp_get_wtime();
    if (k == 0)
      for (Message& m : recvs_) ex_.receive(m.buf.data(), m.buf.size() * sizeof(T), m.peer, m.tag);
    for (Message& m : sends_) {
      if (m.stage != k) continue;
      std::size_t n = 0;
      for (int i : m.pops) {
        const T* src = lat_->next(i);
        for (std::size_t c : m.cells) m.buf[n++] = src[c];
      }
      ex_.send(m.buf.data(), m.buf.size() * sizeof(T), m.peer, m.tag);
      stats_->halo_bytes += double(m.buf.size() * sizeof(T));
    }
    stats_->halo_s += omp_get_wtime() - t0;
  }
  // Part 2 (after the swap): wait, and the received populations into the ghost cells.
  void complete() {
    const double t0 = omp_get_wtime();
    ex_.wait();
    for (const Message& m : recvs_) {
      std::size_t n = 0;
      for (int i : m.pops) {
        T* dst = lat_->post(i);
        for (std::size_t c : m.cells) dst[c] = m.buf[n++];
      }
    }
    stats_->halo_s += omp_get_wtime() - t0;
  }

 private:
  static constexpr int kXSlabs = 4;
  struct Message {
    int peer = -1, tag = 0, stage = 0;
    std::vector<int> pops;
    std::vector<std::size_t> cells;  // in the order both sides walk them
    std::vector<T> buf;
  };
  std::vector<Message> sends_, recvs_;
  int posting_stages_ = 0;  // stages after which messages are posted
  // Rank at this block's coordinates + d, or -1 (a non-periodic edge of the grid).
  int rank_at(const std::array<int, 3>& d) const {
    std::array<int, 3> c = b_.coords;
    for (int a = 0; a < 3; ++a) {
      c[a] += d[a];
      if (c[a] < 0 || c[a] >= b_.dims[a]) {
        if (!b_.periodic[a]) return -1;
        c[a] = (c[a] + b_.dims[a]) % b_.dims[a];
      }
    }
    return parallel::rank_of(b_.dims, c);
  }
  // Cells of the block next to direction d: along an axis with d_a = +1 the last owned layer
  // (send) or the low ghost layer (receive), d_a = -1 the first owned / the high ghost layer,
  // d_a = 0 the owned range; z outer, x inner. `keep(y, z)` picks rows.
  template <class Keep>
  std::vector<std::size_t> cells_toward(const std::array<int, 3>& d, bool send, Keep&& keep) const {
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      const int first = b_.ghost_lo[a], last = b_.ghost_lo[a] + b_.own[a] - 1;
      if (d[a] == 0) { lo[a] = first; hi[a] = last; }
      else if (send) lo[a] = hi[a] = d[a] > 0 ? last : first;
      else lo[a] = hi[a] = d[a] > 0 ? 0 : last + 1;
    }
    std::vector<std::size_t> out;
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        if (keep(y, z))
          for (int x = lo[0]; x <= hi[0]; ++x) out.push_back(lat_->cell(x, y, z));
    return out;
  }
  Lattice<T>* lat_ = nullptr;
  Block b_;
  CommStats* stats_ = nullptr;
  parallel::Exchange ex_;
};

}  // namespace bedlab::lbm
