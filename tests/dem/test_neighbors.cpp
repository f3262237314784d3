// Verlet list vs brute force, history carried across rebuilds, determinism per thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <set>

#include "dem/contact_effect.h"
#include "dem_scenes.h"
#include "dem_test_util.h"
#include "dem/neighbor_list.h"
#include "dem/packing.h"
#include "dem/parallel.h"
#include "dem/py_random.h"
#include "dem/wall_effect.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::dem;

namespace {
using test::bed_2400;
using test::dense_scene;

std::set<std::pair<std::int64_t, std::int64_t>> brute(const Particles& p, double extra) {
  std::set<std::pair<std::int64_t, std::int64_t>> s;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double c = p.radius[i] + p.radius[j] + extra;
      const Vec3 d = p.pos[i] - p.pos[j];
      if (dot(d, d) < c * c) s.insert({p.id[i], p.id[j]});
    }
  return s;
}
std::set<std::pair<std::int64_t, std::int64_t>> listed(const NeighborList& nl, const Particles& p) {
  std::set<std::pair<std::int64_t, std::int64_t>> s;
  for (std::size_t a = 0; a < nl.size(); ++a)
    for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
      const auto i = p.id[nl.perm[a]], j = p.id[nl.perm[nl.nbr[k]]];
      s.insert({std::min(i, j), std::max(i, j)});
    }
  return s;
}
// dense_scene()'s packing in p and a list over it with the default skin (0.15 d), built once.
double dense_list(Particles& p, NeighborList& nl) {
  const Scene s = dense_scene();
  build_packing(s, p);
  const double skin = 0.15 * 0.9e-3;
  nl.configure(s.box_m, skin);
  nl.build(p, 2);
  return skin;
}
}  // namespace

TEST(Neighbors, ListHoldsEveryPairWithinCutoffAndKeepsHistory) {
  Particles p;
  NeighborList nl;
  const double skin = dense_list(p, nl);
  EXPECT_EQ(listed(nl, p), brute(p, skin));
  // Mark each pair's history with its ids (oriented lower id -> higher id).
  auto mark = [&](std::int64_t lo, std::int64_t hi) { return Vec3{double(lo), double(hi), 1.0}; };
  for (std::size_t a = 0; a < nl.size(); ++a)
    for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
      const auto i = p.id[nl.perm[a]], j = p.id[nl.perm[nl.nbr[k]]];
      nl.shear[k] = i < j ? mark(i, j) : -mark(j, i);
    }
  // Move everything by < skin/2: still valid, and every touching pair is listed.
  PyRandom rng(5);
  for (Vec3& x : p.pos) x += Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * (0.28 * skin);
  EXPECT_FALSE(nl.needs_rebuild(p));
  for (const auto& pr : brute(p, 0.0)) EXPECT_TRUE(listed(nl, p).count(pr));
  // Shuffle particle order (ids kept) and move one particle beyond skin/2: rebuild carries history.
  const auto before = listed(nl, p);
  std::swap(p.pos[0], p.pos[5]);
  std::swap(p.radius[0], p.radius[5]);
  std::swap(p.id[0], p.id[5]);
  p.pos[1].y += 0.6 * skin;
  EXPECT_TRUE(nl.needs_rebuild(p));
  nl.build(p, 1);
  int kept = 0;
  for (std::size_t a = 0; a < nl.size(); ++a)
    for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
      const auto i = p.id[nl.perm[a]], j = p.id[nl.perm[nl.nbr[k]]];
      const Vec3 want = before.count({std::min(i, j), std::max(i, j)})
                            ? (i < j ? mark(i, j) : -mark(j, i)) : Vec3{};
      ASSERT_EQ(nl.shear[k].x, want.x);
      ASSERT_EQ(nl.shear[k].y, want.y);
      ASSERT_EQ(nl.shear[k].z, want.z);
      kept += want.z != 0;
    }
  EXPECT_GT(kept, 100);
}

namespace {
std::vector<Vec3> run_with_threads(int threads, int steps) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  Scene s = dense_scene();
  s.box_m = {16e-3, 32e-3, 8e-3};  // 2400 particles: above kMinParallel, so 2 threads are 2 threads
  s.particles.count = 2400;
  EXPECT_TRUE(parallel(s.particles.count));
  Simulation d(s);
  test::run(d, steps);
  omp_set_num_threads(saved);
  std::vector<Vec3> x = d.particles().pos;
  x.insert(x.end(), d.particles().omega.begin(), d.particles().omega.end());
  return x;
}
}  // namespace

