// Void-fraction mappings: exact sphere segments, volume conservation, clamping.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "cfd/void_fraction.h"
#include "cfd_test_util.h"

namespace bedlab::cfd {
namespace {


Grid table1_grid() {
  Grid g;
  g.n = {10, 20, 2};
  g.h = {0.0288 / 10, 0.0576 / 20, 0.0054 / 2};
  return g;
}

TEST(SphereSegment, MatchesCapVolume) {
  const double r = 1.0;
  EXPECT_DOUBLE_EQ(sphere_fraction_below(0, r), 0.5);
  EXPECT_DOUBLE_EQ(sphere_fraction_below(-r, r), 0.0);
  EXPECT_DOUBLE_EQ(sphere_fraction_below(2 * r, r), 1.0);
  // A cap of height 0.8 r: pi h^2 (3r - h) / 3 over 4/3 pi r^3 = 0.64 * 2.2 / 4 = 0.352.
  EXPECT_NEAR(1 - sphere_fraction_below(0.2 * r, r), 0.352, 1e-14);
  for (double s : {0.1, 0.37, 0.9}) EXPECT_NEAR(sphere_fraction_below(s, r) + sphere_fraction_below(-s, r), 1, 1e-14);
}

TEST(Mapping, DividedSplitsAStraddlingSphereByTheCap) {
  Grid g = table1_grid();
  Particles p;
  p.resize(1);
  p.set_sphere(0, test::kD, 1000);
  const double r = 0.5 * test::kD;
  p.pos[0] = Vec3{g.h[0] - 0.2 * r, 0.5 * g.h[1], 0.5 * g.h[2]};  // crosses the plane x = h only
  std::vector<CellShare> s;
  map_particles(g, Mapping::divided, p, s);
  ASSERT_EQ(s[0].n, 2);
  double w1 = 0;
  for (int k = 0; k < s[0].n; ++k)
    if (s[0].cell[k] == g.cell(1, 0, 0)) w1 = s[0].w[k];
  EXPECT_NEAR(w1, 0.352, 1e-12);
  map_particles(g, Mapping::centre, p, s);
  ASSERT_EQ(s[0].n, 1);
  EXPECT_EQ(s[0].cell[0], g.cell(0, 0, 0));
}

TEST(Mapping, BothMappingsConserveParticleVolume) {
  Grid g = table1_grid();
  Particles p;
  p.resize(3000);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ux(0, 0.0288), uy(0, 0.0576), uz(0, 0.0054), ud(0.855e-3, 0.945e-3);
  double vtot = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {  // includes spheres overlapping the walls
    p.set_sphere(i, ud(rng), 1000);
    p.pos[i] = Vec3{ux(rng), uy(rng), uz(rng)};
    vtot += 4.0 / 3.0 * std::numbers::pi * std::pow(p.radius[i], 3);
  }
  for (Mapping m : {Mapping::divided, Mapping::centre}) {
    std::vector<CellShare> s;
    std::vector<double> vs;
    map_particles(g, m, p, s);
    solid_volume(g, p, s, vs);
    double sum = 0;
    for (double v : vs) sum += v;
    EXPECT_NEAR(sum / vtot, 1.0, 1e-12);
  }
}

TEST(Mapping, OverPackedCellClampsWithoutNaNAndEmptyCellIsOne) {
  Grid g = table1_grid();
  Particles p;
  p.resize(60);  // 60 spheres of 0.9 mm in one 2.88 x 2.88 x 2.7 mm cell: V_solid / V_cell = 1.02
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.set_sphere(i, test::kD, 1000);
    p.pos[i] = Vec3{0.5 * g.h[0], 0.5 * g.h[1], 0.5 * g.h[2]};
  }
  std::vector<CellShare> s;
  std::vector<double> vs, eps;
  map_particles(g, Mapping::divided, p, s);
  solid_volume(g, p, s, vs);
  EXPECT_GT(vs[0], g.volume());
  EXPECT_EQ(void_fraction(g, vs, 0.3, eps), 1);
  EXPECT_DOUBLE_EQ(eps[0], 0.3);
  for (int c = 1; c < g.cells(); ++c) EXPECT_DOUBLE_EQ(eps[c], 1.0);
  vs[1] = std::nan("");  // a NaN volume also clamps instead of propagating
  void_fraction(g, vs, 0.3, eps);
  EXPECT_DOUBLE_EQ(eps[1], 0.3);
}

TEST(Mapping, ParticlesOutsideTheBoxAreNotCoupled) {
  Grid g = table1_grid();
  Particles p;
  p.resize(1);
  p.set_sphere(0, test::kD, 1000);
  p.pos[0] = Vec3{0.01, 0.06, 0.002};  // above the top (0.0576)
  std::vector<CellShare> s;
  map_particles(g, Mapping::divided, p, s);
  EXPECT_EQ(s[0].n, 0);
}

}  // namespace
}  // namespace bedlab::cfd
