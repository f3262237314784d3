// The messages between neighbouring slabs (parallel::sendrecv, the only door to MPI): migration
// of owned particles with their contact history, the ghost lists (borders) and the per-step
// refresh of the ghosts (forward communication), and the gathers of owned particles.
#pragma once
#include <array>
#include <vector>

#include "dem_mpi/slab_layout.h"
#include "parallel/comm.h"
#include "model/particles.h"

namespace bedlab::dem_mpi {

class SlabExchange {
 public:
  explicit SlabExchange(const SlabLayout& l);
  const SlabLayout& layout() const { return l_; }
  int rank() const { return rank_; }

  // p = the particles of `all` (every particle, the same on every rank) in this rank's slab, in
  // id order, as owned particles; no ghosts.
  void distribute(const Particles& all, Particles& p) const;
  // Drops the ghosts, sends every owned particle outside this slab towards its owner (hop by hop
  // until every rank holds only its own) with the records of `history` (NeighborList::
  // history_records() of this rank) it is part of, and sorts the owned particles by id. Returns
  // the records received, sorted by (lo, hi) without repeats.
  std::vector<double> migrate(Particles& p, const std::vector<double>& history) const;
  // Appends as ghosts the neighbours' owned particles within the ghost cut-off of a shared face
  // (from the lower neighbour first) and keeps the lists for forward().
  void borders(Particles& p);
  // Ghosts take their owners' position, velocity and angular velocity.
  void forward(Particles& p);
  // forward() in two halves around other work: start() sends this rank's and posts the
  // receives into `x`; after x.wait(), finish() unpacks (or nothing, when the ghosts are
  // rebuilt instead).
  void forward_start(const Particles& p, parallel::Exchange& x);
  void forward_finish(Particles& p) const;
  // Every rank's owned particles in id order: on rank 0 only (to_all false; other ranks get an
  // empty set) or on every rank.
  Particles gather(const Particles& p, bool to_all) const;
  // Records (`width` doubles each, key first) from every rank, concatenated, sorted by their
  // first `key_len` values: on every rank.
  static std::vector<double> gather_records(const std::vector<double>& mine, int width, int key_len);
  std::size_t ghosts_from(int side) const { return recv_[side]; }
  const std::vector<std::size_t>& sent_to(int side) const { return send_[side]; }

 private:
  SlabLayout l_;
  int rank_ = 0;
  std::array<int, 2> nb_{-1, -1};  // lower, upper neighbour (-1: none)
  std::array<std::vector<std::size_t>, 2> send_;  // owned particles each neighbour holds as ghosts
  std::array<std::size_t, 2> recv_{0, 0};         // ghosts from each neighbour
  std::array<std::vector<double>, 2> sbuf_, rbuf_;  // forward(): per neighbour
};

}  // namespace bedlab::dem_mpi
