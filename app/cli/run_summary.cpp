#include "run_summary.h"

#include <omp.h>

#include <vector>

#include "metrics/first_void.h"
#include "parallel/comm.h"

namespace bedlab::cli {

namespace {
// first_void_time_s: the first-void rule (core/metrics/first_void.h) over the recorded samples
// that carry the bubble metric; null when the rule never fires; absent without the metric.
void add_first_void(Json& j, const RunRecorder& rec) {
  std::vector<VoidSample> v;
  for (const auto& s : rec.samples()) {
    auto p = s.values.find("bubble_present"), a = s.values.find("bubble_area_fraction");
    if (p != s.values.end() && a != s.values.end()) v.push_back({s.time_s, p->second, a->second});
  }
  if (v.empty()) return;
  const FirstVoid f = first_void(v);
  j["first_void_time_s"] = f.first_void_time_s ? Json(*f.first_void_time_s) : Json(nullptr);
}
}  // namespace

Json run_summary(const Simulation& sim, const RunRecorder& rec, const RunClock& clock, const std::string& failure) {
  Json j;
  j["status"] = failure.empty() ? "ok" : "numerical_failure";
  if (!failure.empty()) j["failure"] = failure;
  j["scene"] = sim.scene().source;
  Json effects = Json::array();
  for (const auto& p : sim.plan()) effects.push_back({{"name", p.name}, {"built", p.built}, {"why", p.why}});
  j["effects"] = effects;
  j["warnings"] = sim.warnings();
  const long long steps = sim.step_count(), seg_steps = clock.segment_steps;
  Json cost = Json::object();
  double accounted = 0;
  for (const auto& e : sim.effects()) {
    cost[e->name()] = {{"wall_s", e->wall_seconds}, {"ms_per_step", seg_steps ? 1e3 * e->wall_seconds / seg_steps : 0.0}};
    accounted += e->wall_seconds;
  }
  cost["integration_and_output"] = {{"wall_s", clock.segment_wall_s - accounted}};
  j["cost_per_effect"] = cost;
  const double wall_s = clock.earlier_wall_s + clock.segment_wall_s;
  j["sim_time_s"] = sim.time_s();
  j["wall_time_s"] = wall_s;
  j["run_segments"] = clock.segments;
  j["segment_wall_time_s"] = clock.segment_wall_s;
  j["steps"] = steps;
  j["dt_s"] = sim.dt_s();
  j["threads"] = omp_get_max_threads();
  if (parallel::size() > 1) {
    j["mpi_ranks"] = parallel::size();
    j["dem_decomposition"] = sim.decomposed_dem() ? "slab" : "replicated";
  }
  j["sim_s_per_wall_s"] = wall_s > 0 ? sim.time_s() / wall_s : 0.0;
  j["particle_steps_per_s"] = wall_s > 0 ? steps * double(sim.particle_count()) / wall_s : 0.0;
  Json fig = rec.summary();
  // Final-state figures (bed height and void fraction at the end of the run).
  if (!rec.samples().empty())
    for (const char* k : {"bed_height_m", "bed_void_fraction", "kinetic_energy_J"})
      if (rec.samples().back().values.count(k)) fig[std::string("final_") + k] = rec.samples().back().values.at(k);
  for (auto it = fig.begin(); it != fig.end(); ++it) j[it.key()] = it.value();
  if (!rec.samples().empty()) {
    for (const char* k : {"bed_height_m", "bed_void_fraction"})
      if (rec.samples().back().values.count(k)) j[k] = rec.samples().back().values.at(k);
  }
  add_first_void(j, rec);
  return j;
}

}  // namespace bedlab::cli
