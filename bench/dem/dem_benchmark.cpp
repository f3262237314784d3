#include "dem_benchmark.h"

#include <omp.h>

#include <chrono>
#include <nlohmann/json.hpp>

#include "metrics/bed_metrics.h"
#include "dem/contact_effect.h"
#include "dem/dem_driver.h"

namespace bedlab::bench {

Scene dem_peers_scene() {
  Scene s;
  s.name = "dem-bench-peers";
  s.box_m = {28.8e-3, 57.6e-3, 5.4e-3};
  s.particles.count = 6144;
  s.particles.diameter_m = 0.9e-3;
  s.particles.density_kg_per_m3 = 1000;
  s.particles.sizes.kind = "uniform";            // d uniform in [0.855, 0.945] mm
  s.particles.material.normal_damping = "textbook";
  s.particles.material.damping_mass = "nominal";  // gamma_n fixed from the nominal sphere
  s.particles.material.tangential_damping = 0;    // no tangential dashpot (dampflag 0)
  s.packing.kind = "lattice";
  s.packing.seed = 20240607;                      // = gen_data.py, bit for bit
  s.packing.lattice_spacing_m = {0.96e-3, 0.96e-3, 1.08e-3};
  s.packing.initial_speed_m_per_s = 0.05;
  s.run.dt_s = 2e-6;
  s.run.neighbour_skin_m = 1.35e-4;
  return s;
}

namespace {
long long builds(const dem::DemDriver& d) {
  for (const auto& e : d.effects())
    if (auto* c = dynamic_cast<const dem::ContactEffect*>(e.get())) return c->neighbors().builds();
  return 0;
}

nlohmann::ordered_json timed(dem::DemDriver& d, long steps) {
  const long long b0 = builds(d);
  const auto t0 = std::chrono::steady_clock::now();
  d.run(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {{"particle_steps_per_s", static_cast<double>(d.particles().size()) * steps / wall},
          {"wall_s", wall},
          {"neighbour_builds", builds(d) - b0}};
}
}  // namespace

std::string run_dem_benchmark(int threads, long steps) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  dem::DemDriver d(dem_peers_scene());
  nlohmann::ordered_json out;
  out["threads"] = threads;
  out["steps"] = steps;
  out["particles"] = d.particles().size();
  out["settling"] = timed(d, steps);
  d.advance_to(0.2);
  out["settled"] = timed(d, steps);
  const BedMetrics m = bed_metrics(d.particles(), d.scene().box_m);
  out["top_centre_m"] = m.top_centre_m;
  out["bed_height_m"] = m.bed_height_m;
  out["bed_void_fraction"] = m.bed_void_fraction;
  omp_set_num_threads(saved);
  return out.dump();
}

}  // namespace bedlab::bench
