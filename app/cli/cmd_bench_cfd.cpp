// bedlab-cli bench cfd: cost of CFD-DEM on the Table 1 bed at U = 0.3 m/s (the bubbling
// scene, paper-cfd-dem-bubbling.json, started from the settled Table 1 bed), split into DEM,
// coupling and gas, against the same bed with gas.model = none (DEM only).
//
//   wall s per simulated s = wall time of the timed steps / simulated time
//   dem      = every effect except gas:cfd, plus integration (total - gas:cfd's add_forces);
//              contacts = the particle-particle contact effect alone (part of dem)
//   gas      = the SIMPLE solve (gas_solver_wall_s of the effect)
//   coupling = the rest of gas:cfd's add_forces: void-fraction mapping, drag linearisation,
//              particle forces, applying the held forces on every DEM step
// On a loaded machine the wall split is inflated by waiting; cpu_s_per_sim_s (process CPU
// time) and ratio_cpu compare the two runs by the work they did.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <string>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "engine/simulation.h"
#include "scene/scene.h"

namespace bedlab::cli {

namespace {
const char* kCfdHelp =
    "usage: bedlab-cli bench cfd [--scene FILE] [--warmup-s T] [--sim-s T] [--no-dem-only]\n"
    "Times CFD-DEM on the Table 1 bed at U = 0.3 m/s (default scene\n"
    "resources/scenes/paper-cfd-dem-bubbling.json, needs out/table1/snapshots.h5): --warmup-s (default\n"
    "0.01) untimed, then --sim-s (default 0.02) timed; then the same with gas.model = none.\n"
    "Prints one JSON line: wall s per simulated s (total, dem, coupling, gas), particle-steps/s,\n"
    "the ratio CFD-DEM / DEM only, and the 1-min load average.\n";

double load_average() {
  std::ifstream f("/proc/loadavg");
  double l = -1;
  f >> l;
  return l;
}

struct Timing {
  double wall = 0, cpu = 0, sim = 0, gas_effect = 0, gas_solver = 0, contacts = 0;
  long long steps = 0;
  std::size_t particles = 0;
};

Timing time_run(const std::string& path, const std::vector<std::string>& overrides, double warmup, double sim_s) {
  Simulation sim(load_scene_file(path, overrides));
  sim.advance_to(warmup);
  auto effect_wall = [&](const char* name) {
    for (const auto& e : sim.effects())
      if (e->name() == name) return e->wall_seconds;
    return 0.0;
  };
  auto gas_wall = [&] { return effect_wall("gas:cfd"); };
  auto solver_wall = [&] {
    auto it = sim.diagnostics().find("gas_solver_wall_s");
    return it == sim.diagnostics().end() ? 0.0 : it->second;
  };
  Timing t;
  const double g0 = gas_wall(), s0 = solver_wall(), k0c = effect_wall("contacts"), t0 = sim.time_s();
  const long long n0 = sim.step_count();
  const auto c0 = std::chrono::steady_clock::now();
  const std::clock_t k0 = std::clock();
  sim.advance_to(t0 + sim_s);
  t.cpu = static_cast<double>(std::clock() - k0) / CLOCKS_PER_SEC;  // process CPU time (all threads)
  t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  t.sim = sim.time_s() - t0;
  t.steps = sim.step_count() - n0;
  t.gas_effect = gas_wall() - g0;
  t.contacts = effect_wall("contacts") - k0c;
  t.gas_solver = solver_wall() - s0;
  t.particles = sim.particles().n_local;
  return t;
}
}  // namespace

int cmd_bench_cfd(const ArgList& argv) {
  Args a(argv, {"--scene", "--warmup-s", "--sim-s"}, {"--no-dem-only", "--help"});
  if (a.has("--help")) { std::fputs(kCfdHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1 || a.positional()[0] != "cfd")
    throw InputError("bench", std::string("expects \"cfd\"\n") + kCfdHelp);
  const std::string scene =
      a.value("--scene").value_or(std::string(BEDLAB_SOURCE_DIR) + "/resources/scenes/paper-cfd-dem-bubbling.json");
  const double warmup = a.number("--warmup-s", 0.01, 0, 100), sim_s = a.number("--sim-s", 0.02, 1e-6, 100);
  const double load0 = load_average();
  const Timing c = time_run(scene, {}, warmup, sim_s);
  char buf[1024];
  const double per = 1.0 / c.sim;
  std::snprintf(buf, sizeof buf,
                "{\"scene\":\"%s\",\"particles\":%zu,\"steps\":%lld,\"sim_s\":%.6g,\"cfd_dem\":{\"wall_s_per_sim_s\":%.4g,"
                "\"dem\":%.4g,\"coupling\":%.4g,\"gas\":%.4g,\"particle_steps_per_s\":%.4g,\"cpu_s_per_sim_s\":%.4g,"
                "\"particle_steps_per_cpu_s\":%.4g,\"contacts\":%.4g}",
                scene.c_str(), c.particles, c.steps, c.sim, c.wall * per, (c.wall - c.gas_effect) * per,
                (c.gas_effect - c.gas_solver) * per, c.gas_solver * per, c.particles * c.steps / c.wall, c.cpu * per,
                c.particles * c.steps / c.cpu, c.contacts * per);
  std::string out = buf;
  if (!a.has("--no-dem-only")) {
    const Timing d = time_run(scene, {"gas.model=none"}, warmup, sim_s);
    std::snprintf(buf, sizeof buf, ",\"dem_only\":{\"wall_s_per_sim_s\":%.4g,\"particle_steps_per_s\":%.4g,\"cpu_s_per_sim_s\":%.4g,"
                  "\"contacts\":%.4g},\"ratio\":%.4g,\"ratio_cpu\":%.4g",
                  d.wall / d.sim, d.particles * d.steps / d.wall, d.cpu / d.sim, d.contacts / d.sim, (c.wall / c.sim) / (d.wall / d.sim),
                  (c.cpu / c.sim) / (d.cpu / d.sim));
    out += buf;
  }
  std::snprintf(buf, sizeof buf, ",\"load_average_1min\":[%.2f,%.2f]}", load0, load_average());
  out += buf;
  std::printf("%s\n", out.c_str());
  std::fflush(stdout);
  return kExitOk;
}

}  // namespace bedlab::cli