// Repeatable on two threads, and the same bits on one: the contact sums do not depend on the
// threads' chunks (contact_effect.h), which move with the threads' measured speed.
// Three threads (more than this machine's cores, as a user may ask): the middle chunk has a
// boundary on both sides.
TEST(Neighbors, SameBitsOnOneTwoAndThreeThreads) {
  const auto a = run_with_threads(2, 1000), b = run_with_threads(2, 1000), c = run_with_threads(1, 1000);
  const auto d = run_with_threads(3, 1000);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  ASSERT_EQ(a.size(), d.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].x, b[i].x);
    ASSERT_EQ(a[i].y, b[i].y);
    ASSERT_EQ(a[i].z, b[i].z);
    ASSERT_EQ(a[i].x, c[i].x) << i;
    ASSERT_EQ(a[i].y, c[i].y) << i;
    ASSERT_EQ(a[i].z, c[i].z) << i;
    ASSERT_EQ(d[i].x, c[i].x) << "3 threads, value " << i;
    ASSERT_EQ(d[i].y, c[i].y) << "3 threads, value " << i;
    ASSERT_EQ(d[i].z, c[i].z) << "3 threads, value " << i;
  }
}

namespace {
// A dense bed with gravity, walls, friction, rotation and the tangential dashpot after `steps`
// steps, with the AVX-512 pair kernel or the scalar one.
Particles dense_run(bool simd, int steps, int threads) {
  const bool saved_simd = ContactEffect::simd();
  const int saved = omp_get_max_threads();
  ContactEffect::set_simd(simd);
  omp_set_num_threads(threads);
  Simulation d(bed_2400("random_fill"));
  test::run(d, steps);
  ContactEffect::set_simd(saved_simd);
  omp_set_num_threads(saved);
  return d.particles();
}
}  // namespace

// The vector kernel evaluates the same contact law as the scalar one: both runs agree to
// round-off growth (here 1e-12 m after 200 steps), forces and torques as well.
TEST(Neighbors, VectorKernelMatchesScalarKernel) {
  if (!kAvx512) GTEST_SKIP() << "built without AVX-512: only the scalar kernel exists";
  const Particles a = dense_run(true, 200, 2), b = dense_run(false, 200, 2);
  ASSERT_EQ(a.size(), b.size());
  double fmax = 0;
  for (std::size_t i = 0; i < a.size(); ++i) fmax = std::max(fmax, norm(b.force[i]));
  ASSERT_GT(fmax, 0);
  int touched = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_LT(norm(a.pos[i] - b.pos[i]), 1e-12) << i;
    EXPECT_LT(norm(a.force[i] - b.force[i]), 1e-6 * fmax) << i;
    EXPECT_LT(norm(a.omega[i] - b.omega[i]), 1e-6 * (1 + norm(b.omega[i]))) << i;
    touched += norm(b.torque[i]) > 0;
  }
  EXPECT_GT(touched, 20);  // friction torques were exercised
}

namespace {
struct LayoutRun {
  std::vector<Vec3> state;  // positions, then angular velocities
  bool split = false;       // the contacts' split_passes() at the end
};
// 2400 particles with gravity, walls and friction on 2 threads, from a lattice (built layer by
// layer), or from the same lattice with the particles' index order shuffled (a bed mixed by
// fluidisation), with the pass layout `layout`.
// The lattice of bed_2400 with its index order shuffled (mono-sized: mass, radius and inertia alike).
Particles shuffled_lattice(const Scene& s) {
  Particles start = Simulation(s).particles();
  PyRandom rng(5);
  for (std::size_t i = start.size() - 1; i > 0; --i) {
    const std::size_t j = static_cast<std::size_t>(rng.uniform(0, static_cast<double>(i + 1))) % (i + 1);
    std::swap(start.pos[i], start.pos[j]);
    std::swap(start.vel[i], start.vel[j]);
    std::swap(start.id[i], start.id[j]);
  }
  return start;
}
LayoutRun layout_run(bool shuffled, ContactEffect::PassLayout layout, int steps) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(2);
  ContactEffect::set_pass_layout(layout);
  const Scene s = bed_2400("lattice");
  Simulation d(s, shuffled ? shuffled_lattice(s) : Simulation(s).particles());
  test::run(d, steps);
  LayoutRun r;
  for (const auto& e : d.effects())
    if (auto* c = dynamic_cast<const ContactEffect*>(e.get())) r.split = c->split_passes();
  ContactEffect::set_pass_layout(ContactEffect::PassLayout::kAuto);
  omp_set_num_threads(saved);
  r.state = d.particles().pos;
  r.state.insert(r.state.end(), d.particles().omega.begin(), d.particles().omega.end());
  return r;
}
void expect_same_bits(const LayoutRun& a, const LayoutRun& b) {
  ASSERT_EQ(a.state.size(), b.state.size());
  for (std::size_t i = 0; i < a.state.size(); ++i) {
    ASSERT_EQ(a.state[i].x, b.state[i].x) << i;
    ASSERT_EQ(a.state[i].y, b.state[i].y) << i;
    ASSERT_EQ(a.state[i].z, b.state[i].z) << i;
  }
}
}  // namespace

