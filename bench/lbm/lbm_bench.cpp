// bench_lbm [--cells-per-diameter N] [--precision float|double] [--threads N] [--steps S] [--coupled]
//           [--collision bgk|trt] [--plain-stores] [--cube L]
// --cube L: a periodic L^3 box instead of the Table 1 box (DRAM-bound reference size, e.g. 256).
// --plain-stores: ordinary stores in the sweep instead of non-temporal ones.
// cpu_seconds_per_step is the process CPU time (all threads): on a loaded machine
// mlups_per_cpu_thread = cells / (cpu time / threads) estimates the speed with the cores to itself.
// Table 1 box (32 d x 64 d x 6 d), no-slip x/z walls, Zou-He inlet (u = 0.02) and outlet. With
// --coupled, the Table 1 static bed (6144 spheres, loose random packing below 26.1 mm) is mapped
// to solid fractions every step and the partially-saturated pass runs. Prints one JSON line.
#include <omp.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <string>

#include "lbm/lattice.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"
#include "random_bed.h"

using namespace bedlab::lbm;

template <class T>
static void run(double N, int steps, bool coupled, Collision col, const char* prec, int threads, bool plain, int cube) {
  LatticeSpec s;
  s.nx = int(32 * N + 0.5);
  s.ny = int(64 * N + 0.5);
  s.nz = int(6 * N + 0.5);
  s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::NoSlip, Bc::NoSlip};
  if (cube > 0) {
    s.nx = s.ny = s.nz = cube;
    s.bc = {Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic};
    coupled = false;
  }
  s.collision = col;
  s.tau = 0.53;
  Lattice<T> lat(s);
  lat.set_streaming_stores(!plain);
  lat.fill_equilibrium(0, {0, 0.02, 0});
  lat.set_inlet_velocity({0, 0.02, 0});
  SolidMapper mapper;
  SolidNodes nodes;
  std::vector<ParticleState> parts;
  std::vector<bedlab::Vec3> F, Tq;
  if (coupled) {
    // Table 1: d = 0.9 mm, box 28.8 x 57.6 x 5.4 mm, 6144 spheres; lattice units x / dx, dx = d / N.
    const double d = 0.9e-3, dx = d / N;
    auto centres = bedlab::lbm::testing::random_bed(6144, d, {28.8e-3, 57.6e-3, 5.4e-3}, 7, 300);
    for (const auto& c : centres) parts.push_back({c * (1.0 / dx), {}, {}, 0.5 * N});
  }
  SolidMapOptions mo;
  PsmOptions po;
  double map_sec = 0;
  auto one = [&] {
    if (coupled) {
      auto m0 = std::chrono::steady_clock::now();
      mapper.map(lat.spec(), parts, mo, nodes);
      map_sec += std::chrono::duration<double>(std::chrono::steady_clock::now() - m0).count();
      lat.stream_collide();
      psm_collide(lat, nodes, parts, po, F, Tq);
      lat.finish_step();
    } else {
      lat.step();
    }
  };
  for (int k = 0; k < 3; ++k) one();  // warm-up
  map_sec = 0;
  const std::clock_t c0 = std::clock();
  auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k) one();
  double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  double mlups = double(lat.cells()) * steps / sec / 1e6;
  double load[3] = {0, 0, 0};
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
    std::fclose(f);
  }
  std::printf(
      "{\"mlups\": %.2f, \"cells_per_diameter\": %g, \"nx\": %d, \"ny\": %d, \"nz\": %d, \"precision\": \"%s\", "
      "\"collision\": \"%s\", \"threads\": %d, \"coupled\": %s, \"solid_nodes\": %zu, \"steps\": %d, "
      "\"seconds_per_step\": %.5f, \"map_seconds_per_step\": %.5f, \"cpu_seconds_per_step\": %.5f, "
      "\"mlups_per_cpu_thread\": %.2f, \"stores\": \"%s\", \"loadavg_1min\": %.2f}\n",
      mlups, N, s.nx, s.ny, s.nz, prec, col == Collision::BGK ? "bgk" : "trt", threads, coupled ? "true" : "false",
      nodes.size(), steps, sec / steps, map_sec / steps, cpu / steps,
      double(lat.cells()) * steps / (cpu / threads) / 1e6, plain ? "plain" : "non-temporal", load[0]);
}

int main(int argc, char** argv) {
  double N = 6;
  int threads = 0, steps = 20;
  bool coupled = false, plain = false;
  int cube = 0;
  std::string prec = "double";
  Collision col = Collision::BGK;
  for (int a = 1; a < argc; ++a) {
    auto arg = [&](const char* k) { return std::strcmp(argv[a], k) == 0 && a + 1 < argc; };
    if (arg("--cells-per-diameter")) N = std::stod(argv[++a]);
    else if (arg("--precision")) prec = argv[++a];
    else if (arg("--threads")) threads = std::stoi(argv[++a]);
    else if (arg("--steps")) steps = std::stoi(argv[++a]);
    else if (arg("--collision")) col = std::string(argv[++a]) == "trt" ? Collision::TRT : Collision::BGK;
    else if (arg("--cube")) cube = std::stoi(argv[++a]);
    else if (std::strcmp(argv[a], "--coupled") == 0) coupled = true;
    else if (std::strcmp(argv[a], "--plain-stores") == 0) plain = true;
    else {
      std::fprintf(stderr, "unknown argument %s\n", argv[a]);
      return 2;
    }
  }
  if (threads > 0) omp_set_num_threads(threads);
  threads = omp_get_max_threads();
  if (prec == "float") run<float>(N, steps, coupled, col, "float", threads, plain, cube);
  else run<double>(N, steps, coupled, col, "double", threads, plain, cube);
  return 0;
}
