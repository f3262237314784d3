// A spatially decomposed DEM (LAMMPS style) for DEM-only scenes under mpirun: the box is cut
// into slabs along one axis (slab_layout.h), each rank owns and integrates the particles of its
// slab and holds ghost copies of its neighbours' particles near the shared faces (after the
// owned ones, Particles::n_local).
//
// Per step (Simulation): kick + drift of the owned particles; then after_drift(): the rebuild
// vote (the rebuild test of one rank's run, dem/neighbor_list.h's RebuildTest, over the particles
// of ALL ranks: one decision for all, a non-blocking allreduce completed together with the forward exchange of the
// ghosts' drifted positions and half-kicked velocities), and on a rebuild migrate + borders + a
// new neighbour list; then the fused force pass and kick.
// Newton off: a pair of an owned particle and a ghost is evaluated on both ranks (its force is
// kept only for the owned one), so no force is sent back; a pair costs twice on the cut, but the
// step needs one message per neighbour instead of two, and each owner sums its own pair forces.
//
// Contact history: the tangential springs are keyed by particle ids in each rank's list. A
// migrating particle carries the nonzero records of its pairs; the receiver keeps its own
// record of a pair it already listed (an owned-ghost pair it evaluated too) and takes the
// carried one otherwise. Wall contacts need nothing sent: a ghost is a wall candidate on the
// receiver too and its wall history evolves there bitwise as on its owner (the same inputs),
// so the receiver already holds it.
//
// Checkpoints are written in the one-rank layout (particles by id, history records by ids), and
// after writing one the running ranks rebuild their state from it exactly as a resumed run does
// (restore()), so a resumed run on the same P continues bitwise.
#pragma once
#include <memory>
#include <vector>

#include "dem_mpi/slab_exchange.h"
#include "model/effect.h"

namespace bedlab::dem {
class ContactEffect;
class WallEffect;
}  // namespace bedlab::dem

namespace bedlab::dem_mpi {

class DecomposedDem {
 public:
  // nullptr when the DEM stays replicated: one rank, requested_mode() replicated, or automatic
  // with a gas model or without particle contacts. Throws InputError ("--dem-decomposition")
  // for slabs asked with a gas model or no contacts, and for slabs thinner than the cut-off.
  // `all`: every particle (the same on every rank).
  static std::unique_ptr<DecomposedDem> make(const Scene& s, const Particles& all, dem::ContactEffect* contacts,
                                             dem::WallEffect* walls, bool gas);
  DecomposedDem(const SlabLayout& l, dem::ContactEffect* contacts, dem::WallEffect* walls);

  // p holds every particle: keep this rank's, add the ghosts, build the lists (no history).
  void start(Particles& p);
  // See above. The vote carries the rebuild test and the finite test of the last step
  // (end_step). Returns false, on every rank and having done nothing, when some rank's
  // state is not finite. Collective.
  bool after_drift(Particles& p);
  // This rank's sum of the step's positions and velocities (ContactEffect::fused_step).
  void end_step(double local_sum);
  // The finite test of the last step alone (before an output). Collective.
  bool all_finite() const;

  // Every rank's owned particles in the order of the particles start() or restore() was given
  // (the one-rank run's order), on rank 0 (others: empty) or on all ranks. Collective.
  Particles gather(const Particles& p, bool to_all) const;
  // Checkpoint: writes "contacts/build_positions" (the current positions: the lists are rebuilt
  // there), "contacts/history" and "walls/history" in the one-rank format into `s`, returns
  // every particle (gather()), and restarts this rank from them (restore()). Collective.
  Particles save_state(Particles& p, EffectState& s);
  // From a checkpoint: `all` every particle, `s` as save_state() wrote it.
  void restore(Particles& p, const Particles& all, const EffectState& s);

  // Ghosts take their owners' state now (forward exchange; a step does it after the drift).
  void refresh_ghosts(Particles& p) { ex_.forward(p); }
  const SlabExchange& exchange() const { return ex_; }
  // Contact history records received with migrating particles, in all (this rank).
  long long carried_records() const { return carried_; }
  std::size_t global_count() const { return n_global_; }
  long long rebuilds() const { return rebuilds_; }
  // Wall seconds of this rank in after_drift(): the vote (which also waits for the slowest
  // rank), the exchanges and the new lists.
  double exchange_s() const { return exchange_s_; }

 private:
  SlabExchange ex_;
  dem::ContactEffect* contacts_;
  dem::WallEffect* walls_;
  void set_order(const Particles& all);
  std::size_t n_global_ = 0;
  std::vector<std::size_t> index_by_id_;  // the index in that order of the k-th particle by id
  long long rebuilds_ = 0;
  long long carried_ = 0;
  mutable double exchange_s_ = 0;
  double last_sum_ = 0;
  Vec3 next_shift_;  // the rebuild test's shift for the next step (after_drift)
};

}  // namespace bedlab::dem_mpi
