// Size distribution (Kolmogorov-Smirnov against the seed's P(d)) and the packing generators.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "dem/packing.h"
#include "dem/py_random.h"
#include "dem/size_distribution.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::dem;

namespace {
// KS statistic of `n` samples against the analytic CDF; critical value at alpha = 1 %:
// 1.628 / sqrt(n).
template <class Cdf>
double ks(SizeDistribution sd, int n, Cdf cdf) {
  PyRandom rng(12345);
  std::vector<double> d(n);
  for (double& x : d) x = sample_diameter(sd, 0.9e-3, rng);
  std::sort(d.begin(), d.end());
  double D = 0;
  for (int i = 0; i < n; ++i) D = std::max({D, std::abs(cdf(d[i]) - double(i) / n), std::abs(cdf(d[i]) - double(i + 1) / n)});
  return D;
}
}  // namespace

TEST(Sizes, PaperDistributionKS) {
  SizeDistribution sd;  // "paper", [0.95, 1.05] d
  const double lo = 0.95 * 0.9e-3, hi = 1.05 * 0.9e-3;
  // F(d) = int_lo^d (2/x^3) lo^2 hi^2 / (hi^2 - lo^2) dx = lo^2 hi^2 / (hi^2 - lo^2) (1/lo^2 - 1/d^2)
  auto cdf = [&](double d) { return lo * lo * hi * hi / (hi * hi - lo * lo) * (1 / (lo * lo) - 1 / (d * d)); };
  const int n = 200000;
  const double D = ks(sd, n, cdf);
  std::printf("KS paper: D = %.4f (critical %.4f)\n", D, 1.628 / std::sqrt(n));
  EXPECT_LT(D, 1.628 / std::sqrt(n));
}

TEST(Sizes, UniformAndMono) {
  SizeDistribution sd;
  sd.kind = "uniform";
  const double lo = 0.95 * 0.9e-3, hi = 1.05 * 0.9e-3;
  const int n = 20000;
  EXPECT_LT(ks(sd, n, [&](double d) { return (d - lo) / (hi - lo); }), 1.628 / std::sqrt(n));
  sd.kind = "mono";
  PyRandom rng(1);
  EXPECT_EQ(sample_diameter(sd, 0.9e-3, rng), 0.9e-3);
  sd.kind = "lognormal";
  EXPECT_THROW(sample_diameter(sd, 0.9e-3, rng), InputError);
}

TEST(Sizes, PyRandomMatchesCPython) {
  // python3: random.seed(20240607); random.random() ... (values printed by CPython 3).
  PyRandom rng(20240607);
  EXPECT_DOUBLE_EQ(rng.uniform(0.855e-3, 0.945e-3), 0.0009056585989816165);
  EXPECT_DOUBLE_EQ(rng.uniform(-0.05, 0.05), 0.005031279120972766);
}

namespace {
Scene peers_scene() {
  Scene s;
  s.box_m = {28.8e-3, 57.6e-3, 5.4e-3};
  s.particles.count = 6144;
  s.particles.sizes.kind = "uniform";
  s.packing.kind = "lattice";
  s.packing.seed = 20240607;
  s.packing.lattice_spacing_m = {0.96e-3, 0.96e-3, 1.08e-3};
  s.packing.initial_speed_m_per_s = 0.05;
  return s;
}
}  // namespace

TEST(Packing, LatticeReproducesPeersGenData) {
  // gen_data.py (CPython) gives for atoms 1 and 3: d, x, y, z, vx, vy, vz below.
  Particles p;
  build_packing(peers_scene(), p);
  ASSERT_EQ(p.size(), 6144u);
  EXPECT_NEAR(2 * p.radius[0], 0.0009056585989816165, 1e-18);
  EXPECT_NEAR(p.vel[0].z, 0.010791534371388758, 1e-15);
  EXPECT_NEAR(2 * p.radius[2], 0.0008803660060623332, 1e-18);
  EXPECT_NEAR(p.vel[2].x, 0.040876152858977555, 1e-15);
  EXPECT_NEAR(p.pos[2].x, 2.5 * 0.96e-3, 1e-15);
  EXPECT_NEAR(p.pos[2].y, 0.48e-3, 1e-15);
  double ymax = 0;
  for (const Vec3& x : p.pos) ymax = std::max(ymax, x.y);
  EXPECT_NEAR(ymax, 40.5 * 0.96e-3, 1e-12);  // 41 layers, top layer partly filled
}

TEST(Packing, RandomFillIsLooseNonOverlappingAndDeterministic) {
  Scene s = peers_scene();
  s.packing.kind = "random_fill";
  s.particles.sizes.kind = "paper";
  s.particles.count = 2000;
  s.packing.seed = 3;
  Particles p, q;
  build_packing(s, p);
  build_packing(s, q);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.pos[i].x, q.pos[i].x);
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(p.pos[i][a], p.radius[i]);
      ASSERT_LE(p.pos[i][a], s.box_m[a] - p.radius[i]);
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Vec3 d = p.pos[i] - p.pos[j];
      ASSERT_GE(norm(d), p.radius[i] + p.radius[j]) << i << " " << j;
    }
}

TEST(Packing, TooManyParticlesNamesCountAndMax) {
  Scene s = peers_scene();
  s.packing.kind = "random_fill";
  s.packing.fill_height_m = 5e-3;   // room for ~ 0.35 * 778 mm^3 / 0.38 mm^3 ~ 700 spheres
  s.particles.count = 6144;
  Particles p;
  try {
    build_packing(s, p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "particles.count");
    EXPECT_NE(std::string(e.what()).find("only "), std::string::npos) << e.what();
  }
  s.packing.kind = "lattice";
  s.packing.lattice_spacing_m = {0.5e-3, 0.96e-3, 1.08e-3};
  EXPECT_THROW(build_packing(s, p), InputError);
}
