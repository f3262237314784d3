// The decomposed DEM (core/dem_mpi) on the ranks of mpiexec against the same run replicated,
// which every rank also steps (the independent reference: the one-rank code path):
//  - two streams of particles colliding across the cut: every particle owned by exactly one
//    rank at every step, ghosts the same bits as their owners, trajectories within round-off;
//  - a loaded wedge of particles sliding across the cut on a frictional floor: its persistent
//    contacts keep their tangential history through the migrations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "dem/contact_effect.h"
#include "dem_mpi/decomposed_dem.h"
#include "dem_mpi/slab_exchange.h"
#include "engine/simulation.h"
#include "parallel/comm.h"
#include "scene/scene.h"

using namespace bedlab;

namespace {

Scene settle_scene(const std::vector<std::string>& overrides) {
  return load_scene_file(std::string(BEDLAB_SOURCE_DIR) + "/resources/scenes/paper-table1-settle.json", overrides);
}

// The two runs: `dd` decomposed into slabs (the default for a DEM-only scene on P ranks), `ref`
// replicated (every rank steps every particle, as one process does).
struct Pair {
  std::unique_ptr<Simulation> dd, ref;
  Pair(const Scene& s, const Particles& p, dem_mpi::Mode mode = dem_mpi::Mode::automatic) {
    dem_mpi::set_requested_mode(dem_mpi::Mode::replicated);
    ref = std::make_unique<Simulation>(s, p);
    dem_mpi::set_requested_mode(mode);
    dd = std::make_unique<Simulation>(s, p);
    dem_mpi::set_requested_mode(dem_mpi::Mode::automatic);
  }
};

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

dem::ContactEffect* contacts_of(Simulation& sim) {
  for (const auto& e : sim.effects())
    if (auto* c = dynamic_cast<dem::ContactEffect*>(e.get())) return c;
  return nullptr;
}

// Largest |position difference| between the decomposed run (gathered) and the reference, the
// same on every rank.
double worst_position_difference(Simulation& dd, const Simulation& ref) {
  const Particles all = dd.decomposed_dem()->gather(dd.particles(), true);
  const Particles& r = ref.particles();
  double worst = all.size() == r.size() ? 0 : 1e300;
  for (std::size_t i = 0; i < std::min(all.size(), r.size()); ++i) {
    if (all.id[i] != r.id[i]) return 1e300;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(all.pos[i][c] - r.pos[i][c]));
  }
  return worst;
}

}  // namespace

