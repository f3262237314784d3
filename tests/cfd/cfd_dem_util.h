// Helpers of the CFD-DEM tests that run the whole engine (Simulation with the DEM effects and
// "gas:cfd"): a reduced Table 1 bed poured by random fill and settled without gas, and a loop
// that samples the frames into a RunRecorder the way bedlab-cli run does.
//
// Reduced for test time: springs 10x softer than Table 1 (k_n = 100 N/m, ~3x longer DEM steps);
// the fluidised plateau and U_mf are force balances and do not depend on k_n.
#pragma once
#include <numbers>
#include <string>
#include <vector>

#include "engine/run_recorder.h"
#include "engine/simulation.h"
#include "scene/scene.h"

namespace bedlab::cfd::test {

// Table 1 material and gas, box width x (m), count particles, inlet {times, velocities}.
inline Json cfd_dem_bed(double width_m, int count, const std::vector<double>& times,
                        const std::vector<double>& velocities) {
  return Json{{"version", 1},
              {"name", "cfd-dem-test"},
              {"domain", {{"size_m", {width_m, 0.0576, 0.0054}}}},
              {"walls", {{"y_min", "wall"}, {"y_max", "wall"}}},
              {"particles",
               {{"count", count},
                {"diameter_m", 0.0009},
                {"density_kg_per_m3", 1000},
                {"size_distribution", {{"kind", "paper"}, {"min_factor", 0.95}, {"max_factor", 1.05}}},
                {"material", {{"kn_N_per_m", 100}, {"kt_N_per_m", 50}, {"restitution", 0.9}, {"friction", 0.1}}}}},
              {"packing", {{"kind", "random_fill"}, {"seed", 3}, {"fill_height_m", 0.03}, {"initial_speed_m_per_s", 0.02}}},
              {"gas",
               {{"model", "cfd"},
                {"drag", "beetstra"},
                {"inlet", {{"kind", "steps"}, {"times_s", times}, {"velocities_m_per_s", velocities}}},
                {"cfd", {{"cell_size_diameters", 3}, {"void_fraction_mapping", "divided"}}}}},
              {"run", {{"duration_s", 1.0}, {"dt_fraction_of_collision_time", 0.05}}}};
}

// Steps sim to t_end, adding a sample (frame diagnostics) every dt_sample to rec.
inline void run_sampled(Simulation& sim, RunRecorder& rec, double t_end, double dt_sample) {
  double next = 0;
  while (sim.time_s() < t_end) {
    if (sim.time_s() >= next) {
      Frame f = sim.make_frame();
      rec.add({sim.time_s(), f.inlet_velocity_m_per_s, f.diagnostics});
      next += dt_sample;
    }
    sim.step();
  }
}

// (sum of particle masses - gas density x particle volume) g / cross-section, Pa.
inline double buoyant_weight_per_area(const Simulation& sim) {
  const Particles& p = sim.particles();
  double m = 0, v = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    m += p.mass[i];
    v += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
  }
  const Scene& s = sim.scene();
  return (m - s.gas.density_kg_per_m3 * v) * 9.81 / (s.box_m.x * s.box_m.z);
}

// Mean of a sampled key over [t0, t1).
inline double window_mean(const RunRecorder& rec, const std::string& key, double t0, double t1) {
  double sum = 0;
  long n = 0;
  for (const auto& s : rec.samples())
    if (s.time_s >= t0 && s.time_s < t1 && s.values.count(key)) {
      sum += s.values.at(key);
      ++n;
    }
  return n ? sum / n : 0.0 / 0.0;
}

}  // namespace bedlab::cfd::test
