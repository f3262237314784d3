// bedlab-bench-effects: does a scene without gas, friction or rotation pay for them?
// One bed (1000 particles, 16 x 22 x 6 d box, settled for 0.05 s untimed), then the same packing
// stepped under each effect configuration, interleaved over R rounds (so a load change on the
// shared machine hits all configurations alike); ms per step = median over the rounds, and each
// ratio is against the DEM-only configuration (gravity, contacts, walls) of the same run.
// Usage: bedlab-bench-effects [--steps N] [--rounds R] [--threads T] [--json FILE]
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "engine/simulation.h"
#include "scene/scene.h"

using namespace bedlab;

namespace {

Json bed_json() {
  return {{"version", 1},
          {"name", "bench-effects"},
          {"domain", {{"size_m", {14.4e-3, 19.8e-3, 5.4e-3}}}},
          {"walls", {{"y_max", "open"}}},
          {"particles", {{"count", 1000}, {"diameter_m", 0.9e-3}, {"density_kg_per_m3", 1000},
                         {"size_distribution", {{"kind", "mono"}}},
                         {"material", {{"kn_N_per_m", 1000}, {"kt_N_per_m", 500}, {"restitution", 0.9}, {"friction", 0.1}}}}},
          {"packing", {{"kind", "lattice"}, {"seed", 3}, {"initial_speed_m_per_s", 0.02}}},
          {"effects", {{"friction", false}, {"rotation", false}}},
          {"run", {{"duration_s", 1.0}, {"dt_s", 4e-6}}},
          {"output", {{"hdf5", false}}}};
}

struct Config {
  std::string name;
  Json patch;  // merged into the bed scene
};

std::vector<std::string> built_effects(const Simulation& s) {
  std::vector<std::string> v;
  for (const auto& p : s.plan())
    if (p.built) v.push_back(p.name);
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  long steps = 2000;
  int rounds = 3, threads = 1;
  std::string json_file;
  for (int i = 1; i < argc; ++i) {
    auto next = [&](const char* flag) -> const char* {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", flag); std::exit(2); }
      return argv[++i];
    };
    if (!std::strcmp(argv[i], "--steps")) steps = std::atol(next("--steps"));
    else if (!std::strcmp(argv[i], "--rounds")) rounds = std::atoi(next("--rounds"));
    else if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(next("--threads"));
    else if (!std::strcmp(argv[i], "--json")) json_file = next("--json");
    else { std::fprintf(stderr, "usage: bedlab-bench-effects [--steps N] [--rounds R] [--threads T] [--json FILE]\n"); return 2; }
  }
  if (steps < 1 || rounds < 1 || threads < 1) { std::fprintf(stderr, "steps, rounds, threads must be >= 1\n"); return 2; }
  omp_set_num_threads(threads);

  // Settle the bed once (untimed): DEM only.
  Simulation settle(parse_scene(bed_json()));
  settle.advance_to(0.05);
  const Particles packing = settle.particles();

  const Json gas_cfd = {{"gas", {{"model", "cfd"}, {"inlet", {{"velocity_m_per_s", 0.1}}}}}};
  const Json gas_lbm = {{"gas", {{"model", "lbm"}, {"inlet", {{"velocity_m_per_s", 0.1}}}, {"lbm", {{"cells_per_diameter", 4}}}}}};
  std::vector<Config> configs = {
      {"dem only (no gas, friction, rotation)", Json::object()},
      {"friction switched on, material friction 0", {{"effects", {{"friction", true}, {"rotation", true}}},
                                                     {"particles", {{"material", {{"friction", 0.0}}}}}}},
      {"+ friction", {{"effects", {{"friction", true}}}}},
      {"+ friction + rotation", {{"effects", {{"friction", true}, {"rotation", true}}}}},
      {"+ gas:cfd (3 d cells)", gas_cfd},
      {"+ gas:lbm (4 cells/d)", gas_lbm},
  };
  std::vector<std::vector<double>> ms(configs.size());
  std::vector<std::vector<std::string>> built(configs.size());
  using clock = std::chrono::steady_clock;
  for (int r = 0; r < rounds; ++r)
    for (std::size_t c = 0; c < configs.size(); ++c) {
      Json j = bed_json();
      j.merge_patch(configs[c].patch);
      Simulation sim(parse_scene(j), packing);
      for (int w = 0; w < 50; ++w) sim.step();  // warm: neighbour list, gas start-up
      auto t0 = clock::now();
      for (long s = 0; s < steps; ++s) sim.step();
      ms[c].push_back(1e3 * std::chrono::duration<double>(clock::now() - t0).count() / steps);
      built[c] = built_effects(sim);
    }
  double base = median(ms[0]);
  char load[64] = "?";
  if (FILE* f = std::fopen("/proc/loadavg", "r")) { if (!std::fgets(load, sizeof load, f)) load[0] = 0; std::fclose(f); }
  std::printf("bench effects: %zu particles, %ld steps x %d rounds, %d thread(s), load %s", packing.size(), steps,
              rounds, threads, load);
  std::printf("%-45s %10s %8s  %s\n", "configuration", "ms/step", "ratio", "built effects");
  Json out = {{"particles", packing.size()}, {"steps", steps}, {"rounds", rounds}, {"threads", threads},
              {"load", load}, {"configs", Json::array()}};
  for (std::size_t c = 0; c < configs.size(); ++c) {
    std::string list;
    for (const auto& b : built[c]) list += (list.empty() ? "" : ", ") + b;
    const double m = median(ms[c]);
    std::printf("%-45s %10.4f %8.3f  %s\n", configs[c].name.c_str(), m, m / base, list.c_str());
    out["configs"].push_back({{"name", configs[c].name}, {"ms_per_step_median", m}, {"ms_per_step_rounds", ms[c]},
                              {"ratio_to_dem_only", m / base}, {"built", built[c]}});
  }
  if (!json_file.empty()) std::ofstream(json_file) << out.dump(2) << "\n";
  return 0;
}
