// The AA streaming pattern of `bench lbm --aa` (bench/lbm/aa_lattice.h) against the solver's
// two-lattice sweep (core/lbm/lattice.h) on a periodic box: from the same random post-collision
// state, after an even number of steps the two hold the same populations to round-off (the same
// relax() on the same pulled values; the compiler contracts the two loops' multiply-adds
// differently, so not bit for bit): within 32 machine epsilons of the largest population after 10
// steps, in float and double, BGK and TRT. A box of odd sizes and one of x = 3 cells exercise the
// wrapped edges; a shear wave checks that the comparison sees motion. With half storage the two
// agree within the rounding of each stored population.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include "aa_lattice.h"
#include "lbm/lattice.h"

using namespace bedlab;
using namespace bedlab::lbm;

namespace {

// S: the AA lattice's storage. IEEE half (bench::Half) rounds every stored population to 11
// significant bits once per step (unit roundoff 2^-11 of the value, 2^-25 absolute in the subnormal
// range); the collision does not amplify an error, so after k steps the difference stays within
// k such roundings of the largest population.
template <class T, class S = T>
void compare(int nx, int ny, int nz, Collision c, int steps) {
  constexpr bool half = std::is_same_v<S, bench::Half>;
  SCOPED_TRACE(std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz) +
               (c == Collision::BGK ? " BGK " : " TRT ") + (sizeof(T) == 4 ? "float" : "double") +
               (half ? ", half storage" : ""));
  LatticeSpec s;
  s.nx = nx;
  s.ny = ny;
  s.nz = nz;
  s.collision = c;
  s.tau = 0.53;
  s.trt_magic = 0.01;
  Lattice<T> two(s);
  const std::size_t n = std::size_t(nx) * ny * nz;
  std::vector<double> g0(std::size_t(Q) * n);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  for (int i = 0; i < Q; ++i)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
          const double ux = 0.05 * std::sin(2 * M_PI * y / ny);  // shear wave u_x(y) plus noise
          const double eu = EX[i] * ux;
          g0[std::size_t(i) * n + two.cell(x, y, z)] = W[i] * (3 * eu + 4.5 * eu * eu - 1.5 * ux * ux) + noise(rng) * W[i];
        }
  two.import_state(g0, 0);
  bench::AaLattice<T, S> aa(nx, ny, nz, two.rates(), c);
  aa.import_post_collision(g0);
  for (int k = 0; k < steps; ++k) {
    two.step();
    aa.step();
  }
  std::vector<double> a, b;
  two.export_state(a);
  aa.export_post_collision(b);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  double moved = 0, worst = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    differ += std::memcmp(&a[k], &b[k], sizeof(double)) != 0;
    worst = std::max(worst, std::abs(a[k] - b[k]));
    moved = std::max(moved, std::abs(a[k] - g0[k]));
  }
  double scale = 0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  const double bound = half ? (steps + 1) * (std::ldexp(1.0, -11) * scale + std::ldexp(1.0, -25))
                            : 32 * std::numeric_limits<T>::epsilon() * scale;
  EXPECT_LE(worst, bound) << differ << " populations differ after " << steps << " steps";
  std::printf("  %zu of %zu populations differ in their last bits, by up to %.3g (bound %.3g)\n", differ, a.size(),
              worst, bound);
  EXPECT_GT(moved, 1e-4) << "the state did not change: the comparison would show nothing";
  if (half) EXPECT_GT(worst, 32 * std::numeric_limits<float>::epsilon() * scale) << "not stored as half";
}

}  // namespace

TEST(AaPattern, EqualsTheTwoLatticeSweepToRoundOff) {
  for (Collision c : {Collision::BGK, Collision::TRT}) {
    compare<float>(20, 12, 7, c, 10);
    compare<double>(20, 12, 7, c, 10);
    compare<float>(3, 5, 4, c, 6);  // every x node is an edge node
  }
}

TEST(AaPattern, HalfStorageStaysWithinItsRoundingOfTheFloatSweep) {
  for (Collision c : {Collision::BGK, Collision::TRT}) {
    compare<float, bench::Half>(40, 12, 7, c, 10);  // 16-wide conversions and the scalar tail
    compare<float, bench::Half>(3, 5, 4, c, 6);
  }
}

TEST(AaPattern, OddStepCountIsNotExported) {
  LatticeSpec s;
  Lattice<float> two(s);
  bench::AaLattice<float> aa(4, 4, 4, two.rates(), Collision::BGK);
  aa.step();
  std::vector<double> g;
  EXPECT_THROW(aa.export_post_collision(g), std::logic_error);
}
