// bedlab-bench-dem [--threads N[,M...]] [--steps S] [--lammps JSON]: prints one JSON line per
// thread count (JSON: the peer's figures of the same run, see dem_benchmark.h).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "dem_benchmark.h"

int main(int argc, char** argv) {
  std::vector<int> threads{1, 2};
  long steps = 20000;
  std::string lammps;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::puts("usage: bedlab-bench-dem [--threads 1,2] [--steps 20000] [--lammps '{\"procs\":1,\"settling\":X,\"settled\":Y}']");
      return 0;
    }
    if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); return 2; }
    if (a == "--steps") steps = std::atol(argv[++i]);
    else if (a == "--lammps") lammps = argv[++i];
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
      line = bedlab::bench::run_dem_benchmark(t, steps, lammps);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bedlab-bench-dem: %s (--lammps must be a JSON object)\n", e.what());
      return 2;
    }
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  }
  return 0;
}
