// Block decomposition of a lattice (block_decomposition.h).
#include "lbm/block_decomposition.h"

#include <algorithm>
#include <cmath>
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

namespace {
void fill_starts(BlockDecomposition& b, const std::array<int, 3>& n) {
  for (int a = 0; a < 3; ++a) {
    b.start[a].resize(std::size_t(b.dims[a]) + 1);
    for (int c = 0; c <= b.dims[a]; ++c) b.start[a][std::size_t(c)] = int((long long)c * n[a] / b.dims[a]);
  }
}
}  // namespace

std::vector<double> layer_load(int nx, int ny, int nz, const std::vector<double>& y, const std::vector<double>& r) {
  std::vector<double> load(std::size_t(ny), double(nx) * nz);
  for (std::size_t i = 0; i < y.size() && i < r.size(); ++i)
    for (int l = std::max(0, int(std::floor(y[i] - r[i]))); l <= std::min(ny - 1, int(std::floor(y[i] + r[i]))); ++l) {
      const double h = std::clamp(std::min(l + 1.0, y[i] + r[i]) - std::max(double(l), y[i] - r[i]), 0.0, 2 * r[i]);
      load[std::size_t(l)] += 2 * r[i] * r[i] * h;  // 4 r^3 over the height 2 r: ~ the sphere's volume (4.19 r^3)
    }
  return load;
}

double block_cost(const BlockDecomposition& b, const std::array<int, 3>& n, const std::vector<double>& layer_load) {
  double worst = 0;
  for (int cx = 0; cx < b.dims[0]; ++cx)
    for (int cy = 0; cy < b.dims[1]; ++cy)
      for (int cz = 0; cz < b.dims[2]; ++cz) {
        const int c[3] = {cx, cy, cz};
        double load = 0;
        for (int y = b.lo(1, cy); y < b.lo(1, cy) + b.count(1, cy); ++y)
          load += layer_load.empty() ? double(n[0]) * n[2] : layer_load[std::size_t(y)];
        // The block's share of each layer by node count (particles assumed even across x and z).
        load *= double(b.count(0, cx)) * b.count(2, cz) / (double(n[0]) * n[2]);
        if (b.dims[0] > 1) load *= kXCutFactor;
        double halo = 0;
        for (int a = 0; a < 3; ++a) {
          if (b.dims[a] == 1) continue;
          const double face = double(b.count(a == 0 ? 1 : 0, c[a == 0 ? 1 : 0])) * b.count(a == 2 ? 1 : 2, c[a == 2 ? 1 : 2]);
          halo += 2 * face * 5 * 4;  // both faces, 5 float populations per node
        }
        worst = std::max(worst, load + kHaloNodesPerByte * halo);
      }
  return worst;
}

BlockDecomposition decompose(const std::array<int, 3>& n, int ranks, const std::array<int, 3>& requested,
                             const std::vector<double>& layer_load) {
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
        BlockDecomposition c;
        c.dims = {px, py, ranks / (px * py)};
        if (!fits(n, c.dims)) continue;
        fill_starts(c, n);
        const double cost = block_cost(c, n, layer_load);
        if (cost < best) { best = cost; b = c; }
      }
    if (best == std::numeric_limits<double>::infinity())
      throw InputError("ranks", "= " + std::to_string(ranks) + " (mpirun -np): the " + lat +
                                    " lattice cannot be cut into that many blocks of at least " +
                                    std::to_string(kMinBlockNodes) + " nodes per axis; allowed: at most " +
                                    std::to_string((n[0] / kMinBlockNodes) * (n[1] / kMinBlockNodes) * (n[2] / kMinBlockNodes)) +
                                    " ranks with a grid whose factors fit");
  }
  fill_starts(b, n);
  return b;
}

}  // namespace bedlab::lbm
