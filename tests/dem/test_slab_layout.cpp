// The pieces of the DEM in slabs that need no MPI (core/dem_mpi, dem/neighbor_list.h): the slab
// of a coordinate on and past the bounds, the automatic axis, the refusal of thin slabs, the
// neighbour list's ghosts (no pair of two ghosts) and the history records it takes from migrants.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "common/errors.h"
#include "dem/neighbor_list.h"
#include "dem/packing.h"
#include "dem_mpi/slab_layout.h"
#include "scene/scene.h"

using namespace bedlab;

namespace {
Scene table1_box() {
  Scene s;
  s.box_m = {28.8e-3, 57.6e-3, 5.4e-3};
  s.particles.diameter_m = 0.9e-3;
  return s;
}
Particles spheres(int n, double d) {
  Particles p;
  p.resize(n);
  for (int i = 0; i < n; ++i) {
    p.set_sphere(i, d, 1000);
    p.id[i] = i;
  }
  return p;
}
}  // namespace

TEST(SlabLayout, OwnerFollowsTheBoundsAndClampsOutside) {
  Scene s = table1_box();
  const Particles p = spheres(2, 0.9e-3);
  const dem_mpi::SlabLayout l = dem_mpi::make_layout(s, p, 0, 7);
  EXPECT_DOUBLE_EQ(l.ghost_cut, 0.9e-3 + 0.15 * 0.9e-3);  // largest diameter + the default skin
  for (int r = 0; r < 7; ++r) {
    EXPECT_EQ(l.owner(l.lower(r)), r) << r;  // a slab holds its lower bound
    if (r > 0) EXPECT_EQ(l.owner(std::nextafter(l.lower(r), 0.0)), r - 1) << r;
  }
  EXPECT_EQ(l.owner(-1.0), 0);
  EXPECT_EQ(l.owner(s.box_m.x), 6);
  EXPECT_EQ(l.owner(1.0), 6);
  EXPECT_EQ(l.owner(std::numeric_limits<double>::quiet_NaN()), 0);
}

TEST(SlabLayout, AutomaticAxisIsTheLongestAcrossGravity) {
  Scene s = table1_box();  // gravity -y: x (28.8 mm) over z (5.4 mm)
  EXPECT_EQ(dem_mpi::auto_axis(s), 0);
  s.box_m = {5.4e-3, 57.6e-3, 28.8e-3};
  EXPECT_EQ(dem_mpi::auto_axis(s), 2);
  s.gravity_m_per_s2 = {0, 0, 0};  // no gravity: the longest
  EXPECT_EQ(dem_mpi::auto_axis(s), 1);
}

TEST(SlabLayout, SlabsThinnerThanTheCutOffAreRefusedWithTheAllowedRanks) {
  Scene s = table1_box();
  const Particles p = spheres(3, 0.945e-3);  // cut-off 0.945 + 0.135 = 1.08 mm: 26 slabs of 28.8 mm
  EXPECT_NO_THROW(dem_mpi::make_layout(s, p, 0, 26));
  try {
    dem_mpi::make_layout(s, p, 0, 27);
    FAIL() << "27 slabs of 1.067 mm accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--dem-decomposition");
    EXPECT_NE(std::string(e.what()).find("allowed: mpirun -np 1..26"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dem_mpi::make_layout(s, p, 2, 6), InputError);  // z: slabs of 0.9 mm
  EXPECT_THROW(dem_mpi::parse_mode("cubes"), InputError);
  EXPECT_EQ(dem_mpi::parse_mode("slab:y"), dem_mpi::Mode::slab_y);
}

TEST(NeighborsWithGhosts, NoPairOfTwoGhostsAndTheOthersAsWithoutGhosts) {
  Scene s;
  s.box_m = {8e-3, 16e-3, 4e-3};
  s.particles.count = 350;
  s.packing.kind = "random_fill";
  s.packing.seed = 11;
  Particles p;
  dem::build_packing(s, p);
  const double skin = 0.15 * 0.9e-3;
  auto pairs = [&](const dem::NeighborList& nl) {
    std::set<std::pair<std::int64_t, std::int64_t>> out;
    for (std::size_t a = 0; a < nl.size(); ++a)
      for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
        const auto i = p.id[nl.perm[a]], j = p.id[nl.perm[nl.nbr[k]]];
        out.insert({std::min(i, j), std::max(i, j)});
      }
    return out;
  };
  dem::NeighborList all, part;
  all.configure(s.box_m, skin);
  part.configure(s.box_m, skin);
  all.build(p, 2);
  p.n_local = 200;  // the last 150 are ghosts
  part.build(p, 2);
  std::size_t expected = 0, ghost_pairs = 0;
  for (const auto& [i, j] : pairs(all)) {
    const bool both_ghosts = i >= 200 && j >= 200;  // (ids = indices here)
    expected += !both_ghosts;
    EXPECT_EQ(pairs(part).count({i, j}), both_ghosts ? 0u : 1u) << i << " " << j;
  }
  for (const auto& [i, j] : pairs(part)) ghost_pairs += j >= 200;
  EXPECT_EQ(pairs(part).size(), expected);
  EXPECT_GT(ghost_pairs, 0u);  // owned-ghost pairs are listed
}

TEST(NeighborsWithGhosts, CarriedHistoryFillsThePairsTheListHadNot) {
  Scene s;
  s.box_m = {8e-3, 16e-3, 4e-3};
  Particles p = spheres(3, 0.9e-3);
  p.pos = {{2e-3, 2e-3, 2e-3}, {2.8e-3, 2e-3, 2e-3}, {3.6e-3, 2e-3, 2e-3}};  // pairs (0,1), (1,2) touch
  dem::NeighborList nl;
  nl.configure(s.box_m, 0.15 * 0.9e-3);
  nl.build(p, 1);
  auto shear_of = [&](std::int64_t lo, std::int64_t hi) {
    for (std::size_t a = 0; a < nl.size(); ++a)
      for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
        const auto i = p.id[nl.perm[a]], j = p.id[nl.perm[nl.nbr[k]]];
        if (i == lo && j == hi) return nl.shear[k];
        if (i == hi && j == lo) return -nl.shear[k];
      }
    return Vec3{-1, -1, -1};
  };
  for (std::size_t a = 0; a < nl.size(); ++a)  // the list's own history of (0, 1)
    for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k)
      if (std::min(p.id[nl.perm[a]], p.id[nl.perm[nl.nbr[k]]]) == 0)
        nl.shear[k] = p.id[nl.perm[a]] == 0 ? Vec3{1e-6, 0, 0} : Vec3{-1e-6, 0, 0};
  // Carried: (0, 1) (the list's own wins) and (1, 2) (taken), oriented lower -> higher id.
  nl.build(p, 1, {0, 1, 5e-6, 0, 0, 1, 2, 0, 3e-6, 0});
  EXPECT_EQ(shear_of(0, 1).x, 1e-6);
  EXPECT_EQ(shear_of(1, 2).y, 3e-6);
  EXPECT_EQ(shear_of(2, 1).y, -3e-6);
}
