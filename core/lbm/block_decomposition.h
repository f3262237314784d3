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
// automatic) fixes the rank grid. Automatic picks, among grids whose blocks hold >= kMinBlockNodes
// per axis, the one with the least estimated time per step (block_cost) on its busiest rank.
// `layer_load` (size n[1], optional) is the work of each y layer in node updates: its nodes plus
// the nodes particles cover (a partially saturated node costs about two fluid ones); empty means
// uniform. Throws InputError naming "--mpi-grid" or the rank count when no grid fits.
BlockDecomposition decompose(const std::array<int, 3>& n, int ranks, const std::array<int, 3>& requested,
                             const std::vector<double>& layer_load = {});

// The estimate automatic decomposition minimises, in node updates: the busiest block's load
// (times kXCutFactor with an x cut: its rows are no longer whole 64-byte lines, and it sweeps its
// ghost columns) plus its halo at kHaloNodesPerByte (bench/mpi/scaling.sh on the Table 1 box:
// an x cut ran the fluid sweep at 112 MLUPS against 179 cut along z, the coupled one at 65 against
// 94; 2.6 MB of halo took ~0.5-1.8 ms, i.e. ~0.02 node updates per byte at ~90 MLUPS per rank).
// The layer loads of a lattice with particles at heights y (node units, the lattice's own y) of
// radii r (nodes): each layer's nx nz nodes plus its share of the particles' volume (a partially
// saturated node costs about one more fluid node; measured coupled/fluid 1.9 on the Table 1 bed).
std::vector<double> layer_load(int nx, int ny, int nz, const std::vector<double>& y, const std::vector<double>& r);

constexpr double kXCutFactor = 1.6;
constexpr double kHaloNodesPerByte = 0.02;
double block_cost(const BlockDecomposition& b, const std::array<int, 3>& n, const std::vector<double>& layer_load);

}  // namespace bedlab::lbm
