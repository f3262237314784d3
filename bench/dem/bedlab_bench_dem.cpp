// bedlab-bench-dem [--threads N[,M...]] [--steps S] [--lammps JSON] [--phases LIST]
// [--settled-cache FILE] [--scalar] [--no-balance]: prints one JSON line per thread count (JSON: the peer's figures of the
// same run; phases and cache: DemBenchOptions, see dem_benchmark.h).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "dem/contact_effect.h"
#include "dem_benchmark.h"

int main(int argc, char** argv) {
  std::vector<int> threads{1, 2};
  long steps = 20000;
  std::string lammps;
  bedlab::bench::DemBenchOptions opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::puts("usage: bedlab-bench-dem [--threads 1,2] [--steps 20000] [--lammps '{\"procs\":1,\"settling\":X,\"settled\":Y}']\n"
                "       [--phases settling,settled,fluidised] [--settled-cache FILE] [--scalar] [--no-balance]");
      return 0;
    }
    if (a == "--scalar") {  // the scalar pair kernel instead of the AVX-512 one (comparison)
      bedlab::dem::ContactEffect::set_simd(false);
      continue;
    }
    if (a == "--no-balance") {  // the threads' row chunks fixed at each list build (comparison)
      bedlab::dem::ContactEffect::set_balance(false);
      continue;
    }
    if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); return 2; }
    if (a == "--steps") steps = std::atol(argv[++i]);
    else if (a == "--lammps") lammps = argv[++i];
    else if (a == "--settled-cache") opt.settled_cache = argv[++i];
    else if (a == "--phases") {
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) opt.phases.push_back(t);
    }
    else if (a == "--threads") {
      threads.clear();
      std::stringstream ss(argv[++i]);
      for (std::string t; std::getline(ss, t, ',');) threads.push_back(std::atoi(t.c_str()));
    } else { std::fprintf(stderr, "unknown option %s\n", a.c_str()); return 2; }
  }
  if (steps < 1) { std::fprintf(stderr, "--steps must be >= 1\n"); return 2; }
  for (int t : threads) {
    if (t < 1) { std::fprintf(stderr, "--threads must be >= 1\n"); return 2; }
    std::string line;
    try {
      line = bedlab::bench::run_dem_benchmark(t, steps, lammps, opt);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bedlab-bench-dem: %s (--lammps must be a JSON object)\n", e.what());
      return 2;
    }
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  return 0;
}
