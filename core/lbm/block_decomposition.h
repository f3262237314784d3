// Cartesian block decomposition of a lattice over the ranks of a run (parallel/comm.h): the rank
// grid and each block's node range per axis. Blocks along an axis differ by at most one node.
#pragma once
#include <array>
#include <vector>

namespace bedlab::lbm {

// A block needs at least this many nodes per axis (one halo layer on each cut side; the local
// lattice then has >= 3 nodes per axis, Lattice's minimum).
constexpr int kMinBlockNodes = 3;

struct BlockDecomposition {
  std::array<int, 3> dims{1, 1, 1};         // ranks per axis
  std::array<std::vector<int>, 3> start;    // start[a][c] .. start[a][c + 1] - 1: block c's nodes on axis a
  int lo(int a, int c) const { return start[a][std::size_t(c)]; }
  int count(int a, int c) const { return start[a][std::size_t(c) + 1] - start[a][std::size_t(c)]; }
};

// Splits n[0] x n[1] x n[2] nodes over `ranks`. `requested` (the --mpi-grid of the run, zeros for
// automatic) fixes the rank grid; automatic picks, among grids whose blocks hold >= kMinBlockNodes
// per axis, the one with the least halo area, a cut across y (the bed's height, where the particles
// sit low) counting thrice and one across a periodic x axis twice (it is not bitwise the whole
// lattice's update: decomposed_gas_solver.h). Throws InputError naming "--mpi-grid" or the rank
// count when no grid fits.
BlockDecomposition decompose(const std::array<int, 3>& n, int ranks, const std::array<int, 3>& requested,
                             bool periodic_x = false);

}  // namespace bedlab::lbm
