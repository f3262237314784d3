// bedlab-cli: headless front end. Subcommands: run, scene check|explain, bench dem, render, movie.
// Exit status: 0 success, 2 bad input (message on stderr names the field), 3 numerical failure.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.h"
#include "common/errors.h"
#include "parallel/comm.h"

namespace {
const char* kUsage =
    "usage: bedlab-cli <command> [options]\n"
    "commands:\n"
    "  run SCENE [--set path.to.key=value ...] [--out DIR] [--threads N] [--png-every DT]\n"
    "            run a scene headless; writes HDF5 snapshots, timeseries.csv, PNGs, summary.json\n"
    "            (mpirun -np P bedlab-cli run ... decomposes the LBM gas over P ranks)\n"
    "  resume DIR             continue a run from DIR/checkpoint.h5\n"
    "  scene check SCENE      validate a scene file\n"
    "  scene explain SCENE    list the effects built for the scene, why, and their cost per step\n"
    "  scene doc              print the scene file reference (docs/scene.md)\n"
    "  bench dem [--threads N] [--steps N]   DEM particle-steps/s on the Table 1 bed\n"
    "  render FILE.h5 [--time T] [--out PNG] render a saved snapshot headless\n"
    "  render --compare RUN_A RUN_B [--time T] two runs side by side, one clock\n"
    "  movie RUN_DIR [--fps F] [--out FILE.mp4] render every snapshot and encode an MP4 (ffmpeg)\n"
    "  study accuracy [--quick] [--out DIR]  error vs wall time of every accuracy knob\n"
    "Each command takes --help; --version prints the version.\n";
}

namespace {
int dispatch(int argc, char** argv);
// Ends MPI however main returns (a no-op without mpirun).
struct MpiSession {
  MpiSession(int* argc, char*** argv) { bedlab::parallel::init(argc, argv); }
  ~MpiSession() { bedlab::parallel::finalize(); }
};
}  // namespace

int main(int argc, char** argv) {
  MpiSession mpi(&argc, &argv);
  return dispatch(argc, argv);
}

namespace {
// Under mpirun every rank meets the same errors (the scene, the particles and the reductions are
// the same on all), so rank 0 alone reports them.
void report(const char* fmt, const std::string& cmd, const char* what) {
  if (bedlab::parallel::is_root()) std::fprintf(stderr, fmt, cmd.c_str(), what);
}

int dispatch(int argc, char** argv) {
  using namespace bedlab;
  if (argc >= 2 && (!std::strcmp(argv[1], "--version") || !std::strcmp(argv[1], "-v"))) {
    std::printf("bedlab-cli %s\n", BEDLAB_VERSION);
    return kExitOk;
  }
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? kExitBadInput : kExitOk;
  }
  std::string cmd = argv[1];
  cli::ArgList rest(argv + 2, argv + argc);
  try {
    if (cmd == "run") return cli::cmd_run(rest);
    if (cmd == "resume") return cli::cmd_resume(rest);
    if (cmd == "scene") return cli::cmd_scene(rest);
    if (cmd == "bench") return cli::cmd_bench(rest);
    if (cmd == "render") return cli::cmd_render(rest);
    if (cmd == "movie") return cli::cmd_movie(rest);
    if (cmd == "export") return cli::cmd_export(rest);
    if (cmd == "study") return cli::cmd_study(rest);
    std::fprintf(stderr, "bedlab-cli: unknown command \"%s\"\n%s", cmd.c_str(), kUsage);
    return kExitBadInput;
  } catch (const InputError& e) {
    report("bedlab-cli %s: error: %s\n", cmd, e.what());
    return kExitBadInput;
  } catch (const NumericalError& e) {
    report("bedlab-cli %s: numerical failure: %s\n", cmd, e.what());
    return kExitNumerical;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bedlab-cli %s: error: %s\n", cmd.c_str(), e.what());
    return 1;
  }
}
}  // namespace