// The automatic layout joins the per-particle passes where the index order follows the sorted
// one (a lattice: few cache lines shared by the two threads) and splits them where it does not
// (a shuffled order: about half the lines). Either layout computes the same bits.
TEST(Neighbors, PassLayoutFollowsIndexOrderAndChangesNoBits) {
  using L = ContactEffect::PassLayout;
  const LayoutRun lattice = layout_run(false, L::kAuto, 400), lattice_split = layout_run(false, L::kSplit, 400);
  EXPECT_FALSE(lattice.split);
  EXPECT_TRUE(lattice_split.split);
  expect_same_bits(lattice, lattice_split);
  const LayoutRun mixed = layout_run(true, L::kAuto, 400), mixed_joined = layout_run(true, L::kJoined, 400);
  EXPECT_TRUE(mixed.split);
  EXPECT_FALSE(mixed_joined.split);
  expect_same_bits(mixed, mixed_joined);
}

namespace {
// 600 steps of the lattice bed of layout_run on `threads` threads (its index order shuffled
// when `shuffled`: split passes), read through a const Simulation every 97 steps and changed
// through particles() at step 300 (all particles given +1 cm/s upwards); returns the state,
// what the reads saw, whether the contacts' state was resident during the run and whether the
// passes were split.
struct ResidentRun {
  std::vector<Vec3> state, seen;
  bool was_resident = false, split = false;
};
ResidentRun resident_run(bool resident, int threads, bool shuffled = false) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  ContactEffect::set_resident(resident);
  const Scene s = bed_2400("lattice");
  Simulation d(s, shuffled ? shuffled_lattice(s) : Simulation(s).particles());
  const ContactEffect* contacts = nullptr;
  for (const auto& e : d.effects())
    if (auto* c = dynamic_cast<const ContactEffect*>(e.get())) contacts = c;
  ResidentRun r;
  for (int k = 0; k < 600; ++k) {
    d.step();
    r.was_resident = r.was_resident || contacts->resident_now();
    r.split = contacts->split_passes();
    const Simulation& c = d;
    if (k % 97 == 0)
      for (std::size_t i = 0; i < c.particles().size(); i += 50) r.seen.push_back(c.particles().vel[i]);
    if (k == 300)
      for (Vec3& v : d.particles().vel) v.y += 0.01;
  }
  ContactEffect::set_resident(true);
  omp_set_num_threads(saved);
  const Particles& p = d.particles();
  for (const auto* a : {&p.pos, &p.vel, &p.omega, &p.force, &p.torque}) r.state.insert(r.state.end(), a->begin(), a->end());
  return r;
}
}  // namespace

// The resident state (particle arrays written only when read, or when the list is rebuilt)
// gives the very bits of writing them every step, on one thread and on two, through reads and
// a change made between steps; and on two threads with the index order shuffled (a bed mixed
// by fluidisation, whose passes are split).
TEST(Neighbors, ResidentStateChangesNoBits) {
  const std::pair<int, bool> cases[] = {{1, false}, {2, false}, {2, true}};  // threads, shuffled
  for (const auto& [threads, shuffled] : cases) {
    const ResidentRun a = resident_run(true, threads, shuffled), b = resident_run(false, threads, shuffled);
    EXPECT_TRUE(a.was_resident) << threads;
    EXPECT_FALSE(b.was_resident) << threads;
    EXPECT_EQ(a.split, shuffled) << threads;
    EXPECT_EQ(b.split, shuffled) << threads;
    ASSERT_EQ(a.seen.size(), b.seen.size());
    for (std::size_t i = 0; i < a.seen.size(); ++i) {
      ASSERT_EQ(a.seen[i].x, b.seen[i].x) << i;
      ASSERT_EQ(a.seen[i].y, b.seen[i].y) << i;
    }
    ASSERT_EQ(a.state.size(), b.state.size());
    for (std::size_t i = 0; i < a.state.size(); ++i) {
      ASSERT_EQ(a.state[i].x, b.state[i].x) << threads << " threads, value " << i;
      ASSERT_EQ(a.state[i].y, b.state[i].y) << threads << " threads, value " << i;
      ASSERT_EQ(a.state[i].z, b.state[i].z) << threads << " threads, value " << i;
    }
  }
}

