// bench_lbm: the same benchmark as `bedlab-cli bench lbm` (lbm_benchmark.h; the flags are those of
// `bedlab-cli bench lbm --help`, with the same defaults), as a small executable, plus
// --move-every K (with --coupled): each step every K-th particle moves by 1e-3 cell and the map is
// the incremental SolidMapper::remap (default 0: the full map of the static bed every step; -K: the
// same motion with the full map, for a cross-check of force_y_sum). Prints one JSON line.
#include <cstdio>
#include <cstring>
#include <string>

#include "lbm_benchmark.h"

int main(int argc, char** argv) {
  using namespace bedlab;
  bench::LbmBenchOptions o;
  bool moving = false;
  for (int a = 1; a < argc; ++a) moving = moving || std::strcmp(argv[a], "--moving") == 0;
  // --moving defaults: the paper scene's options (as bedlab-cli)
  o.cells_per_diameter = moving ? 8 : 6;
  o.single_precision = moving;
  o.collision = moving ? lbm::Collision::TRT : lbm::Collision::BGK;
  o.trt_magic = moving ? 0.01 : 3.0 / 16;
  o.map.method = moving ? lbm::FractionMethod::Sampling : lbm::FractionMethod::ClosedForm;
  o.psm.term = moving ? lbm::SolidTerm::OwenSC3 : lbm::SolidTerm::NobleTorczynski;
  for (int a = 1; a < argc; ++a) {
    auto arg = [&](const char* k) { return std::strcmp(argv[a], k) == 0 && a + 1 < argc; };
    auto sw = [&](const char* k) { return std::strcmp(argv[a], k) == 0; };
    if (arg("--cells-per-diameter")) o.cells_per_diameter = std::stod(argv[++a]);
    else if (arg("--precision")) o.single_precision = std::string(argv[++a]) == "float";
    else if (arg("--threads")) o.threads = std::stoi(argv[++a]);
    else if (arg("--steps")) o.steps = std::stoi(argv[++a]);
    else if (arg("--collision")) o.collision = std::string(argv[++a]) == "trt" ? lbm::Collision::TRT : lbm::Collision::BGK;
    else if (arg("--trt-magic")) o.trt_magic = std::stod(argv[++a]);
    else if (arg("--cube")) o.cube = std::stoi(argv[++a]);
    else if (arg("--move-every")) o.move_every = std::stoi(argv[++a]);
    else if (arg("--speed")) o.speed_m_per_s = std::stod(argv[++a]);
    else if (arg("--sampling-depth")) o.map.samples_per_axis = std::stoi(argv[++a]);
    else if (arg("--fraction")) {
      const std::string f = argv[++a];
      o.map.method = f == "sampling" ? lbm::FractionMethod::Sampling : lbm::FractionMethod::ClosedForm;
    } else if (arg("--solid-term")) {
      const std::string t = argv[++a];
      o.psm.term = t == "owen_sc3" ? lbm::SolidTerm::OwenSC3
                   : t == "owen_sc2" ? lbm::SolidTerm::OwenSC2 : lbm::SolidTerm::NobleTorczynski;
    } else if (sw("--coupled")) o.coupled = true;
    else if (sw("--moving")) o.moving = true;
    else if (sw("--full-map")) o.full_map = true;
    else if (sw("--coupled-only")) o.coupled_only = true;
    else if (sw("--no-triad")) o.triad = false;
    else if (sw("--plain-stores")) o.plain_stores = true;
    else if (sw("--aa")) o.aa = true;
    else {
      std::fprintf(stderr, "unknown argument %s\n", argv[a]);
      return 2;
    }
  }
  std::printf("%s\n", bench::run_lbm_benchmark(o).c_str());
  return 0;
}