// Two blocks of 360 frictional spheres each (the Table 1 material, d within +-5 %) on a lattice of
// 1.3 d x 2 d x 1.6 d in the walled Table 1 box without gravity, offset by d in y and 0.8 d in z,
// one left of the cut (x = 14.4 mm) moving at +1 m/s, one right of it at -1 m/s: the streams meet
// on the cut in grazing collisions, pass into each other, and particles cross it at most rebuilds.
TEST(MpiDem, CollidingStreamsAcrossTheCut) {
  ASSERT_EQ(parallel::size(), 2);
  Scene s = settle_scene({"particles.count=720", "gravity_m_per_s2=[0,0,0]"});
  const double d = s.particles.diameter_m, a = 1.3 * d, half = 0.5 * s.box_m.x;
  Particles p;
  p.resize(720);
  std::size_t n = 0;
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 20; ++j)
        for (int k = 0; k < 3; ++k, ++n) {
          p.set_sphere(n, d * (0.95 + 0.1 * double((7 * n) % 11) / 10), s.particles.density_kg_per_m3);
          p.id[n] = static_cast<std::int64_t>(n);
          const double jitter = 0.4 * d * double((37 * n) % 19) / 19;  // crossings spread over the steps
          const double x = side == 0 ? half - 0.7 * d - i * a - jitter : half + 0.7 * d + i * a + jitter;
          p.pos[n] = {x, d + (2 * j + side) * d, (1 + 1.6 * k + 0.8 * side) * d};
          p.vel[n] = {side == 0 ? 1.0 : -1.0, 0.01 * ((n % 5) - 2.0), 0};
        }
  Pair run(s, p, dem_mpi::Mode::slab_x);  // (without gravity the automatic axis is the longest, y)
  ASSERT_NE(run.dd->decomposed_dem(), nullptr);
  ASSERT_EQ(run.ref->decomposed_dem(), nullptr);
  EXPECT_EQ(run.dd->decomposed_dem()->exchange().layout().axis, 0);
  const int steps = 3000;  // 6.6 ms: each stream moves 6.6 mm, about half its depth
  std::vector<int> owner_before(p.size(), -1);
  long long migrations = 0, bad_owner = 0, bad_ghost_pos = 0, bad_ghost = 0, steps_with_migration = 0;
  double worst = 0;
  for (int k = 0; k < steps; ++k) {
    run.dd->step();
    run.ref->step();
    Particles& q = run.dd->particles();
    // Ownership: the owned ids of all ranks, each id once.
    const Particles all = run.dd->decomposed_dem()->gather(q, true);
    std::vector<double> mine;
    for (std::size_t i = 0; i < q.n_local; ++i) mine.insert(mine.end(), {double(q.id[i]), double(parallel::rank())});
    const std::vector<double> owners = dem_mpi::SlabExchange::gather_records(mine, 2, 1);  // by id, repeats dropped
    long long owned = static_cast<long long>(q.n_local);
    parallel::allreduce_sum(&owned, 1);
    bad_owner += owned != static_cast<long long>(p.size()) || owners.size() != 2 * p.size();
    long long moved_now = 0;
    for (std::size_t j = 0; j + 1 < owners.size(); j += 2) {
      const auto id = static_cast<std::size_t>(owners[j]);
      const int r = static_cast<int>(owners[j + 1]);
      bad_owner += id >= p.size() || (j / 2 != id);
      if (id < p.size()) {
        if (owner_before[id] >= 0 && owner_before[id] != r) ++moved_now;
        owner_before[id] = r;
      }
    }
    migrations += moved_now;
    steps_with_migration += moved_now > 0;
    // Ghosts: the positions the forces saw are their owners' bits; after a forward exchange the
    // velocities and angular velocities too.
    std::map<std::int64_t, std::size_t> at;
    for (std::size_t i = 0; i < all.size(); ++i) at[all.id[i]] = i;
    for (std::size_t g = q.n_local; g < q.size(); ++g) bad_ghost_pos += !same_bits(q.pos[g], all.pos[at.at(q.id[g])]);
    run.dd->decomposed_dem()->refresh_ghosts(q);
    for (std::size_t g = q.n_local; g < q.size(); ++g) {
      const std::size_t o = at.at(q.id[g]);
      bad_ghost += !same_bits(q.pos[g], all.pos[o]) || !same_bits(q.vel[g], all.vel[o]) || !same_bits(q.omega[g], all.omega[o]);
    }
    if ((k + 1) % 100 == 0) worst = std::max(worst, worst_position_difference(*run.dd, *run.ref));
  }
  parallel::allreduce_sum(&bad_ghost_pos, 1);
  parallel::allreduce_sum(&bad_ghost, 1);
  long long ghosts = static_cast<long long>(run.dd->particles().size() - run.dd->particles().n_local);
  parallel::allreduce_sum(&ghosts, 1);
  if (parallel::is_root())
    std::printf("colliding streams, %d steps on 2 ranks: %lld ownership changes on %lld steps, %lld rebuilds, %lld ghosts "
                "now, largest position difference to one rank %.3g m\n",
                steps, migrations, steps_with_migration, run.dd->decomposed_dem()->rebuilds(), ghosts, worst);
  EXPECT_EQ(bad_owner, 0);
  EXPECT_EQ(bad_ghost_pos, 0);
  EXPECT_EQ(bad_ghost, 0);
  EXPECT_GT(migrations, 100);
  EXPECT_GE(steps_with_migration, 20);
  EXPECT_GT(ghosts, 0);
  // The pair forces of a particle are summed in another order on its rank than in one list
  // (other slots), so the runs part by round-off, which the collisions amplify: 1e-10 m is 1e-7
  // of a diameter (a lost contact or a missed pair moves particles by ~1e-6 m within 100 steps).
  EXPECT_LT(worst, 1e-10);
}

