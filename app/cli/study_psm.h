// PSM convergence on simple-cubic arrays: one fixed sphere in a periodic cube of L lattice cells,
// driven by a uniform body force in the Stokes regime, K = F / (6 pi mu a U) against Zick & Homsy
// (1982). Lattice units throughout (the study is about the lattice, not about SI scaling): the
// sphere diameter is d = L (6 phi / pi)^(1/3) cells, so the array sits exactly at phi and N = d is
// not an integer; tau is set directly. Used by `bedlab-cli study accuracy` / `study convergence`
// and by tests/lbm/test_psm_convergence.cpp.
#pragma once
#include <string>
#include <vector>

#include "common/vec3.h"
#include "lbm/collide.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"

namespace bedlab::cli::study {

struct PsmSet {  // the gas.lbm options that decide the PSM drag
  lbm::Collision collision = lbm::Collision::BGK;
  double trt_magic = 3.0 / 16;
  lbm::SolidTerm term = lbm::SolidTerm::NobleTorczynski;
  lbm::FractionMethod fraction = lbm::FractionMethod::ClosedForm;
  int sampling_depth = 4;
  std::string label() const;  // e.g. "TRT 0.01, SC3, sampling 4"
};

struct ArrayCase {
  double phi = 0.125;   // solid fraction
  double N = 8;         // wanted cells per diameter (the box is the nearest whole number of cells)
  double tau = 0.52;
  PsmSet set;
  Vec3 offset;          // sphere centre minus the nearest node centre (lattice units, each in [0, 1/2])
  double tol = 1e-4;    // steady when the predicted remaining change of K is below tol K
  double max_time_constants = 40;  // give up (not steady) after this many T = L^3 / (6 pi nu a K_ZH)
  bool trace = false;              // print K and the momentum balance of every block to stderr
};

struct ArrayResult {
  double N = 0;          // sphere diameter in cells
  int L = 0;             // box edge in cells
  double K = 0;          // steady K (geometric-tail extrapolated)
  double K_ref = 0;      // Zick & Homsy
  double balance = 0;    // |F + g sum B - g L^3| / (g L^3) at the end (0 at steady state)
  long long steps = 0;
  double wall_s = 0;
  double cpu_s = 0;      // CPU time of the process over the run (all threads)
  bool steady = false;   // stopping rule met within max_time_constants
  bool blew_up = false;  // K not finite or the momentum balance off by more than 10x
  double ratio() const { return K / K_ref; }
};

// The option set the convergence study picks (docs/accuracy/psm-convergence.md): the smallest error
// per cost among the sets that converge: BGK, Noble-Torczynski, sampled fractions at depth 4.
PsmSet study_pick();

// The PSM options of an empty gas.lbm section (the shipped defaults, core/lbm/lbm_params.cpp).
PsmSet default_psm_set();

ArrayResult run_array(const ArrayCase& c);

}  // namespace bedlab::cli::study
