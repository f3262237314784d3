// Block decomposition of a lattice over ranks (core/lbm/block_decomposition.h): the blocks tile the
// lattice, a requested grid that does not fit is refused naming the field, and the automatic grid
// follows the measured costs (docs/performance.md: on the Table 1 box a z cut beat y and x cuts).
#include <gtest/gtest.h>

#include <numeric>

#include "common/errors.h"
#include "lbm/block_decomposition.h"

using namespace bedlab;
using namespace bedlab::lbm;

TEST(BlockDecomposition, BlocksTileTheLatticeAndDifferByOneNodeAtMost) {
  const std::array<int, 3> n{101, 37, 12};
  const BlockDecomposition b = decompose(n, 6, {3, 2, 1});
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(b.lo(a, 0), 0);
    EXPECT_EQ(b.start[a].back(), n[a]);
    int lo = n[a], hi = 0;
    for (int c = 0; c < b.dims[a]; ++c) {
      lo = std::min(lo, b.count(a, c));
      hi = std::max(hi, b.count(a, c));
    }
    EXPECT_LE(hi - lo, 1) << "axis " << a;
  }
}

TEST(BlockDecomposition, AGridThatDoesNotFitIsRefusedNamingTheField) {
  try {
    decompose({16, 40, 12}, 8, {8, 1, 1});  // 2-node blocks along x
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--mpi-grid");
    EXPECT_NE(std::string(e.what()).find("thinner than 3 nodes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(decompose({16, 40, 12}, 4, {3, 1, 1}), InputError);  // 3 ranks asked, 4 run
  try {
    decompose({5, 5, 5}, 2, {0, 0, 0});  // no axis holds two blocks of 3
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "ranks");
  }
}

TEST(BlockDecomposition, TheTable1BedIsCutAcrossItsThicknessNotAlongXOrAcrossTheBed) {
  // 256 x 522 x 48 nodes (N = 8, 8 layers below the floor), the settled bed in the lower 26 mm:
  // each of its layers costs about twice a layer of gas.
  const std::array<int, 3> n{256, 522, 48};
  std::vector<double> load(522, 256.0 * 48);
  for (int y = 8; y < 8 + 231; ++y) load[std::size_t(y)] *= 1.58;  // solid fraction 0.58
  for (int p : {2, 4}) {
    const BlockDecomposition b = decompose(n, p, {0, 0, 0}, load);
    EXPECT_EQ(b.dims[0], 1) << p << " ranks: an x cut ran at 0.45 of a z cut";
    EXPECT_EQ(b.dims[2], p) << p << " ranks";
    // The estimate itself: the y cut loads its lower block with the bed, more than the z cut does.
    BlockDecomposition y = decompose(n, p, {1, p, 1}, load), z = decompose(n, p, {1, 1, p}, load);
    EXPECT_GT(block_cost(y, n, load), block_cost(z, n, load));
  }
  // Without a bed a y cut costs as little as any: the least halo then wins (the y face is small).
  const BlockDecomposition e = decompose(n, 2, {0, 0, 0});
  EXPECT_EQ(e.dims[1], 2);
}
