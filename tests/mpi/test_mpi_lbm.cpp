// The decomposed LBM gas (core/lbm/decomposed_gas_solver.h) on the ranks of mpiexec against the
// whole lattice on one rank, which every rank also runs (the independent reference):
//  - fluid only, from a random state, each axis cut (and two axes on 4 ranks): populations bitwise;
//  - a coupled LBM-DEM bed through Simulation: per-particle gas forces within reduction-order
//    round-off, diagnostics to 1e-12, the replicated DEM identical on every rank;
//  - checkpoint on P ranks (gathered to rank 0, written and read back) and resume: bitwise;
//  - moving spheres across cut periodic faces (their images on the neighbouring blocks): the same
//    force and torque within round-off.
#include <gtest/gtest.h>

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "../lbm/small_lbm_bed.h"
#include "engine/simulation.h"
#include "io/checkpoint.h"
#include "lbm/d3q19.h"
#include "lbm/gas_solver.h"
#include "parallel/comm.h"
#include "scene/scene.h"

using namespace bedlab;
using namespace bedlab::lbm;

namespace {

// Every rank gets rank 0's value.
long long from_root(long long v) {
  parallel::broadcast(&v, 1, 0);
  return v;
}

// The rank grids to try on this many ranks: each axis cut alone, and with 4 ranks two axes at once.
std::vector<std::array<int, 3>> grids() {
  const int p = parallel::size();
  std::vector<std::array<int, 3>> g = {{p, 1, 1}, {1, p, 1}, {1, 1, p}};
  if (p == 4) g.insert(g.end(), {{2, 2, 1}, {1, 2, 2}, {2, 1, 2}});
  return g;
}

std::string grid_name(const std::array<int, 3>& g) {
  return std::to_string(g[0]) + "x" + std::to_string(g[1]) + "x" + std::to_string(g[2]);
}

struct Box {
  const char* name;
  LatticeSpec spec;
  bool single;
  Vec3 inlet;
};

std::vector<Box> boxes() {
  std::vector<Box> b;
  LatticeSpec col;  // a column: no-slip x and free-slip z walls, Zou-He inlet and outlet, TRT
  col.nx = 10; col.ny = 14; col.nz = 8;
  col.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::FreeSlip, Bc::FreeSlip};
  col.collision = Collision::TRT;
  col.tau = 0.6;
  b.push_back({"column-float", col, true, {0, 0.02, 0}});
  b.push_back({"column-double", col, false, {0.004, 0.02, -0.003}});
  LatticeSpec per;  // fully periodic, BGK, a body force
  per.nx = 12; per.ny = 9; per.nz = 10;
  per.collision = Collision::BGK;
  per.tau = 0.8;
  per.body_force = {1e-5, -2e-5, 3e-6};
  b.push_back({"periodic-double", per, false, {}});
  return b;
}

// A random state: equilibria of a random density and velocity per node plus noise (deviations).
std::vector<double> random_state(const LatticeSpec& s, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const std::size_t n = std::size_t(s.nx) * s.ny * s.nz;
  std::vector<double> g(std::size_t(Q) * n);
  for (std::size_t c = 0; c < n; ++c) {
    const double d = 0.01 * u(rng), ux = 0.03 * u(rng), uy = 0.03 * u(rng), uz = 0.03 * u(rng);
    for (int i = 0; i < Q; ++i) g[std::size_t(i) * n + c] = equilibrium<double>(i, d, ux, uy, uz) + 1e-4 * u(rng);
  }
  return g;
}

}  // namespace

