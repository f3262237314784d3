// Sampled solid fractions (FractionMethod::Sampling): the map's row-wise path (vectorised cube
// classes, the sample plane computed once per row entry) against an independent brute-force count
// of the s^3 sub-cell midpoints inside the sphere, evaluated in long double; and the sampled sphere
// volume against 4/3 pi r^3.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "lbm/solid_map.h"

using namespace bedlab::lbm;
using bedlab::Vec3;

namespace {

// Sub-cell midpoints of the unit cube at offset (dx, dy, dz) inside radius r, counted directly.
int brute_count(double dx, double dy, double dz, double r, int s) {
  int in = 0;
  const long double h = 1.0L / s, R2 = (long double)r * r;
  for (int k = 0; k < s; ++k)
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) {
        const long double px = dx - 0.5L + (i + 0.5L) * h, py = dy - 0.5L + (j + 0.5L) * h,
                          pz = dz - 0.5L + (k + 0.5L) * h;
        in += px * px + py * py + pz * pz <= R2;
      }
  return in;
}

}  // namespace

TEST(SolidMapSampling, NodeFractionsEqualBruteForceSampleCounts) {
  // Separate spheres (no shared nodes, so no slot limit or sum > 1 scaling) at random sub-cell
  // positions and radii; every node's eps must be count / s^3 of the brute-force count (a sample
  // exactly on the sphere surface to within rounding may flip: at most 1 sample, in at most 1 in
  // 10^4 cubes).
  for (int s : {2, 4, 5}) {
    LatticeSpec spec;
    spec.nx = 52; spec.ny = 40; spec.nz = 20;
    spec.bc = {Bc::NoSlip, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip, Bc::NoSlip};
    std::mt19937_64 rng(3 + s);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<ParticleState> parts;
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 3; ++b)
        parts.push_back({{6 + 12.0 * a + u(rng), 7 + 12.0 * b + u(rng), 10 + u(rng)}, {}, {}, 2.5 + 2 * u(rng)});
    SolidMapOptions opt;
    opt.method = FractionMethod::Sampling;
    opt.samples_per_axis = s;
    SolidMapper m;
    SolidNodes nodes;
    m.map(spec, parts, opt, nodes);
    ASSERT_GT(nodes.size(), 1000u);
    int flips = 0, cut = 0;
    std::vector<double> vol(parts.size(), 0.0);
    for (const SolidNode& n : nodes.nodes) {
      ASSERT_EQ(int(n.count), 1);
      const int x = int(n.cell % 52), y = int(n.cell / 52 % 40), z = int(n.cell / (52 * 40));
      const ParticleState& p = parts[std::size_t(int(n.pid[0]))];
      const int c = brute_count(x + 0.5 - p.x.x, y + 0.5 - p.x.y, z + 0.5 - p.x.z, p.r, s);
      const long got = std::lround(double(n.eps[0]) * s * s * s);  // eps is a float of count / s^3
      if (c != s * s * s) ++cut;
      EXPECT_LE(std::abs(got - c), 1) << "s " << s << " cell " << n.cell;
      if (n.eps[0] != float(double(c) / (s * s * s))) ++flips;
      vol[std::size_t(int(n.pid[0]))] += n.eps[0];
    }
    EXPECT_LE(flips, 1 + cut / 10000) << "s " << s;
    // Sampled volume: 4/3 pi r^3 within the lattice-point counting error of a sphere of R = r s
    // sample spacings (relative error below R^-3/2: < 3.5 % for R >= 10, so s = 4 and 5 only).
    for (std::size_t q = 0; q < parts.size() && s >= 4; ++q) {
      const double v = 4.0 / 3.0 * std::numbers::pi * std::pow(parts[q].r, 3);
      EXPECT_NEAR(vol[q] / v, 1.0, 0.035) << "s " << s << " particle " << q;
    }
  }
}
