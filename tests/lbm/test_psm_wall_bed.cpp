// The frozen FCC bed of test_packed_bed.cpp (eps = 0.427, N = 6.49 or as set, U = 0.05 m/s) with the solid term
// and the solid-fraction method from the environment (PSM_BED_TERM = noble_torczynski | owen_sc2 |
// owen_sc3, PSM_BED_FRACTION = closed_form | sampling), to compare F/A : Ergun across the existing
// options (docs/models/psm-wall-position.md). Disabled: minutes per run.
// PSM_BED_SHIFT = "sx,sy,sz" moves every sphere by that many lattice cells (the packing stays FCC, only
// its alignment with the lattice changes); PSM_BED_JITTER = J moves each sphere by an independent
// uniform offset in [-J, J] cells per axis (fixed seed): does a random sub-cell placement, as in a
// DEM-settled bed, change the bed drag? PSM_BED_COLLISION = trt uses TRT (Lambda 3/16) instead of BGK;
// PSM_BED_MAGIC = gas.lbm.trt_magic (TRT's Lambda, default 3/16); PSM_BED_ULAT = gas.lbm.max_lattice_velocity (default 0.1; smaller = smaller dt, tau and density swing);
// PSM_BED_MIN_STEPS (1000) and PSM_BED_MAX_STEPS (20000) bound the run to steady.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/correlations.h"
#include "model/frame.h"
#include "lbm/lbm_effect.h"
#include "scene/scene.h"
#include "fcc_bed.h"

using namespace bedlab;

TEST(LbmPsmWall, DISABLED_FrozenFccBedOptions) {
  constexpr double kD = 0.9e-3, kRho = 1.14, kMu = 1.8e-5;
  const char* te = std::getenv("PSM_BED_TERM");
  const char* fe = std::getenv("PSM_BED_FRACTION");
  const char* ne = std::getenv("PSM_BED_NODES_PER_CELL");  // lattice nodes per FCC cell a (10: N = 6.49)
  const std::string term = te ? te : "noble_torczynski", frac = fe ? fe : "closed_form";
  const double nodes_per_cell = ne ? std::atof(ne) : 10.0;
  const char* se = std::getenv("PSM_BED_MAX_STEPS");
  const long long max_steps = se ? std::atoll(se) : 20000;
  const double eps = 0.427, U = 0.05;
  const int cy = 6;
  Json lbm{{"solid_term", term}, {"solid_fraction", frac}, {"sampling_depth", 8}};
  if (const char* ce = std::getenv("PSM_BED_COLLISION")) lbm["collision"] = std::string(ce);  // bgk (default) | trt
  if (const char* le = std::getenv("PSM_BED_MAGIC")) lbm["trt_magic"] = std::atof(le);  // default 3/16
  if (const char* ue = std::getenv("PSM_BED_ULAT")) lbm["max_lattice_velocity"] = std::atof(ue);  // default 0.1
  test::FccBed bed = test::frozen_fcc_bed(eps, nodes_per_cell, lbm);
  const Scene& sc = bed.scene;
  Particles& P = bed.particles;
  const double a = bed.a_m, N = bed.cells_per_diameter;
  const double dx = kD / N;
  if (const char* sh = std::getenv("PSM_BED_SHIFT")) {
    double sx = 0, sy = 0, sz = 0;
    std::sscanf(sh, "%lf,%lf,%lf", &sx, &sy, &sz);
    for (auto& p : P.pos) p = {p.x + sx * dx, p.y + sy * dx, p.z + sz * dx};
  }
  if (const char* je = std::getenv("PSM_BED_JITTER")) {
    const double J = std::atof(je);
    std::uint64_t st = 12345;  // xorshift64: same offsets every run
    auto uni = [&st]() {
      st ^= st << 13, st ^= st >> 7, st ^= st << 17;
      return double(st >> 11) / double(1ull << 53) * 2 - 1;
    };
    for (auto& p : P.pos) p = {p.x + J * dx * uni(), p.y + J * dx * uni(), p.z + J * dx * uni()};
  }
  World w{sc, P};
  auto eff = test::set_up_gas(w, U);
  long long s = 0;
  const char* me = std::getenv("PSM_BED_MIN_STEPS");  // no convergence test before this many steps (1000)
  const double dp = test::run_to_steady_pressure_drop(*eff, w, P, max_steps, &s, me ? std::atoll(me) : 1000);
  const double phi = 1 - eps, H = cy * a;
  const double ergun = ergun_pressure_gradient_Pa_per_m(U, eps, kD, kMu, kRho) * H;
  std::printf("| %.2f | %s | %s | %.4f | %.3f | %.3f | %.3f | %lld |\n", N, term.c_str(), frac.c_str(), w.diagnostics.at("lbm_tau"), dp,
              ergun, dp / ergun, s + 1);
}