// A wedge on the floor: 8 spheres in a row with 7 resting in their grooves (friction 0.5, so the
// row holds them), sliding from left of the cut, the bottom row at +0.3 m/s and the top one at
// +0.33 m/s: the diagonal contacts shear from the start (and more when the floor's friction stops
// the bottom row), loading their tangential springs while the particles cross the cut one after
// another. The contact history (the canonical records of all
// ranks) equals the one-rank run's within round-off at every check, and some records did travel
// with migrating particles.
TEST(MpiDem, ContactHistoryCrossesTheCutWithItsParticles) {
  ASSERT_EQ(parallel::size(), 2);
  Scene s = settle_scene({"particles.count=15", "particles.size_distribution.kind=\"uniform\"",
                          "particles.size_distribution.min_factor=0.99", "particles.size_distribution.max_factor=1.01",
                          "particles.material.friction=0.5"});
  const double d = s.particles.diameter_m, r = 0.5 * d, half = 0.5 * s.box_m.x, z = 0.5 * s.box_m.z;
  Particles p;
  p.resize(15);
  for (int i = 0; i < 15; ++i) {
    p.set_sphere(i, d, s.particles.density_kg_per_m3);
    p.id[i] = i;
    const bool top = i >= 8;
    const double x = half - 9.5 * d + (top ? (i - 8) + 0.5 : i) * d * 0.9999;
    p.pos[i] = {x, top ? r + d * std::sqrt(3.0) / 2 * 0.9999 : r * 0.9999, z};
    p.vel[i] = {top ? 0.33 : 0.3, 0, 0};
  }
  Pair run(s, p);
  ASSERT_NE(run.dd->decomposed_dem(), nullptr);
  EXPECT_EQ(run.dd->decomposed_dem()->exchange().layout().axis, 0);  // the longest horizontal side
  auto records = [&](Simulation& sim, bool decomposed) {
    const std::vector<double> h = contacts_of(sim)->neighbors().history_records();
    if (!decomposed) return h;
    const Particles& q = sim.particles();
    std::vector<std::int64_t> owned(q.id.begin(), q.id.begin() + static_cast<std::ptrdiff_t>(q.n_local));
    std::sort(owned.begin(), owned.end());
    std::vector<double> lower_owned;
    for (std::size_t k = 0; k < h.size(); k += 5)
      if (std::binary_search(owned.begin(), owned.end(), static_cast<std::int64_t>(h[k])))
        lower_owned.insert(lower_owned.end(), &h[k], &h[k] + 5);
    return dem_mpi::SlabExchange::gather_records(lower_owned, 5, 2);
  };
  auto as_map = [](const std::vector<double>& h) {
    std::map<std::pair<long, long>, Vec3> m;
    for (std::size_t k = 0; k < h.size(); k += 5) m[{long(h[k]), long(h[k + 1])}] = {h[k + 2], h[k + 3], h[k + 4]};
    return m;
  };
  const double t_end = 0.04;  // the bottom row stops after ~0.03 s, 3 to 4 d further
  double worst_rel = 0, largest = 0;
  long long checks = 0, crossed = 0;
  while (run.ref->time_s() < t_end) {
    for (int k = 0; k < 200; ++k) {
      run.dd->step();
      run.ref->step();
    }
    const auto a = as_map(records(*run.dd, true)), b = as_map(records(*run.ref, false));
    double scale = 0, diff = 0;
    for (const auto& [key, v] : b) scale = std::max(scale, norm(v));
    for (const auto& [key, v] : b) diff = std::max(diff, norm(v - (a.count(key) ? a.at(key) : Vec3{})));
    for (const auto& [key, v] : a) diff = std::max(diff, norm(v - (b.count(key) ? b.at(key) : Vec3{})));
    if (scale > 0) worst_rel = std::max(worst_rel, diff / scale);
    largest = std::max(largest, scale);
    ++checks;
  }
  const Particles all = run.dd->decomposed_dem()->gather(run.dd->particles(), true);
  for (std::size_t i = 0; i < all.size(); ++i) crossed += all.pos[i].x > half;
  long long carried = run.dd->decomposed_dem()->carried_records();
  parallel::allreduce_sum(&carried, 1);
  const double worst = worst_position_difference(*run.dd, *run.ref);
  if (parallel::is_root())
    std::printf("sliding wedge: %lld of 15 spheres crossed the cut, %lld history records carried by migrating spheres, "
                "largest |delta_t| %.3g m, largest history difference to one rank %.3g of it over %lld checks, "
                "positions %.3g m\n",
                crossed, carried, largest, worst_rel, checks, worst);
  EXPECT_GE(crossed, 8);
  EXPECT_GT(carried, 0);
  EXPECT_GT(largest, 1e-7);  // the springs are loaded (kt delta_t ~ mu m g)
  // Lost history would differ by the whole record (1); round-off only: 1e-9 of the largest.
  EXPECT_LT(worst_rel, 1e-9);
  EXPECT_LT(worst, 1e-12);
}
