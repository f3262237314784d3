// The LBM gas on a lattice cut into Cartesian blocks, one per rank (parallel/comm.h,
// block_decomposition.h). Each rank holds its block plus one ghost layer on every cut face and runs
// the same sweep as the whole lattice (lattice.h) on it: a cut face is a stand-in bounce-back face
// for the ghost nodes, whose own results are never used, and every step the ghost layers are
// refilled from the neighbours with exactly the populations that cross that face (5 of 19 per
// face) and, where two cut axes meet, the edge ghosts with the one population that crosses both,
// straight from the diagonal neighbour; each message leaves as soon as its cells are swept. The owned nodes therefore pull exactly what they would
// pull on the whole lattice, and a fluid-only run equals the one-rank run bitwise, with one
// exception: across a cut periodic x axis the row ends x = 0 and nx - 1 (the whole lattice's scalar
// edge nodes) lie inside a block and take the vector path, the same update to round-off.
//
// Boundaries: the inlet, outlet and walls apply on the ranks that own those faces; a periodic axis
// that is cut wraps through the neighbours.
// Particles: every rank holds all of them (the DEM is replicated); each rank maps the particles
// that reach its block (the solid map of its owned nodes only, with periodic images across a cut
// periodic axis) and computes the partially saturated exchange there. A particle's force and torque
// are the sum over the ranks (reduce to rank 0 in rank order, then broadcast: every rank gets the
// same bits), so they differ from the one-rank sum only in the order of the node sums.
// Reductions (layer densities of the pressure split, solid sums, mean velocity) are sums over the
// ranks; the largest speed and single-node moments come from the owning rank.
// Checkpoints gather the owned populations to rank 0 in the whole lattice's layout, so a
// checkpoint does not depend on the rank count; import takes the whole lattice's populations on
// every rank.
#pragma once
#include <memory>

#include "lbm/block_decomposition.h"
#include "lbm/gas_solver.h"

namespace bedlab::lbm {

std::unique_ptr<GasSolver> make_decomposed_gas_solver(const LatticeSpec& global, const BlockDecomposition& d,
                                                      bool single_precision, const SolidMapOptions& fraction,
                                                      const PsmOptions& psm, bool pressure_split);

}  // namespace bedlab::lbm