TEST(MpiLbm, FluidOnlyEqualsOneRankBitwise) {
  ASSERT_GE(parallel::size(), 2) << "run under mpiexec -n 2 (or 4)";
  for (const Box& box : boxes())
    for (const auto& grid : grids()) {
      const LatticeSpec& s = box.spec;
      if (s.nx / grid[0] < 3 || s.ny / grid[1] < 3 || s.nz / grid[2] < 3) continue;
      parallel::set_requested_grid({1, 1, 1});
      auto one = make_gas_solver(s, box.single, {}, {}, false);
      parallel::set_requested_grid(grid);
      auto many = make_gas_solver(s, box.single, {}, {}, false);
      const std::vector<double> g0 = random_state(s, 7);
      one->import_state(g0, 0);
      many->import_state(g0, 0);
      std::vector<Vec3> f, t;
      for (int step = 0; step < 40; ++step) {
        one->advance({}, box.inlet, f, t);
        many->advance({}, box.inlet, f, t);
      }
      std::vector<double> a, b;
      long long sa = 0, sb = 0;
      one->export_state(a, sa);
      many->export_state(b, sb);  // the whole lattice on rank 0
      long long differ = 0;
      double moved = 0, worst = 0;
      if (parallel::is_root()) {
        if (a.size() != b.size()) differ = -1;
        else
          for (std::size_t k = 0; k < a.size(); ++k) {
            differ += a[k] != b[k];
            worst = std::max(worst, std::abs(a[k] - b[k]));
            moved = std::max(moved, std::abs(a[k] - g0[k]));
          }
      }
      differ = from_root(differ);
      parallel::broadcast(&worst, 1, 0);
      // A cut across a periodic x axis puts the row ends (x = 0 and nx - 1, which the whole lattice
      // updates on its scalar edge path) inside a block, on the vector path: the same update to
      // round-off, not bitwise (lattice.h). Every other cut is bitwise.
      const bool bitwise = !(s.bc[0] == Bc::Periodic && grid[0] > 1);
      const double speed_one = one->max_speed(), speed_many = many->max_speed();
      const Moments<double> m1 = one->macroscopic(s.nx - 1, s.ny / 2, 0), m2 = many->macroscopic(s.nx - 1, s.ny / 2, 0);
      if (parallel::is_root())
        std::printf("%s on %s: %lld populations differ (largest %.3g), largest change from the start %.3g, max speed "
                    "%.9g / %.9g\n",
                    box.name, grid_name(grid).c_str(), differ, worst, moved, speed_one, speed_many);
      EXPECT_EQ(sa, sb);
      if (bitwise) {
        EXPECT_EQ(differ, 0) << box.name << " on " << grid_name(grid);
        EXPECT_EQ(speed_one, speed_many) << box.name << " on " << grid_name(grid);
        EXPECT_EQ(m1.drho, m2.drho);
        EXPECT_EQ(m1.uy, m2.uy);
      } else {
        EXPECT_LT(worst, 1e-15) << box.name << " on " << grid_name(grid);  // populations ~0.1: a few ulps
        EXPECT_NEAR(speed_one, speed_many, 1e-15);
      }
      if (parallel::is_root()) EXPECT_GT(moved, 1e-4);  // the state did change: the comparison can fail
    }
  parallel::set_requested_grid({0, 0, 0});
}

// The same on a lattice large enough for the threaded sweep (Lattice's kParallelCells), 2 OpenMP
// threads per rank: the halo posted by the master thread inside the sweep (after the boundary
// rows of a cut y or z axis, and after each of the 4 slabs of rows when x is cut), edges straight
// to the diagonal neighbour.
TEST(MpiLbm, ThreadedSweepWithTheOverlappedHaloEqualsOneRankBitwise) {
  ASSERT_GE(parallel::size(), 2);
  omp_set_num_threads(2);
  LatticeSpec s;
  s.nx = 48; s.ny = 40; s.nz = 36;  // 69 120 cells
  s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::NoSlip, Bc::NoSlip};
  s.collision = Collision::TRT;
  s.tau = 0.55;
  ASSERT_GE(std::size_t(s.nx) * s.ny * s.nz, kParallelCells);
  for (const auto& grid : grids()) {
    parallel::set_requested_grid({1, 1, 1});
    auto one = make_gas_solver(s, true, {}, {}, false);
    parallel::set_requested_grid(grid);
    auto many = make_gas_solver(s, true, {}, {}, false);
    const std::vector<double> g0 = random_state(s, 3);
    one->import_state(g0, 0);
    many->import_state(g0, 0);
    std::vector<Vec3> f, t;
    for (int step = 0; step < 20; ++step) {
      one->advance({}, {0, 0.02, 0}, f, t);
      many->advance({}, {0, 0.02, 0}, f, t);
    }
    std::vector<double> a, b;
    long long sa = 0, sb = 0;
    one->export_state(a, sa);
    many->export_state(b, sb);
    long long differ = 0;
    if (parallel::is_root()) {
      differ = a.size() == b.size() ? 0 : -1;
      for (std::size_t k = 0; differ >= 0 && k < a.size(); ++k) differ += a[k] != b[k];
    }
    differ = from_root(differ);
    const int parts = many->comm_stats().halo_parts_in_sweep;
    if (parallel::is_root())
      std::printf("threaded column on %s: %lld populations differ, halo in %d parts inside the sweep\n",
                  grid_name(grid).c_str(), differ, parts);
    EXPECT_EQ(differ, 0) << grid_name(grid);
    // Messages go out after the boundary rows of a cut y or z axis, and after each of the 4
    // slabs of rows when x is cut (its faces span every row).
    EXPECT_EQ(parts, (grid[1] > 1 || grid[2] > 1 ? 1 : 0) + (grid[0] > 1 ? 4 : 0)) << grid_name(grid);
  }
  omp_set_num_threads(1);
  parallel::set_requested_grid({0, 0, 0});
}

