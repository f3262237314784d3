// bedlab-cli scene check|explain SCENE: validate a scene; list the effects built, why, and cost.
// bedlab-cli scene doc: the scene file reference (docs/scene.md) from the field declarations.
#include <chrono>
#include <cstdio>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "engine/simulation.h"
#include "scene_doc.h"

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli scene check SCENE [--set k=v ...]\n"
    "       bedlab-cli scene explain SCENE [--set k=v ...] [--steps N]\n"
    "       bedlab-cli scene doc > docs/scene.md\n"
    "check validates every field (and builds the effects, which checks their own parameters).\n"
    "explain prints each effect, whether it is built and why, then runs N steps (default 200)\n"
    "and prints each built effect's wall time per step.\n"
    "doc prints the scene file reference (every field, its range, default and meaning) as Markdown.\n";
}

int cmd_scene(const ArgList& argv) {
  Args a(argv, {"--set", "--steps"}, {"--help"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
  if (a.positional().size() == 1 && a.positional()[0] == "doc") {
    std::fputs(scene_reference_markdown().c_str(), stdout);
    return kExitOk;
  }
  if (a.positional().size() != 2 || (a.positional()[0] != "check" && a.positional()[0] != "explain"))
    throw InputError("scene", std::string("expects \"check SCENE\", \"explain SCENE\" or \"doc\"\n") + kHelp);
  const std::string& verb = a.positional()[0];
  Scene scene = load_scene_file(a.positional()[1], a.values("--set"));
  if (verb == "check") {
    Simulation sim(scene);  // builds effects: their own parameter checks run too
    for (const std::string& w : sim.warnings()) std::fprintf(stderr, "warning: %s\n", w.c_str());
    std::printf("%s: ok (%lld particles, dt = %.3g s, %zu effects built)\n", a.positional()[1].c_str(),
                scene.particles.count, sim.dt_s(), sim.effects().size());
    return kExitOk;
  }
  long steps = static_cast<long>(a.integer("--steps", 200, 0, 100000000));
  Simulation sim(scene);
  std::printf("scene \"%s\": %lld particles, dt = %.4g s\n", scene.name.c_str(), scene.particles.count, sim.dt_s());
  std::printf("effects:\n");
  for (const auto& p : sim.plan())
    std::printf("  [%s] %-14s %s\n", p.built ? "built" : " off ", p.name.c_str(), p.why.c_str());
  auto t0 = std::chrono::steady_clock::now();
  for (long s = 0; s < steps; ++s) sim.step();
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (steps > 0) {
    std::printf("cost after %ld steps (%.3f s wall, %.3f ms per step):\n", steps, wall, 1e3 * wall / steps);
    double accounted = 0;
    for (const auto& e : sim.effects()) {
      accounted += e->wall_seconds;
      std::printf("  %-14s %9.4f ms/step  %5.1f %%\n", e->name().c_str(), 1e3 * e->wall_seconds / steps,
                  wall > 0 ? 100 * e->wall_seconds / wall : 0);
    }
    std::printf("  %-14s %9.4f ms/step  %5.1f %%\n", "integration", 1e3 * (wall - accounted) / steps,
                wall > 0 ? 100 * (wall - accounted) / wall : 0);
  }
  return kExitOk;
}

}  // namespace bedlab::cli
