// Block decomposition of a lattice (block_decomposition.h).
#include "lbm/block_decomposition.h"

#include <limits>
#include <string>

#include "common/errors.h"

namespace bedlab::lbm {
namespace {

std::string grid_text(const std::array<int, 3>& d) {
  return std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]);
}

bool fits(const std::array<int, 3>& n, const std::array<int, 3>& d) {
  for (int a = 0; a < 3; ++a)
    if (d[a] < 1 || n[a] / d[a] < kMinBlockNodes) return false;
  return true;
}

}  // namespace

BlockDecomposition decompose(const std::array<int, 3>& n, int ranks, const std::array<int, 3>& requested,
                             bool periodic_x) {
  const std::string lat = std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " + std::to_string(n[2]);
  BlockDecomposition b;
  const bool asked = requested[0] > 0 || requested[1] > 0 || requested[2] > 0;
  if (asked) {
    if (requested[0] * requested[1] * requested[2] != ranks)
      throw InputError("--mpi-grid", "= " + grid_text(requested) + " holds " +
                                         std::to_string(requested[0] * requested[1] * requested[2]) +
                                         " ranks, the run has " + std::to_string(ranks) + "; allowed: PX x PY x PZ = " +
                                         std::to_string(ranks));
    if (!fits(n, requested))
      throw InputError("--mpi-grid", "= " + grid_text(requested) + " cuts the " + lat + " lattice into blocks thinner than " +
                                         std::to_string(kMinBlockNodes) + " nodes (the halo is 1 node); allowed: at most " +
                                         std::to_string(n[0] / kMinBlockNodes) + " x " + std::to_string(n[1] / kMinBlockNodes) +
                                         " x " + std::to_string(n[2] / kMinBlockNodes));
    b.dims = requested;
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (int px = 1; px <= ranks; ++px)
      for (int py = 1; px * py <= ranks; ++py) {
        if (ranks % (px * py)) continue;
        const std::array<int, 3> d{px, py, ranks / (px * py)};
        if (!fits(n, d)) continue;
        const double area = (periodic_x ? 2.0 : 1.0) * double(d[0] - 1) * n[1] * n[2] +
                            3.0 * double(d[1] - 1) * n[0] * n[2] + double(d[2] - 1) * n[0] * n[1];
        if (area < best) { best = area; b.dims = d; }
      }
    if (best == std::numeric_limits<double>::infinity())
      throw InputError("ranks", "= " + std::to_string(ranks) + " (mpirun -np): the " + lat +
                                    " lattice cannot be cut into that many blocks of at least " +
                                    std::to_string(kMinBlockNodes) + " nodes per axis; allowed: at most " +
                                    std::to_string((n[0] / kMinBlockNodes) * (n[1] / kMinBlockNodes) * (n[2] / kMinBlockNodes)) +
                                    " ranks with a grid whose factors fit");
  }
  for (int a = 0; a < 3; ++a) {
    b.start[a].resize(std::size_t(b.dims[a]) + 1);
    for (int c = 0; c <= b.dims[a]; ++c) b.start[a][std::size_t(c)] = int((long long)c * n[a] / b.dims[a]);
  }
  return b;
}

}  // namespace bedlab::lbm