// Particles across a cut periodic boundary: each rank maps the images that reach its block, and a
// particle's force is the sum over ranks and images. A fully periodic box driven by a body force,
// spheres straddling the x faces and a corner; the forces against one rank, within round-off.
TEST(MpiLbm, ParticlesAcrossACutPeriodicBoundaryFeelTheSameForce) {
  ASSERT_GE(parallel::size(), 2);
  LatticeSpec s;
  s.nx = 24; s.ny = 20; s.nz = 22;
  s.collision = Collision::TRT;
  s.tau = 0.8;
  s.body_force = {2e-6, 1e-6, -1.5e-6};
  std::vector<ParticleState> parts = {
      {{0.4, 10.2, 11.1}, {0.001, 0, 0}, {0, 0, 0.0005}, 4.2},   // across x = 0
      {{23.7, 3.1, 5.3}, {0, -0.002, 0}, {0.0004, 0, 0}, 3.1},   // across x = nx
      {{0.2, 0.3, 21.8}, {0.001, 0.001, -0.001}, {}, 2.6},        // a corner: images on three axes
  };
  SolidMapOptions map;
  map.method = FractionMethod::Sampling;
  for (const auto& grid : grids()) {
    if (s.nx / grid[0] < 3 || s.ny / grid[1] < 3 || s.nz / grid[2] < 3) continue;
    parallel::set_requested_grid({1, 1, 1});
    auto one = make_gas_solver(s, false, map, {}, false);
    parallel::set_requested_grid(grid);
    auto many = make_gas_solver(s, false, map, {}, false);
    std::vector<Vec3> f1, t1, f2, t2;
    double worst = 0, scale = 0;
    for (int step = 0; step < 60; ++step) {
      for (ParticleState& p : parts) p.x = p.x + p.v;  // moving: re-mapped every step
      one->advance(parts, {}, f1, t1);
      many->advance(parts, {}, f2, t2);
      for (std::size_t k = 0; k < parts.size(); ++k)
        for (int a = 0; a < 3; ++a) {
          worst = std::max({worst, std::abs(f1[k][a] - f2[k][a]), std::abs(t1[k][a] - t2[k][a])});
          scale = std::max({scale, std::abs(f1[k][a]), std::abs(t1[k][a])});
        }
    }
    if (parallel::is_root())
      std::printf("periodic images on %s: largest force/torque difference %.3g of %.3g\n", grid_name(grid).c_str(), worst,
                  scale);
    EXPECT_GT(scale, 1e-6);  // the particles do feel the gas
    EXPECT_LT(worst, 1e-12 * scale) << grid_name(grid);  // a lost or doubled image would be ~1e-2 of it
  }
  parallel::set_requested_grid({0, 0, 0});
}

namespace {

Scene small_lbm_bed(bool split) { return parse_scene(test::small_lbm_bed_json(0.3, split)); }

// Largest |a - b| over the particles' gas force (the held force of gas:lbm is in force; both runs
// have the same contacts only while their trajectories agree, so compare early).
double max_rel_diff(const Particles& a, const Particles& b, double& scale) {
  double d = 0;
  scale = 0;
  for (std::size_t i = 0; i < a.n_local; ++i)
    for (int k = 0; k < 3; ++k) {
      d = std::max(d, std::abs(a.force[i][k] - b.force[i][k]));
      scale = std::max(scale, std::abs(a.force[i][k]));
    }
  return scale > 0 ? d / scale : d;
}

// Whether every rank holds rank 0's particles bitwise.
bool same_on_all_ranks(const Particles& p) {
  std::vector<double> v;
  for (std::size_t i = 0; i < p.n_local; ++i)
    for (int k = 0; k < 3; ++k) v.insert(v.end(), {p.pos[i][k], p.vel[i][k], p.omega[i][k]});
  std::vector<double> r = v;
  parallel::broadcast(r.data(), r.size(), 0);
  long long differ = 0;
  for (std::size_t k = 0; k < v.size(); ++k) differ += v[k] != r[k];
  parallel::allreduce_sum(&differ, 1);
  return differ == 0;
}

}  // namespace

