// bedlab-cli bench lbm: MLUPS of the LBM kernel on the Table 1 box (code in bench/lbm/).
#include <cstdio>
#include <string>

#include "args.h"
#include "commands.h"
#include "common/errors.h"
#ifdef BEDLAB_HAVE_LBM_BENCH
#include "lbm_benchmark.h"
#endif

namespace bedlab::cli {

namespace {
const char* kLbmHelp =
    "usage: bedlab-cli bench lbm [--cells-per-diameter N] [--precision float|double] [--threads N]\n"
    "                            [--coupled] [--steps S] [--collision bgk|trt] [--plain-stores] [--cube L]\n"
    "Times the D3Q19 stream-collide on the Table 1 box (32 d x 64 d x 6 d, N cells per diameter,\n"
    "default 6), fluid only or --coupled (Table 1 static bed, 6144 spheres, re-mapped every step, plus\n"
    "the partially-saturated pass). --cube L: a periodic L^3 box instead. Prints one JSON line with\n"
    "mlups, seconds_per_step (map/psm parts), mlups_per_cpu_thread and the 1-min load average.\n";
}

int cmd_bench_lbm(const ArgList& argv) {
  Args a(argv, {"--cells-per-diameter", "--precision", "--threads", "--steps", "--collision", "--cube"},
         {"--coupled", "--plain-stores", "--help"});
  if (a.has("--help")) { std::fputs(kLbmHelp, stdout); return kExitOk; }
  if (a.positional().size() != 1 || a.positional()[0] != "lbm")
    throw InputError("bench", std::string("expects \"lbm\"\n") + kLbmHelp);
  const std::string prec = a.value("--precision").value_or("double");
  if (prec != "double" && prec != "float")
    throw InputError("--precision", "\"" + prec + "\" is not allowed; use \"float\" or \"double\"");
  const std::string col = a.value("--collision").value_or("bgk");
  if (col != "bgk" && col != "trt")
    throw InputError("--collision", "\"" + col + "\" is not allowed; use \"bgk\" or \"trt\"");
  const double n = a.number("--cells-per-diameter", 6, 2, 16);
  const long long threads = a.integer("--threads", 0, 0, 1024);
  const long long steps = a.integer("--steps", 20, 1, 100000);
  const long long cube = a.integer("--cube", 0, 0, 512);
#ifdef BEDLAB_HAVE_LBM_BENCH
  bench::LbmBenchOptions o;
  o.cells_per_diameter = n;
  o.single_precision = prec == "float";
  o.threads = int(threads);
  o.steps = int(steps);
  o.coupled = a.has("--coupled");
  o.collision = col == "trt" ? lbm::Collision::TRT : lbm::Collision::BGK;
  o.plain_stores = a.has("--plain-stores");
  o.cube = int(cube);
  std::printf("%s\n", bench::run_lbm_benchmark(o).c_str());
  std::fflush(stdout);
  return kExitOk;
#else
  (void)n; (void)threads; (void)steps; (void)cube;
  throw InputError("bench", "this build has no LBM benchmark (configure with -DBEDLAB_BENCH=ON)");
#endif
}

}  // namespace bedlab::cli
