// Incremental solid map (SolidMapper::remap): on a moving bed it must give exactly the node list a
// full map() gives (same cells, slot counts, particle ids, fractions bit for bit, per-cell node index,
// per-row node ranges and dropped fraction), while rebuilding only the rows of particles that moved.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "lbm/solid_map.h"

using namespace bedlab::lbm;
using bedlab::Vec3;

namespace {

void expect_same(const SolidNodes& a, const SolidNodes& b, int step) {
  ASSERT_EQ(a.size(), b.size()) << "step " << step;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const SolidNode &p = a.nodes[k], &q = b.nodes[k];
    ASSERT_EQ(p.cell, q.cell) << "step " << step << " node " << k;
    ASSERT_EQ(p.count, q.count) << "step " << step << " node " << k;
    for (int s = 0; s < int(p.count); ++s) {
      ASSERT_EQ(int(p.pid[s]), int(q.pid[s])) << "step " << step << " node " << k;
      ASSERT_EQ(std::memcmp(&p.eps[s], &q.eps[s], sizeof(float)), 0) << "step " << step << " node " << k;
    }
  }
  ASSERT_EQ(a.cell_node, b.cell_node) << "step " << step;
  ASSERT_EQ(a.row_node, b.row_node) << "step " << step;
  ASSERT_EQ(std::memcmp(&a.dropped_fraction, &b.dropped_fraction, sizeof(double)), 0) << "step " << step;
}

// The per-row node ranges the fused PSM sweep reads (SolidNodes::row_node): the nodes of row r
// are nodes[row_node[r] .. row_node[r + 1]), in increasing x, and they are exactly the row's cells
// that cell_node marks solid.
void expect_rows_indexed(const SolidNodes& n, const LatticeSpec& s, int step) {
  const std::size_t nx = std::size_t(s.nx), nrow = std::size_t(s.ny) * std::size_t(s.nz);
  ASSERT_EQ(n.row_node.size(), nrow + 1) << "step " << step;
  ASSERT_EQ(n.row_node.front(), 0u);
  ASSERT_EQ(n.row_node.back(), n.size());
  for (std::size_t r = 0; r < nrow; ++r) {
    std::size_t solid = 0;
    for (std::size_t x = 0; x < nx; ++x) solid += n.cell_node[r * nx + x] >= 0;
    ASSERT_EQ(n.row_node[r + 1] - n.row_node[r], solid) << "step " << step << " row " << r;
    for (std::uint32_t k = n.row_node[r]; k < n.row_node[r + 1]; ++k) {
      ASSERT_EQ(n.nodes[k].cell / nx, r) << "step " << step << " node " << k;
      ASSERT_EQ(n.cell_node[n.nodes[k].cell], std::int32_t(k)) << "step " << step << " node " << k;
      if (k > n.row_node[r]) ASSERT_LT(n.nodes[k - 1].cell, n.nodes[k].cell) << "step " << step << " node " << k;
    }
  }
}

// Dense, partly overlapping bed (slots overflow, sums > 1) on a box periodic in x and z and walled
// in y; each step a random third of the particles moves by up to 0.7 cell (some across the
// periodic seams, some change radius), the rest stays put.
void run_moving_bed(FractionMethod method) {
  LatticeSpec s;
  s.nx = 40; s.ny = 36; s.nz = 24;
  s.bc = {Bc::Periodic, Bc::Periodic, Bc::NoSlip, Bc::NoSlip, Bc::Periodic, Bc::Periodic};
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ux(0, s.nx), uy(2, s.ny - 2), uz(0, s.nz), ur(2.0, 4.0), step(-0.7, 0.7),
      coin(0, 1);
  std::vector<ParticleState> parts(200);
  for (auto& p : parts) p = {{ux(rng), uy(rng), uz(rng)}, {}, {}, ur(rng)};
  SolidMapOptions opt;
  opt.method = method;
  SolidMapper inc;
  SolidNodes ni;
  inc.map(s, parts, opt, ni);
  double dropped_seen = 0;
  int moved_total = 0;
  for (int it = 0; it < 12; ++it) {
    for (auto& p : parts) {
      if (coin(rng) > 1.0 / 3) continue;
      ++moved_total;
      p.x = p.x + Vec3{step(rng), step(rng), step(rng)};
      p.x.y = std::clamp(p.x.y, 1.0, s.ny - 1.0);
      if (coin(rng) < 0.1) p.r = ur(rng);
    }
    if (it == 5) parts[7].x.x = -0.3;  // across the periodic x seam
    inc.remap(s, parts, opt, ni);
    SolidMapper full;
    SolidNodes nf;
    full.map(s, parts, opt, nf);
    expect_same(ni, nf, it);
    expect_rows_indexed(nf, s, it);
    dropped_seen += nf.dropped_fraction;
  }
  // A step with nothing moved leaves the list as it is; one with everything moved is a full map.
  inc.remap(s, parts, opt, ni);
  for (auto& p : parts) p.x.x += 0.25;
  inc.remap(s, parts, opt, ni);
  SolidMapper full;
  SolidNodes nf;
  full.map(s, parts, opt, nf);
  expect_same(ni, nf, 99);
  EXPECT_GT(moved_total, 300);
  EXPECT_GT(dropped_seen, 0) << "the bed should overflow the slots somewhere";
  std::printf("incremental map (%s): %zu nodes, %d particle moves over 12 steps, identical to full maps\n",
              method == FractionMethod::ClosedForm ? "closed form" : "sampling", nf.size(), moved_total);
}

}  // namespace