namespace {
// 500 steps of bed_2400 (gravity, walls, friction, rotation, tangential dashpot) from a lattice,
// its index order shuffled when `shuffled` (split passes on two threads), on `threads` threads
// with the row chunks moved to pseudo-random places every `jitter` steps (0: balanced by the
// threads' speed, as a run does); the kernel `simd` or scalar. Returns position, velocity,
// angular velocity, force and torque of every particle, and the number of chunk moves.
std::pair<std::vector<Vec3>, long long> chunk_run(int threads, int jitter, bool shuffled, bool simd) {
  const int saved = omp_get_max_threads();
  const bool saved_simd = ContactEffect::simd();
  omp_set_num_threads(threads);
  ContactEffect::set_rebalance_every(jitter);
  ContactEffect::set_simd(simd);
  const Scene s = bed_2400("lattice");
  Simulation d(s, shuffled ? shuffled_lattice(s) : Simulation(s).particles());
  test::run(d, 500);
  long long moves = 0;
  for (const auto& e : d.effects())
    if (auto* c = dynamic_cast<const ContactEffect*>(e.get())) moves = c->chunk_moves();
  ContactEffect::set_rebalance_every(0);
  ContactEffect::set_simd(saved_simd);
  omp_set_num_threads(saved);
  std::vector<Vec3> out;
  const Particles& p = d.particles();
  for (const auto* a : {&p.pos, &p.vel, &p.omega, &p.force, &p.torque}) out.insert(out.end(), a->begin(), a->end());
  return {out, moves};
}
}  // namespace

// Moving the threads' row chunks between steps (every step, anywhere) changes no bit against
// one thread, with the vector and the scalar kernel, joined and split passes alike.
TEST(Neighbors, MovingTheChunksChangesNoBits) {
  for (const bool simd : {true, false}) {
    if (simd && !kAvx512) continue;
    for (const bool shuffled : {false, true}) {
      const auto one = chunk_run(1, 0, shuffled, simd);
      const auto moved = chunk_run(2, 1, shuffled, simd);
      EXPECT_EQ(one.second, 0);
      EXPECT_GE(moved.second, 490) << "the test's chunks did not move";
      ASSERT_EQ(one.first.size(), moved.first.size());
      double fmax = 0;
      for (std::size_t i = 3 * one.first.size() / 5; i < 4 * one.first.size() / 5; ++i)
        fmax = std::max(fmax, norm(one.first[i]));
      ASSERT_GT(fmax, 0) << "no forces";
      for (std::size_t i = 0; i < one.first.size(); ++i) {
        ASSERT_EQ(one.first[i].x, moved.first[i].x) << "simd " << simd << " shuffled " << shuffled << " value " << i;
        ASSERT_EQ(one.first[i].y, moved.first[i].y) << "simd " << simd << " shuffled " << shuffled << " value " << i;
        ASSERT_EQ(one.first[i].z, moved.first[i].z) << "simd " << simd << " shuffled " << shuffled << " value " << i;
      }
    }
  }
}

