// LBM kernel benchmark (wired into `bedlab-cli bench lbm` and the standalone `bench_lbm`):
// MLUPS of the Table 1 box, fluid only or with the partially-saturated coupling on the Table 1
// bed (static, or moving as in a run). Returns one JSON line (see lbm_benchmark.cpp for the fields).
#pragma once
#include <string>

#include "lbm/collide.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

namespace bedlab::bench {

struct LbmBenchOptions {
  double cells_per_diameter = 6;
  bool single_precision = false;
  int threads = 0;  // 0 = OpenMP default
  int steps = 20;
  bool coupled = false;
  lbm::Collision collision = lbm::Collision::BGK;
  bool plain_stores = false;
  int cube = 0;  // > 0: periodic cube^3 box instead of the Table 1 box
  // cube only: also time the in-place AA pattern (aa_lattice.h) interleaved with the two-lattice steps
  bool aa = false;
  bool aa_float16 = false;  // aa, float: the AA lattice stores IEEE half (aa_lattice.h)
  int move_every = 0;  // > 0 (coupled): every K-th particle moves each step, incremental remap; < 0 same motion, full map
  // Coupled, moving as in a run: every particle has a random velocity (speed_m_per_s per component,
  // rms) and angular velocity, its centre advances each LBM step, and the map is re-made each step
  // the way GasSolver does (SolidMapper::map_if_moved, map.remap_distance cells).
  bool moving = false;
  double speed_m_per_s = 0.03;  // the fluidised half Table 1 bed (README)
  bool full_map = false;       // moving: a fresh SolidMapper::map every step (reference for the hash)
  bool coupled_only = false;   // coupled: no fluid-only steps in between (the step sequence of older builds)
  bool triad = true;           // measure the in-process triad (bandwidth fraction)
  lbm::SolidMapOptions map;    // fraction method
  lbm::PsmOptions psm;         // solid term / weighting
  double trt_magic = 3.0 / 16;
};

std::string run_lbm_benchmark(const LbmBenchOptions& opt);

}  // namespace bedlab::bench
