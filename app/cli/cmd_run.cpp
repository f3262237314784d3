// bedlab-cli run SCENE / resume DIR: run a scene headless (see run_driver.h for the outputs).
#include <omp.h>

#include <cstdio>
#include <filesystem>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "engine/simulation.h"
#include "io/checkpoint.h"
#include "run_driver.h"

namespace bedlab::cli {

namespace {
const char* kRunHelp =
    "usage: bedlab-cli run SCENE [--set path.to.key=value ...] [--out DIR] [--threads N]\n"
    "                  [--png-every DT] [--png-size WxH] [--movie] [--fps F] [--quiet]\n"
    "Writes into DIR (default out/<scene name>): snapshots.h5 (+ .xmf for ParaView),\n"
    "timeseries.csv, png/*.png (with --png-every or output.png_every_s), checkpoint.h5, summary.json.\n"
    "--set overrides any scene field, e.g. --set gas.inlet.velocity_m_per_s=0.25\n"
    "--movie: afterwards render every snapshot into DIR/movie.mp4 (bedlab-cli movie DIR [--fps F]).\n";
const char* kResumeHelp =
    "usage: bedlab-cli resume DIR [--threads N] [--png-every DT] [--png-size WxH] [--quiet]\n"
    "Continues the run whose outputs are in DIR from DIR/checkpoint.h5 to the scene's end.\n"
    "With the same thread count the result equals an uninterrupted run bitwise.\n";

void set_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}
}  // namespace

int cmd_run(const ArgList& argv) {
  Args a(argv, {"--set", "--out", "--threads", "--png-every", "--png-size", "--fps"}, {"--help", "--quiet", "--movie"});
  if (a.has("--help")) { std::fputs(kRunHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("run", std::string("expects one SCENE file\n") + kRunHelp);
  Scene scene = load_scene_file(a.positional()[0], a.values("--set"));
  set_threads(static_cast<int>(a.integer("--threads", scene.run.threads, 0, 1024)));
  DriveOptions o;
  o.png_every_s = a.number("--png-every", scene.output.png_every_s, 0, 1e6);
  o.png = parse_png_size(a.value("--png-size"));
  o.quiet = a.has("--quiet");
  o.out = a.value("--out").value_or((std::filesystem::path("out") / scene.name).string());
  ArgList movie = {o.out};
  for (const char* f : {"--fps", "--png-size"})
    if (auto v = a.value(f)) movie.insert(movie.end(), {f, *v});
  if (o.quiet) movie.push_back("--quiet");
  if (a.has("--fps") && !a.has("--movie")) throw InputError("--fps", "only with --movie");
  Simulation sim(scene);
  const int rc = drive(sim, o);
  return rc == kExitOk && a.has("--movie") ? cmd_movie(movie) : rc;
}

int cmd_resume(const ArgList& argv) {
  Args a(argv, {"--threads", "--png-every", "--png-size"}, {"--help", "--quiet"});
  if (a.has("--help")) { std::fputs(kResumeHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("resume", std::string("expects one run DIR\n") + kResumeHelp);
  DriveOptions o;
  o.out = a.positional()[0];
  Checkpoint ck = read_checkpoint(checkpoint_path(o.out).string());
  Scene scene = parse_scene(ck.scene);
  set_threads(static_cast<int>(a.integer("--threads", scene.run.threads, 0, 1024)));
  o.png_every_s = a.number("--png-every", scene.output.png_every_s, 0, 1e6);
  o.png = parse_png_size(a.value("--png-size"));
  o.quiet = a.has("--quiet");
  o.resumed = true;
  Simulation sim(scene, ck.particles);
  sim.restore_checkpoint(ck.particles, ck.time_s, ck.step, ck.extra_state);
  if (!o.quiet) std::fprintf(stderr, "resuming %s at t = %.6g s (step %lld)\n", o.out.c_str(), ck.time_s,
                             static_cast<long long>(ck.step));
  return drive(sim, o);
}

}  // namespace bedlab::cli
