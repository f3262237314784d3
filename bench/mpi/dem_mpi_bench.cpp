// bedlab-bench-dem-mpi: the DEM of the Table 1 bed (bench/dem's peers' case: 6144 spheres, dt
// 2e-6 s, skin 0.135 mm) on the ranks of mpiexec, replicated or cut into slabs
// (dem_mpi/decomposed_dem.h): `steps` steps of the settling lattice, then of the bed settled to
// t = 0.2 s (read from --settled-cache, written by bedlab-bench-dem, or settled here). One JSON
// line from rank 0 per phase; wall times are the slowest rank's.
//   mpiexec -n P bedlab-bench-dem-mpi [--mode replicated|slab|slab:x|..] [--steps S]
//                                     [--phases settling,settled] [--settled-cache FILE]
#include <omp.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dem_benchmark.h"
#include "dem_mpi/decomposed_dem.h"
#include "engine/simulation.h"
#include "metrics/bed_metrics.h"
#include "parallel/comm.h"

using namespace bedlab;

namespace {
// bedlab-bench-dem's --settled-cache layout: n, then pos, vel, omega, radius, mass, inv_mass,
// inv_inertia, id.
bool load_bed(const std::string& path, Particles& p) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  std::uint64_t n = 0;
  bool ok = std::fread(&n, sizeof n, 1, f) == 1;
  if (ok) p.resize(n);
  auto rd = [&](auto& v) { ok = ok && std::fread(v.data(), sizeof v[0], v.size(), f) == v.size(); };
  rd(p.pos); rd(p.vel); rd(p.omega); rd(p.radius); rd(p.mass); rd(p.inv_mass); rd(p.inv_inertia); rd(p.id);
  std::fclose(f);
  return ok;
}

void timed(Simulation& sim, const char* phase, long steps) {
  const auto* dd = sim.decomposed_dem();
  const double e0 = dd ? dd->exchange_s() : 0;
  const long long r0 = dd ? dd->rebuilds() : 0;
  parallel::barrier();
  const double t0 = omp_get_wtime();
  for (long k = 0; k < steps; ++k) sim.step();
  const double mine = omp_get_wtime() - t0;
  const double wall = parallel::allreduce_max(mine);
  const double exch = parallel::allreduce_max(dd ? dd->exchange_s() - e0 : 0.0);
  double ghosts = static_cast<double>(sim.particles().size() - sim.particles().n_local);
  parallel::allreduce_sum(&ghosts, 1);
  const Particles& all = sim.output_particles();
  if (!parallel::is_root()) return;
  const BedMetrics m = bed_metrics(all, sim.scene().box_m);
  std::printf(
      "{\"phase\": \"%s\", \"ranks\": %d, \"threads\": %d, \"dem\": \"%s\", \"particles\": %zu, \"steps\": %ld, "
      "\"wall_s\": %.6g, \"particle_steps_per_s\": %.6g, \"exchange_s_max_rank\": %.6g, \"rebuilds\": %lld, "
      "\"ghosts_per_rank\": %.1f, \"bed_height_m\": %.6g}\n",
      phase, parallel::size(), omp_get_max_threads(), dd ? "slab" : "replicated", all.size(), steps, wall,
      all.size() * steps / wall, exch, dd ? dd->rebuilds() - r0 : -1LL, ghosts / parallel::size(), m.bed_height_m);
  std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
  parallel::init(&argc, &argv);
  long steps = 4000;
  std::string phases = "settling,settled", cache;
  int rc = 0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      const std::string v = argv[++i];
      if (a == "--mode") dem_mpi::set_requested_mode(dem_mpi::parse_mode(v));
      else if (a == "--steps") steps = std::atol(v.c_str());
      else if (a == "--phases") phases = v;
      else if (a == "--settled-cache") cache = v;
      else throw std::invalid_argument("unknown option " + a);
    }
    Simulation sim(bench::dem_peers_scene());
    if (phases.find("settling") != std::string::npos) timed(sim, "settling", steps);
    if (phases.find("settled") != std::string::npos) {
      Particles bed;
      if (cache.empty() || !load_bed(cache, bed)) {
        sim.advance_to(0.2);
        bed = sim.decomposed_dem() ? sim.decomposed_dem()->gather(sim.particles(), true) : sim.particles();
      }
      sim.restore(bed, 0.2, 100000);
      timed(sim, "settled", steps);
    }
  } catch (const std::exception& e) {
    if (parallel::is_root()) std::fprintf(stderr, "bedlab-bench-dem-mpi: %s\n", e.what());
    rc = 2;
  }
  parallel::finalize();
  return rc;
}