// The rebuild test measures each particle's displacement since the build against a common
// shift (contact_fused_step.cpp), so that a bed moving as a whole rebuilds less often. 250
// spheres of a random fill (shot at 0.1 m/s) in the lower 12 mm of a 32 mm box, under 5 g,
// thrown up as a whole (+0.5 m/s at the start) and then down (-0.8 m/s at step 1500): at every
// step each touching pair is in the list, and the walls' candidates hold every particle touching
// a wall (their count against a brute-force count). The list gets rebuilt, the bed moves many
// skins, and fewer lists are built than the plain test (no particle moved more than skin/2)
// would build.
TEST(Neighbors, ShiftedRebuildTestMissesNoContact) {
  Scene s = dense_scene();
  s.particles.count = 250;
  s.box_m = {8e-3, 32e-3, 4e-3};
  s.packing.fill_height_m = 12e-3;
  s.gravity_m_per_s2 = {0, -5 * 9.81, 0};
  Simulation d(s);
  const ContactEffect* contacts = nullptr;
  const WallEffect* walls = nullptr;
  for (const auto& e : d.effects()) {
    if (auto* c = dynamic_cast<const ContactEffect*>(e.get())) contacts = c;
    if (auto* w = dynamic_cast<const WallEffect*>(e.get())) walls = w;
  }
  ASSERT_NE(contacts, nullptr);
  ASSERT_NE(walls, nullptr);
  auto mean_y = [&] {
    double m = 0;
    for (const Vec3& x : static_cast<const Simulation&>(d).particles().pos) m += x.y;
    return m / static_cast<double>(s.particles.count);
  };
  const double skin = contacts->neighbors().skin();
  double y_min = mean_y(), y_max = y_min;
  long touching_seen = 0, wall_seen = 0, plain_builds = 0;
  std::vector<Vec3> since_build = static_cast<const Simulation&>(d).particles().pos;  // the plain test's build positions
  const long long builds0 = contacts->neighbors().builds();
  for (int k = 0; k < 3000; ++k) {
    if (k == 0 || k == 1500)
      for (Vec3& v : d.particles().vel) v.y += k == 0 ? 0.5 : -0.8;
    d.step();
    const Simulation& c = d;
    const Particles& p = c.particles();
    const auto in_list = listed(contacts->neighbors(), p);
    for (const auto& pr : brute(p, 0.0)) {
      ASSERT_TRUE(in_list.count(pr)) << "touching pair " << pr.first << "-" << pr.second << " not listed at step " << k;
      ++touching_seen;
    }
    long wall_touch = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int a = 0; a < 3; ++a)
        wall_touch += (p.pos[i][a] < p.radius[i]) + (p.pos[i][a] > s.box_m[a] - p.radius[i]);
    ASSERT_EQ(walls->touching(p), wall_touch) << "a wall contact not listed at step " << k;
    wall_seen += wall_touch;
    bool moved = false;  // the plain test, followed alongside
    for (std::size_t i = 0; i < p.size(); ++i) moved = moved || norm(p.pos[i] - since_build[i]) > 0.5 * skin;
    if (moved) {
      ++plain_builds;
      since_build = p.pos;
    }
    y_min = std::min(y_min, mean_y());
    y_max = std::max(y_max, mean_y());
  }
  const long long builds = contacts->neighbors().builds() - builds0;
  EXPECT_GT(touching_seen, 3000);  // (pair contacts summed over the steps)
  EXPECT_GT(wall_seen, 1000);
  std::printf("builds %lld, plain test %ld; bed's mean height range %.2f skins\n", builds, plain_builds,
              (y_max - y_min) / skin);
  EXPECT_GT(y_max - y_min, 5 * skin) << "the bed did not move as a whole";
  EXPECT_GT(builds, 5);
  EXPECT_LT(builds, plain_builds) << "the shift saved no build";
}

// A list rebuilt over the same particle array carries each pair's history by the particles'
// old slots: every pair listed before keeps its value (oriented by the new row), a new pair
// starts at zero, and a pair whose history was zero stays +0 (as the carry by ids does).
TEST(Neighbors, HistoryCarriedBySlotsKeepsEveryListedPair) {
  Particles p;
  NeighborList nl;
  const double skin = dense_list(p, nl);
  auto mark = [&](std::int64_t lo, std::int64_t hi) { return Vec3{double(lo), double(hi), (lo + hi) % 3 == 0 ? 0.0 : 1.0}; };
  std::set<std::pair<std::int64_t, std::int64_t>> before;
  for (std::size_t a = 0; a < nl.size(); ++a)
    for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
      const auto i = p.id[nl.perm[a]], j = p.id[nl.perm[nl.nbr[k]]];
      const Vec3 m = mark(std::min(i, j), std::max(i, j));
      nl.shear[k] = m.z == 0 ? Vec3{} : (i < j ? m : -m);  // a third with no history
      before.insert({std::min(i, j), std::max(i, j)});
    }
  // Move everything by up to 1.5 skins: the sorted order changes, pairs leave and come.
  PyRandom rng(7);
  for (Vec3& x : p.pos) x += Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} * (1.5 * skin);
  nl.build(p, 2);
  int kept = 0, fresh = 0;
  for (std::size_t a = 0; a < nl.size(); ++a)
    for (int k = nl.row_start[a]; k < nl.row_start[a + 1]; ++k) {
      const auto i = p.id[nl.perm[a]], j = p.id[nl.perm[nl.nbr[k]]];
      const auto key = std::make_pair(std::min(i, j), std::max(i, j));
      const Vec3 m = mark(key.first, key.second);
      const Vec3 want = before.count(key) && m.z != 0 ? (i < j ? m : -m) : Vec3{};
      ASSERT_EQ(nl.shear[k].x, want.x);
      ASSERT_EQ(nl.shear[k].y, want.y);
      ASSERT_EQ(nl.shear[k].z, want.z);
      ASSERT_FALSE(std::signbit(nl.shear[k].x) && want.x == 0) << "a carried zero is -0";
      kept += want.z != 0;
      fresh += !before.count(key);
    }
  EXPECT_GT(kept, 100);
  EXPECT_GT(fresh, 20);
}
