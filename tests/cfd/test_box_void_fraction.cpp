// The particle-centred box void fraction ("centred_box", cfd/particle_void_fraction.h): exact
// for spheres whose box holds them whole, and the same bits on one thread and on two.
#include <gtest/gtest.h>
#include <omp.h>

#include <numbers>
#include <random>

#include "cfd/particle_void_fraction.h"

namespace bedlab::cfd {
namespace {

constexpr double kD = 1e-3;  // particle diameter (m); bins of d / 2 as the gas effect uses

// A sparse lattice of 14^3 = 2744 spheres (above the parallel threshold), 3.5 d apart in a
// 49 mm cube of 3.0625 mm cells: no sphere reaches another's box, so each box holds exactly
// its own sphere and eps = 1 - V_p / V_cell.
TEST(BoxVoidFraction, BoxHoldingOneWholeSphereGivesItsVolumeFraction) {
  Grid g;
  g.n = {16, 16, 16};
  g.h = {49e-3 / 16, 49e-3 / 16, 49e-3 / 16};
  Particles p;
  p.resize(14 * 14 * 14);
  std::size_t n = 0;
  for (int k = 0; k < 14; ++k)
    for (int j = 0; j < 14; ++j)
      for (int i = 0; i < 14; ++i, ++n) {
        p.set_sphere(n, kD, 1000);
        p.pos[n] = Vec3{(1.75 + 3.5 * i) * kD, (1.75 + 3.5 * j) * kD, (1.75 + 3.5 * k) * kD};
      }
  BoxVoidFraction box;
  box.setup(g, 0.5 * kD);
  std::vector<double> eps;
  box.compute(p, 0.0, eps);
  const double expected = 1 - (std::numbers::pi / 6 * kD * kD * kD) / g.volume();
  for (std::size_t i = 0; i < p.size(); ++i) ASSERT_NEAR(eps[i], expected, 1e-12) << i;
}

// A random dense bed in the lower third of a Table 1-sized box with a few particles in the
// freeboard, computed on 1 and on 2 threads, twice (the second call, a lower bed, over the
// first's tables), and the lower bed alone.
TEST(BoxVoidFraction, SameBitsOnOneAndTwoThreads) {
  Grid g;
  g.n = {10, 21, 2};
  g.h = {0.0288 / 10, 0.0576 / 21, 0.0054 / 2};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  Particles p;
  p.resize(4000);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.set_sphere(i, kD * (0.95 + 0.1 * u(rng)), 1000);
    const double top = i % 100 == 0 ? 0.0576 : 0.02;
    p.pos[i] = Vec3{0.0288 * u(rng), top * u(rng), 0.0054 * u(rng)};
  }
  auto run = [&](int threads, const Particles& q) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    BoxVoidFraction box;
    box.setup(g, 0.5 * kD);
    std::vector<double> e1, e2;
    box.compute(p, 0.3, e1);
    box.compute(q, 0.3, e2);
    omp_set_num_threads(saved);
    e1.insert(e1.end(), e2.begin(), e2.end());
    return e1;
  };
  Particles low = p;  // the second call: every particle in the bottom half of its height
  for (auto& x : low.pos) x.y *= 0.5;
  const std::vector<double> a = run(1, low), b = run(2, low);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  BoxVoidFraction fresh;  // the second call alone: what the first left above the bed is never read
  fresh.setup(g, 0.5 * kD);
  std::vector<double> c;
  fresh.compute(low, 0.3, c);
  for (std::size_t i = 0; i < c.size(); ++i) ASSERT_EQ(c[i], a[p.size() + i]) << i;
  double mean = 0;
  for (std::size_t i = 0; i < p.size(); ++i) mean += a[i] / p.size();
  EXPECT_LT(mean, 0.75);  // a dense bed was measured, not only freeboard
}

}  // namespace
}  // namespace bedlab::cfd