TEST(MpiLbm, CoupledBedMatchesOneRankWithinRoundOff) {
  ASSERT_GE(parallel::size(), 2);
  for (bool split : {false, true}) {
    const Scene sc = small_lbm_bed(split);
    parallel::set_requested_grid({1, 1, 1});
    Simulation one(sc);
    for (const auto& grid : grids()) {
      parallel::set_requested_grid(grid);
      Simulation many(sc);
      parallel::set_requested_grid({1, 1, 1});
      Simulation ref(sc);
      double worst = 0, scale = 0;
      // 400 DEM steps = 100 LBM steps (4 DEM steps per LBM step here).
      for (int s = 0; s < 400; ++s) {
        ref.step();
        many.step();
        worst = std::max(worst, max_rel_diff(ref.particles(), many.particles(), scale));
      }
      const auto &da = ref.diagnostics(), &db = many.diagnostics();
      double ddiag = 0;
      for (const char* k : {"pressure_drop_Pa", "solid_fraction", "lbm_solid_nodes", "lbm_peak_gas_lattice_velocity"}) {
        ASSERT_TRUE(da.count(k)) << k;
        const double a = da.at(k), b = db.at(k);
        ddiag = std::max(ddiag, std::abs(a - b) / std::max(1e-300, std::abs(a)));
      }
      if (parallel::is_root())
        std::printf("%s split %d on %s: largest force difference %.3g of the largest force (%.3g N), diagnostics %.3g\n",
                    sc.name.c_str(), int(split), grid_name(grid).c_str(), worst, scale, ddiag);
      // Reduction-order round-off: the node sums of a particle's force are grouped by block, a few
      // ulps of the largest force (2.5e-16 measured on 2 and 4 ranks after 100 LBM steps); 1e-12
      // leaves room for the chaotic bed to grow it and still catches any missing node or double
      // count (one node's share is ~1e-2 of a particle's force).
      EXPECT_LT(worst, 1e-12) << grid_name(grid);
      EXPECT_LT(ddiag, 1e-12) << grid_name(grid);
      EXPECT_TRUE(same_on_all_ranks(many.particles())) << "the replicated DEM differs between ranks";
      EXPECT_GT(std::abs(db.at("pressure_drop_Pa")), 0.3);  // the gas holds part of the bed: forces are not trivial
    }
  }
  parallel::set_requested_grid({0, 0, 0});
}

TEST(MpiLbm, ResumeOnTheSameRanksIsBitwise) {
  ASSERT_GE(parallel::size(), 2);
  const Scene sc = small_lbm_bed(true);
  parallel::set_requested_grid({1, parallel::size(), 1});
  Simulation a(sc);
  const long long cut = 137, more = 300;
  for (long long s = 0; s < cut; ++s) a.step();
  long long id = from_root((long long)getpid());
  const std::string path = (std::filesystem::temp_directory_path() / ("bedlab-mpi-ckpt-" + std::to_string(id) + ".h5")).string();
  const EffectState state = a.save_state();  // populations gathered to rank 0
  if (parallel::is_root()) write_checkpoint(path, a.particles(), a.time_s(), a.step_count(), sc.source, state);
  parallel::barrier();
  Checkpoint ck = read_checkpoint(path);  // every rank reads the file, as `resume` does
  Simulation b(sc, ck.particles);
  b.restore_checkpoint(ck.particles, ck.time_s, ck.step, ck.extra_state);
  for (long long s = 0; s < more; ++s) {
    a.step();
    b.step();
  }
  long long differ = 0;
  for (std::size_t i = 0; i < a.particles().n_local; ++i)
    for (int k = 0; k < 3; ++k)
      differ += a.particles().pos[i][k] != b.particles().pos[i][k] || a.particles().vel[i][k] != b.particles().vel[i][k] ||
                a.particles().force[i][k] != b.particles().force[i][k];
  parallel::allreduce_sum(&differ, 1);
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(a.diagnostics().at("pressure_drop_Pa"), b.diagnostics().at("pressure_drop_Pa"));
  EXPECT_EQ(a.diagnostics().at("lbm_pressure_ref_Pa"), b.diagnostics().at("lbm_pressure_ref_Pa"));
  if (parallel::is_root()) {
    std::printf("resume at DEM step %lld on %d ranks, %lld steps on: %lld values differ\n", cut, parallel::size(), more,
                differ);
    std::filesystem::remove(path);
  }
  parallel::set_requested_grid({0, 0, 0});
}
