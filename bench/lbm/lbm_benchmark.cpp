// LBM benchmark (see lbm_benchmark.h).
// cpu_seconds_per_step is the process CPU time (all threads): on a loaded machine
// mlups_per_cpu_thread = cells / (cpu time / threads) estimates the speed with the cores to itself.
// Table 1 box (32 d x 64 d x 6 d), no-slip x/z walls, Zou-He inlet (u = 0.02) and outlet. With
// coupled, the Table 1 static bed (6144 spheres, loose random packing below 26.1 mm) is mapped
// to solid fractions every step (as for a moving bed; map_seconds_per_step is that part) and the
// partially-saturated step runs: psm_seconds_per_step is psm_collide, which now includes the
// lattice sweep itself (the PSM update is fused into it); map_/psm_cpu_seconds_per_step: the same in
// process CPU time. force_torque_hash: FNV-1a of the bits of all forces and torques after the last
// step (equal = bit-identical).
#include "lbm_benchmark.h"

#include <omp.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <vector>

#include "lbm/lattice.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"
#include "random_bed.h"

namespace bedlab::bench {
namespace {

using namespace bedlab::lbm;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

template <class T>
std::string run(const LbmBenchOptions& o, int threads) {
  const double N = o.cells_per_diameter;
  bool coupled = o.coupled;
  LatticeSpec s;
  s.nx = int(32 * N + 0.5);
  s.ny = int(64 * N + 0.5);
  s.nz = int(6 * N + 0.5);
  s.bc = {Bc::NoSlip, Bc::NoSlip, Bc::VelocityInlet, Bc::PressureOutlet, Bc::NoSlip, Bc::NoSlip};
  if (o.cube > 0) {
    s.nx = s.ny = s.nz = o.cube;
    s.bc = {Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic, Bc::Periodic};
    coupled = false;
  }
  s.collision = o.collision;
  s.tau = 0.53;
  Lattice<T> lat(s);
  lat.set_streaming_stores(!o.plain_stores);
  lat.fill_equilibrium(0, {0, 0.02, 0});
  lat.set_inlet_velocity({0, 0.02, 0});
  SolidMapper mapper;
  SolidNodes nodes;
  std::vector<ParticleState> parts;
  std::vector<Vec3> F, Tq;
  if (coupled) {
    // Table 1: d = 0.9 mm, box 28.8 x 57.6 x 5.4 mm, 6144 spheres; lattice units x / dx, dx = d / N.
    const double d = 0.9e-3, dx = d / N;
    auto centres = bedlab::lbm::testing::random_bed(6144, d, {28.8e-3, 57.6e-3, 5.4e-3}, 7, 300);
    for (const auto& c : centres) parts.push_back({c * (1.0 / dx), {}, {}, 0.5 * N});
  }
  SolidMapOptions mo;
  PsmOptions po;
  double map_sec = 0, psm_sec = 0, map_cpu = 0, psm_cpu = 0;
  auto cpu_now = [] { return double(std::clock()) / CLOCKS_PER_SEC; };
  int step_no = 0;
  auto one = [&] {
    if (coupled) {
      const int K = std::abs(o.move_every);  // < 0: the same motion with the full map (cross-check)
      if (K > 0) {  // every K-th particle, a different set each step, back and forth by 1e-3 cell
        const double dxs = (step_no / K) % 2 ? -1e-3 : 1e-3;
        for (std::size_t p = std::size_t(step_no % K); p < parts.size(); p += std::size_t(K)) parts[p].x.x += dxs;
      }
      ++step_no;
      auto m0 = Clock::now();
      double c0 = cpu_now();
      if (o.move_every > 0) mapper.remap(lat.spec(), parts, mo, nodes);
      else mapper.map(lat.spec(), parts, mo, nodes);
      map_sec += since(m0);
      map_cpu += cpu_now() - c0;
      lat.stream_collide();
      auto p0 = Clock::now();
      c0 = cpu_now();
      psm_collide(lat, nodes, parts, po, F, Tq);  // runs the pending sweep with the PSM update fused in
      psm_sec += since(p0);
      psm_cpu += cpu_now() - c0;
      lat.finish_step();
    } else {
      lat.step();
    }
  };
  for (int k = 0; k < 3; ++k) one();  // warm-up
  map_sec = psm_sec = map_cpu = psm_cpu = 0;
  const std::clock_t c0 = std::clock();
  auto t0 = Clock::now();
  for (int k = 0; k < o.steps; ++k) one();
  const double sec = since(t0);
  const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
  const double cells = double(lat.cells());
  double load[3] = {0, 0, 0};
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf %lf %lf", &load[0], &load[1], &load[2]) != 3) load[0] = -1;
    std::fclose(f);
  }
  double fsum = 0;  // sum of the particles' F_y after the last step (a cross-check between variants)
  for (const Vec3& f : F) fsum += f.y;
  // FNV-1a over the bits of every particle's force and torque: equal hashes = bit-identical results
  // (a cross-check between code variants, e.g. the chord and node-by-node PSM paths).
  unsigned long long hash = 1469598103934665603ull;
  auto mix = [&hash](double v) {
    unsigned long long b;
    std::memcpy(&b, &v, sizeof b);
    hash = (hash ^ b) * 1099511628211ull;
  };
  for (const std::vector<Vec3>* v : {&F, &Tq})
    for (const Vec3& f : *v) { mix(f.x); mix(f.y); mix(f.z); }
  char buf[1200];
  std::snprintf(
      buf, sizeof buf,
      "{\"mlups\": %.2f, \"cells_per_diameter\": %g, \"nx\": %d, \"ny\": %d, \"nz\": %d, \"precision\": \"%s\", "
      "\"collision\": \"%s\", \"threads\": %d, \"coupled\": %s, \"solid_nodes\": %zu, \"steps\": %d, "
      "\"seconds_per_step\": %.5f, \"map_seconds_per_step\": %.5f, \"psm_seconds_per_step\": %.5f, "
      "\"map_cpu_seconds_per_step\": %.5f, \"psm_cpu_seconds_per_step\": %.5f, "
      "\"cpu_seconds_per_step\": %.5f, \"mlups_per_cpu_thread\": %.2f, \"stores\": \"%s\", \"loadavg_1min\": %.2f, \"force_y_sum\": %.9e, \"force_torque_hash\": \"%016llx\", \"move_every\": %d}",
      cells * o.steps / sec / 1e6, N, s.nx, s.ny, s.nz, sizeof(T) == 4 ? "float" : "double",
      o.collision == Collision::BGK ? "bgk" : "trt", threads, coupled ? "true" : "false", nodes.size(), o.steps,
      sec / o.steps, map_sec / o.steps, psm_sec / o.steps, map_cpu / o.steps, psm_cpu / o.steps, cpu / o.steps, cells * o.steps / (cpu / threads) / 1e6,
      o.plain_stores ? "plain" : "non-temporal", load[0], fsum, hash, o.move_every);
  return buf;
}

}  // namespace

std::string run_lbm_benchmark(const LbmBenchOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  const int threads = omp_get_max_threads();
  return o.single_precision ? run<float>(o, threads) : run<double>(o, threads);
}

}  // namespace bedlab::bench
