// gas.lbm parsing (field list and ranges in lbm_params.h).
#include "lbm/lbm_params.h"

#include <algorithm>
#include <string>

namespace bedlab::lbm {

LbmParams parse_lbm_params(const Json& lbm, double inlet_max_m_per_s) {
  Fields f(lbm, "gas.lbm");
  LbmParams p;
  f.doc("lattice cells per nominal diameter N (dx = d / N)");
  p.cells_per_diameter = f.number("cells_per_diameter", 2, 64, 6.0);
  f.doc("bgk: single relaxation time; trt: two relaxation times");
  p.collision = f.choice("collision", {"bgk", "trt"}, "bgk") == "trt" ? Collision::TRT : Collision::BGK;
  f.doc("TRT magic parameter Lambda");
  p.trt_magic = f.number("trt_magic", 0.01, 1, 3.0 / 16);
  f.doc("floating-point type of the populations");
  p.single_precision = f.choice("precision", {"double", "float"}, "double") == "float";
  f.doc("node solid fraction: sampling (sub-samples) or closed_form (analytic sphere-cell overlap)");
  const bool sampled_by_default = p.fraction.method == FractionMethod::Sampling;
  p.fraction.method = f.choice("solid_fraction", {"closed_form", "sampling"},
                               sampled_by_default ? "sampling" : "closed_form") == "sampling"
                          ? FractionMethod::Sampling
                          : FractionMethod::ClosedForm;
  f.doc("sampling: sub-samples per axis and node");
  p.fraction.samples_per_axis = int(f.integer("sampling_depth", 2, 16, p.fraction.samples_per_axis));
  f.doc("the solid fractions are re-mapped once some particle centre has moved this far since the last map, lattice "
        "cells (0: after any move, exact)");
  p.fraction.remap_distance = f.number("remap_distance_cells", 0, 0.5, p.fraction.remap_distance);
  f.doc("solid collision term of the partially saturated method (seed_printed is refused: unstable)");
  const std::string term =
      f.choice("solid_term", {"noble_torczynski", "seed_printed", "owen_sc2", "owen_sc3"}, "noble_torczynski");
  // The seed's printed Omega_s (f_i^eq(rho, u) where Noble & Torczynski have f_-i^eq) maps the
  // momentum j of a fully covered node (B = 1) to -2j every step (LbmPsmWall.
  // FullyCoveredNodesMomentumMapIsExact), so any particle with an interior node blows up: refused
  // here; the PSM kernel does not implement it.
  if (term == "seed_printed")
    throw InputError("gas.lbm.solid_term",
                     "\"seed_printed\" (the seed's printed solid term) is unstable: it doubles and flips the momentum "
                     "of every fully covered node each step; use \"noble_torczynski\" (default, the original), "
                     "\"owen_sc2\" or \"owen_sc3\"");
  p.psm.term = term == "owen_sc2"   ? SolidTerm::OwenSC2
               : term == "owen_sc3"   ? SolidTerm::OwenSC3
                                      : SolidTerm::NobleTorczynski;
  f.doc("weighting B of the solid term: noble_torczynski, or solid_fraction (B = eps)");
  p.psm.weighting = f.choice("weighting", {"noble_torczynski", "solid_fraction"}, "noble_torczynski") ==
                            "solid_fraction"
                        ? Weighting::SolidFraction
                        : Weighting::NobleTorczynski;
  f.doc("gas condition on faces of kind wall");
  p.free_slip_walls = f.choice("wall", {"no_slip", "free_slip"}, "no_slip") == "free_slip";
  f.doc("DEM steps per LBM step (0: automatic)");
  p.coupling_interval = int(f.integer("coupling_interval", 0, 1000, 0));
  f.doc("largest lattice velocity; with expected_max_velocity_m_per_s it sets the LBM time step (Mach limit)");
  p.max_lattice_velocity = f.number("max_lattice_velocity", 0, 0.3, 0.1, true, false);
  f.doc("largest gas velocity the lattice step is set for, m/s; also the cap of a live inlet velocity",
        "3 x the largest inlet velocity of the schedule, at least 0.05");
  p.expected_max_velocity_m_per_s =
      f.number("expected_max_velocity_m_per_s", 0, kMaxExpectedVelocity_m_per_s, std::max(0.05, 3 * inlet_max_m_per_s), true, false);
  f.doc("the 3-D gas field in snapshots is downsampled to at most this many cells");
  p.field_max_cells = f.integer("field_max_cells", 1000, 100000000, 2000000);
  f.doc("uniform driving pressure gradient (force per gas volume), Pa/m, e.g. for a periodic array");
  p.body_force_Pa_per_m = f.vec3("body_force_Pa_per_m", -1e6, 1e6, Vec3{0, 0, 0});
  if (f.has("pressure_split")) {
    f.doc("feedback: the mean lattice density is moved into a reference pressure (pressure_split.h); none: off",
          "none (feedback needs a column: gas inlet and outlet in y)");
    p.pressure_split = f.choice("pressure_split", {"none", "feedback"}, "none") == "feedback";
  }
  f.doc("height where the gas lattice ends (its Zou-He outlet), m (0: the box top)");
  p.outlet_height_m = f.number("outlet_height_m", 0, 100, 0.0);
  f.doc("gas cells below the particle floor: the Zou-He inlet lies this far under the distributor, so that no "
        "particle resting on the floor covers an inlet node (columns only)",
        std::to_string(kInletGapCells) + " for a column (gas inlet at y_min)");
  if (f.has("inlet_gap_cells")) p.inlet_gap_cells = int(f.integer("inlet_gap_cells", 0, 16, kInletGapCells));
  f.finish();
  return p;
}

}  // namespace bedlab::lbm
