// bedlab-bench-mpi: the LBM gas of the Table 1 box (32 d x 64 d x 6 d, no-slip x/z walls, Zou-He
// inlet/outlet, TRT) on the ranks of mpiexec, through make_gas_solver as a run builds it: MLUPS fluid
// only, then coupled to the Table 1 bed (6144 spheres of a random packing, moving at `speed` m/s rms
// per component and re-mapped once a centre moved 0.1 cell, as the paper scene does), and the halo
// and reduction time. One JSON line from rank 0; timings are the slowest rank's.
//   mpiexec -n P bedlab-bench-mpi [--n N] [--steps S] [--double] [--grid PXxPYxPZ] [--speed V]
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "../lbm/random_bed.h"
#include "lbm/block_decomposition.h"
#include "lbm/gas_solver.h"
#include "parallel/comm.h"

using namespace bedlab;
using namespace bedlab::lbm;

int main(int argc, char** argv) {
  parallel::init(&argc, &argv);
  double N = 8, speed = 0.03;
  int steps = 20;
  bool single = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "--n") N = std::atof(next());
    else if (a == "--steps") steps = std::atoi(next());
    else if (a == "--double") single = false;
    else if (a == "--speed") speed = std::atof(next());
    else if (a == "--grid") {
      std::array<int, 3> g{};
      if (std::sscanf(next(), "%dx%dx%d", &g[0], &g[1], &g[2]) != 3) { std::fprintf(stderr, "--grid PXxPYxPZ\n"); return 2; }
      parallel::set_requested_grid(g);
    } else {
      std::fprintf(stderr, "usage: mpiexec -n P bedlab-bench-mpi [--n N] [--steps S] [--double] [--grid PXxPYxPZ] [--speed V]\n");
      return 2;
    }
  }
  const double d = 0.9e-3, dx = d / N;
  LatticeSpec s;
  s.nx = int(32 * N + 0.5); s.ny = int(64 * N + 0.5); s.nz = int(6 * N + 0.5);
  s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::NoSlip, Bc::NoSlip};
  s.collision = Collision::TRT;
  s.tau = 0.515;
  s.trt_magic = 0.01;
  SolidMapOptions map;
  map.method = FractionMethod::Sampling;
  map.remap_distance = 0.1;
  const Vec3 u_in{0, 0.016, 0};
  int rc = 0;
  try {
    // The bed: a random packing of the Table 1 count, moving as in bench lbm --moving.
    const auto centres = lbm::testing::random_bed(6144, d, {32 * d, 64 * d, 6 * d}, 7, 300);
    std::vector<double> ys, rs;
    for (const Vec3& c : centres) { ys.push_back(c.y / dx); rs.push_back(0.5 * N); }
    auto gas = make_gas_solver(s, single, map, {}, true, layer_load(s.nx, s.ny, s.nz, ys, rs));
    std::vector<Vec3> F, T;
    auto timed = [&](auto&& body) {
      parallel::barrier();
      const double t0 = omp_get_wtime();
      body();
      parallel::barrier();
      return parallel::allreduce_max(omp_get_wtime() - t0);
    };
    gas->advance({}, u_in, F, T);  // warm-up
    const CommStats c0 = gas->comm_stats();
    const double fluid_s = timed([&] { for (int k = 0; k < steps; ++k) gas->advance({}, u_in, F, T); });
    const CommStats c1 = gas->comm_stats();
    std::vector<ParticleState> parts;
    std::vector<Vec3> vel;
    std::mt19937_64 rng(11);
    std::normal_distribution<double> nd(0, speed);
    const double dt = 0.036 * dx / 0.9;  // max_lattice_velocity 0.036 at 0.9 m/s
    for (const Vec3& c : centres) {
      vel.push_back({nd(rng), nd(rng), nd(rng)});
      parts.push_back({c * (1 / dx), vel.back() * (dt / dx), {}, 0.5 * N});
    }
    gas->advance(parts, u_in, F, T);
    const long long maps0 = gas->map_count();
    const double coupled_s = timed([&] {
      for (int k = 0; k < steps; ++k) {
        for (std::size_t p = 0; p < parts.size(); ++p) parts[p].x += vel[p] * (dt / dx);
        gas->advance(parts, u_in, F, T);
      }
    });
    const CommStats c2 = gas->comm_stats();
    const double nodes = double(s.nx) * s.ny * s.nz;
    const std::array<int, 3> g = parallel::requested_grid();
    if (parallel::is_root())
      std::printf(
          "{\"ranks\": %d, \"threads\": %d, \"grid_requested\": \"%dx%dx%d\", \"grid\": \"%dx%dx%d\", \"nodes\": %.0f, \"cells_per_diameter\": %g, "
          "\"precision\": \"%s\", \"steps\": %d, \"fluid_s_per_step\": %.6g, \"fluid_mlups\": %.4g, "
          "\"coupled_s_per_step\": %.6g, \"coupled_mlups\": %.4g, \"coupled_over_fluid\": %.4g, \"maps_per_step\": %.3g, "
          "\"halo_bytes_per_step_rank0\": %.6g, \"halo_s_per_step_rank0\": %.4g, \"halo_s_per_step_coupled_rank0\": %.4g, "
          "\"reduce_s_per_step_coupled_rank0\": %.4g, \"halo_parts_in_sweep\": %d}\n",
          parallel::size(), omp_get_max_threads(), g[0], g[1], g[2], c2.grid[0], c2.grid[1], c2.grid[2], nodes, N, single ? "float" : "double", steps,
          fluid_s / steps, nodes * steps / fluid_s * 1e-6, coupled_s / steps, nodes * steps / coupled_s * 1e-6,
          coupled_s / fluid_s, double(gas->map_count() - maps0) / steps, (c1.halo_bytes - c0.halo_bytes) / steps,
          (c1.halo_s - c0.halo_s) / steps, (c2.halo_s - c1.halo_s) / steps, (c2.reduce_s - c1.reduce_s) / steps, c2.halo_parts_in_sweep);
  } catch (const std::exception& e) {
    if (parallel::is_root()) std::fprintf(stderr, "bedlab-bench-mpi: %s\n", e.what());
    rc = 2;
  }
  parallel::finalize();
  return rc;
}
