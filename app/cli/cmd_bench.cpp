// bedlab-cli bench dem|lbm|cfd: DEM particle-steps per second on the Table 1 bed (code in bench/dem/);
// the lbm and cfd benchmarks are in cmd_bench_lbm.cpp / cmd_bench_cfd.cpp.
#include <cstdio>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#ifdef BEDLAB_HAVE_DEM_BENCH
#include "dem_benchmark.h"
#endif

namespace bedlab::cli {

namespace {
const char* kHelp =
    "usage: bedlab-cli bench dem [--threads N] [--steps N]   (or: bedlab-cli bench lbm|cfd --help)\n"
    "Times the Table 1 bed (6144 particles, the peers' lattice and contact settings):\n"
    "phase 'settling' = the first N steps (default 20000) from the loose lattice, phase 'settled' =\n"
    "N steps after 0.2 s of untimed settling, phase 'fluidised' = N steps of the bed under a prescribed\n"
    "upward gas flow (U = 0.3 m/s, slab void fraction, the scene's drag law) after 0.05 s untimed.\n"
    "Without --threads: 1 and 2 threads. Contact counts per phase are reported.\n"
    "Prints one JSON line per thread count: {\"threads\":T,\"settling\":{\"particle_steps_per_s\":..},\"settled\":{..},\"fluidised\":{..}}\n";
}

int cmd_bench_lbm(const ArgList& argv);  // cmd_bench_lbm.cpp
int cmd_bench_cfd(const ArgList& argv);  // cmd_bench_cfd.cpp

int cmd_bench(const ArgList& argv) {
  if (!argv.empty() && argv[0] == "lbm") return cmd_bench_lbm(argv);
  if (!argv.empty() && argv[0] == "cfd") return cmd_bench_cfd(argv);
  Args a(argv, {"--threads", "--steps"}, {"--help"});
  if (a.has("--help")) { std::fputs(kHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1 || a.positional()[0] != "dem")
    throw InputError("bench", std::string("expects \"dem\", \"lbm\" or \"cfd\"\n") + kHelp);
  long steps = static_cast<long>(a.integer("--steps", 20000, 1, 100000000));
#ifdef BEDLAB_HAVE_DEM_BENCH
  std::vector<int> threads;
  if (a.has("--threads")) threads.push_back(static_cast<int>(a.integer("--threads", 1, 1, 1024)));
  else threads = {1, 2};
  for (int t : threads) {
    std::printf("%s\n", bench::run_dem_benchmark(t, steps).c_str());
    std::fflush(stdout);
  }
  return kExitOk;
#else
  (void)steps;
  throw InputError("bench", "this build has no DEM benchmark (configure with -DBEDLAB_BENCH=ON)");
#endif
}

}  // namespace bedlab::cli
