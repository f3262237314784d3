// bedlab-cli run SCENE / resume DIR: run a scene headless (see run_driver.h for the outputs).
#include <omp.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#include "dem_mpi/slab_layout.h"
#include "engine/simulation.h"
#include "io/checkpoint.h"
#include "parallel/comm.h"
#include "run_driver.h"

namespace bedlab::cli {

namespace {
const char* kRunHelp =
    "usage: bedlab-cli run SCENE [--set path.to.key=value ...] [--out DIR] [--threads N]\n"
    "                  [--png-every DT] [--png-size WxH] [--movie] [--fps F] [--quiet]\n"
    "Writes into DIR (default out/<scene name>): snapshots.h5 (+ .xmf for ParaView),\n"
    "timeseries.csv, png/*.png (with --png-every or output.png_every_s), checkpoint.h5, summary.json.\n"
    "--set overrides any scene field, e.g. --set gas.inlet.velocity_m_per_s=0.25\n"
    "--movie: afterwards render every snapshot into DIR/movie.mp4 (bedlab-cli movie DIR [--fps F]).\n"
    "Under mpirun -np P the LBM gas lattice is cut into P blocks (--mpi-grid PXxPYxPZ fixes the rank\n"
    "grid; 1x1x1 keeps the whole lattice on every rank); rank 0 writes every output.\n"
    "--dem-decomposition replicated|slab|slab:x|slab:y|slab:z: under mpirun a DEM-only scene (gas.model\n"
    "\"none\") is cut into P slabs, by default along the longest horizontal axis, each rank stepping\n"
    "its own particles; replicated steps every particle on every rank (as scenes with a gas model do).\n";
const char* kResumeHelp =
    "usage: bedlab-cli resume DIR [--threads N] [--mpi-grid PXxPYxPZ] [--dem-decomposition MODE] [--png-every DT]\n"
    "                         [--png-size WxH] [--quiet]\n"
    "Continues the run whose outputs are in DIR from DIR/checkpoint.h5 to the scene's end.\n"
    "With the same thread count (and under mpirun the same P and --dem-decomposition) the result\n"
    "equals an uninterrupted run bitwise.\n";

void set_threads(int threads) {
  if (threads > 0) omp_set_num_threads(threads);
}

// --mpi-grid PXxPYxPZ: ranks per axis of the LBM decomposition (their product = mpirun -np).
void set_mpi_grid(const Args& a) {
  const auto v = a.value("--mpi-grid");
  if (!v) return;
  std::array<int, 3> g{0, 0, 0};
  char x1 = 0, x2 = 0;
  char tail = 0;
  if (std::sscanf(v->c_str(), "%d%c%d%c%d%c", &g[0], &x1, &g[1], &x2, &g[2], &tail) != 5 || x1 != 'x' || x2 != 'x' ||
      g[0] < 1 || g[1] < 1 || g[2] < 1 || g[0] > 4096 || g[1] > 4096 || g[2] > 4096)
    throw InputError("--mpi-grid", "= \"" + *v + "\": expected PXxPYxPZ, three integers in [1, 4096], e.g. 2x1x1");
  if (g[0] * g[1] * g[2] != parallel::size())
    throw InputError("--mpi-grid", "= " + *v + " holds " + std::to_string(g[0] * g[1] * g[2]) + " ranks, the run has " +
                                       std::to_string(parallel::size()) +
                                       (parallel::active() ? "" : " (started without mpirun)") + "; allowed: a product of " +
                                       std::to_string(parallel::size()));
  parallel::set_requested_grid(g);
}

void set_dem_decomposition(const Args& a) {
  if (const auto v = a.value("--dem-decomposition")) dem_mpi::set_requested_mode(dem_mpi::parse_mode(*v));
}
}  // namespace

int cmd_run(const ArgList& argv) {
  Args a(argv, {"--set", "--out", "--threads", "--png-every", "--png-size", "--fps", "--mpi-grid", "--dem-decomposition"},
         {"--help", "--quiet", "--movie"});
  if (a.has("--help")) { std::fputs(kRunHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("run", std::string("expects one SCENE file\n") + kRunHelp);
  Scene scene = load_scene_file(a.positional()[0], a.values("--set"));
  set_threads(static_cast<int>(a.integer("--threads", scene.run.threads, 0, 1024)));
  set_mpi_grid(a);
  set_dem_decomposition(a);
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
  return rc == kExitOk && a.has("--movie") && parallel::is_root() ? cmd_movie(movie) : rc;
}

int cmd_resume(const ArgList& argv) {
  Args a(argv, {"--threads", "--png-every", "--png-size", "--mpi-grid", "--dem-decomposition"}, {"--help", "--quiet"});
  if (a.has("--help")) { std::fputs(kResumeHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1) throw InputError("resume", std::string("expects one run DIR\n") + kResumeHelp);
  DriveOptions o;
  o.out = a.positional()[0];
  Checkpoint ck = read_checkpoint(checkpoint_path(o.out).string());
  Scene scene = parse_scene(ck.scene);
  set_threads(static_cast<int>(a.integer("--threads", scene.run.threads, 0, 1024)));
  set_mpi_grid(a);
  set_dem_decomposition(a);
  o.png_every_s = a.number("--png-every", scene.output.png_every_s, 0, 1e6);
  o.png = parse_png_size(a.value("--png-size"));
  o.quiet = a.has("--quiet");
  o.resumed = true;
  if (auto c = ck.extra_state.find(kRunClockKey); c != ck.extra_state.end() && c->second.size() == 2) {
    o.earlier_wall_s = c->second[0];
    o.earlier_segments = static_cast<int>(c->second[1]);
  }
  Simulation sim(scene, ck.particles);
  sim.restore_checkpoint(ck.particles, ck.time_s, ck.step, ck.extra_state);
  if (!o.quiet && parallel::is_root()) std::fprintf(stderr, "resuming %s at t = %.6g s (step %lld)\n", o.out.c_str(), ck.time_s,
                             static_cast<long long>(ck.step));
  return drive(sim, o);
}

}  // namespace bedlab::cli