TEST(SolidMapIncremental, EqualsFullMapOnMovingBedClosedForm) { run_moving_bed(FractionMethod::ClosedForm); }

TEST(SolidMapIncremental, EqualsFullMapOnMovingBedSampling) { run_moving_bed(FractionMethod::Sampling); }

// Lagged re-map (remap_distance > 0): the map is rebuilt only once some centre has moved more than the
// distance since the last map, and then from every particle's current centre. So no mapped centre
// lags its particle by more than the distance, the node list is exactly the full map of the mapped
// centres, and the number of maps follows from the fastest particle.
TEST(SolidMapIncremental, LaggedRemapKeepsEveryParticleWithinItsDistance) {
  LatticeSpec s;
  s.nx = 40; s.ny = 36; s.nz = 24;
  s.bc = {Bc::Periodic, Bc::Periodic, Bc::NoSlip, Bc::NoSlip, Bc::Periodic, Bc::Periodic};
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> ux(0, s.nx), uy(4, s.ny - 4), uz(0, s.nz), ur(2.0, 4.0), dir(-1, 1);
  std::vector<ParticleState> parts(150);
  std::vector<Vec3> vel(parts.size());
  double vmax = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    parts[i] = {{ux(rng), uy(rng), uz(rng)}, {}, {}, ur(rng)};
    Vec3 u{dir(rng), dir(rng), dir(rng)};
    u = u * (1 / std::sqrt(dot(u, u)));
    const double speed = 0.03 * double(i) / double(parts.size());  // cells per step, straight lines
    vel[i] = u * speed;
    vmax = std::max(vmax, speed);
  }
  SolidMapOptions opt;
  opt.method = FractionMethod::Sampling;
  opt.remap_distance = 0.1;
  SolidMapper lag;
  SolidNodes nl;
  lag.map_if_moved(s, parts, opt, nl);
  const int steps = 40;
  int maps = 0;
  for (int it = 0; it < steps; ++it) {
    for (std::size_t i = 0; i < parts.size(); ++i) parts[i].x = parts[i].x + vel[i];
    if (lag.map_if_moved(s, parts, opt, nl)) ++maps;
    const std::vector<ParticleState>& m = lag.last_mapped();
    ASSERT_EQ(m.size(), parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Vec3 d = parts[i].x - m[i].x;
      ASSERT_LE(std::sqrt(dot(d, d)), opt.remap_distance * (1 + 1e-12)) << "particle " << i << " step " << it;
    }
    SolidMapper full;
    SolidNodes nf;
    full.map(s, m, opt, nf);
    expect_same(nl, nf, it);
  }
  // The fastest particle exceeds the distance every floor(0.1 / vmax) + 1 steps.
  const int period = int(std::floor(opt.remap_distance / vmax)) + 1;
  EXPECT_EQ(maps, steps / period);
  std::printf("lagged re-map (0.1 cell, fastest particle %.4f cells per step): %d maps in %d steps, nodes equal the "
              "full map of the mapped centres\n", vmax, maps, steps);
}
