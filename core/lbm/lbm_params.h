// The scene's "gas.lbm" section, validated with Fields (path "gas.lbm"); unknown keys refused.
//   cells_per_diameter     [2, 64], default 6        lattice spacing dx = d / N
//   collision              "bgk" (default) | "trt"
//   trt_magic              [0.01, 1], default 3/16   TRT Lambda
//   precision              "double" (default) | "float"
//   solid_fraction         "sampling" (default) | "closed_form"
//   sampling_depth         [2, 16], default 4        sub-samples per axis (sampling only)
//                          The defaults (BGK + noble_torczynski + sampling at depth 4) are the set the PSM
//                          convergence study on simple-cubic arrays picks (docs/accuracy/psm-convergence.md): it
//                          converges with the smallest error per cost (phi 0.45, tau 0.52: -14 % at N ~ 6 where
//                          the closed form is -43 %); owen_sc3 does not converge.
//   remap_distance_cells   [0, 0.5], default 0       the solid fractions are re-mapped once some particle
//                          centre has moved this far since the last map (lattice cells); 0 = after any
//                          move (exact)
//   solid_term             "noble_torczynski" (default) | "owen_sc2" | "owen_sc3" ("seed_printed" is refused: unstable)
//   weighting              "noble_torczynski" (default) | "solid_fraction"  (B = eps)
//   wall                   "no_slip" (default) | "free_slip"  (gas condition on faces of kind "wall")
//   coupling_interval      [0, 1000], default 0 = auto   DEM steps per LBM step
//   max_lattice_velocity   (0, 0.3], default 0.1
//   expected_max_velocity_m_per_s  (0, 100], default 3 x the largest inlet velocity (>= 0.05)
//   field_max_cells        [1000, 1e8], default 2e6  GasField3D is downsampled below this
//   body_force_Pa_per_m    [x, y, z], each in [-1e6, 1e6], default 0: a uniform driving pressure
//                          gradient (force per gas volume) on every node, e.g. the periodic drag array
//   pressure_split         "none" (default) | "feedback" (pressure_split.h); "feedback" without a
//                          column (y inlet and outlet) is refused
//   outlet_height_m        [0, 100], default 0 = the box top: the gas lattice ends (Zou-He outlet) at
//                          this height; a particle reaching it stops the run (exit 3) naming this field
//   inlet_gap_cells        [0, 16], default 2 for a column: gas layers below the particle floor y = 0, the
//                          Zou-He inlet at their bottom. A velocity inlet forces its flux through the nodes a
//                          particle resting on the floor covers; at tau near 1/2 that spins the particle up and
//                          the lattice blows up there (docs/models/lbm-dem.md). Refused without a column.
#pragma once
#include <optional>
#include <string>

#include "lbm/collide.h"
#include "lbm/psm.h"
#include "lbm/solid_map.h"
#include "scene/fields.h"

namespace bedlab::lbm {

// Upper bound of gas.lbm.expected_max_velocity_m_per_s (m/s).
constexpr double kMaxExpectedVelocity_m_per_s = 100;
// Default gas.lbm.inlet_gap_cells of a column.
constexpr int kInletGapCells = 2;

struct LbmParams {
  double cells_per_diameter = 6;
  Collision collision = Collision::BGK;
  double trt_magic = 3.0 / 16;
  bool single_precision = false;
  // The parser's defaults for solid_fraction / sampling_depth / remap_distance_cells (one home).
  SolidMapOptions fraction{FractionMethod::Sampling, 4, 0};
  PsmOptions psm;
  bool free_slip_walls = false;
  int coupling_interval = 0;
  double max_lattice_velocity = 0.1;
  double expected_max_velocity_m_per_s = 0;
  long long field_max_cells = 2000000;
  Vec3 body_force_Pa_per_m;
  std::optional<bool> pressure_split;  // unset: by geometry (see above)
  double outlet_height_m = 0;          // 0 = box top
  std::optional<int> inlet_gap_cells;  // unset: kInletGapCells for a column
};

// `inlet_max_m_per_s` sets the default expected_max_velocity_m_per_s.
LbmParams parse_lbm_params(const Json& lbm, double inlet_max_m_per_s);

}  // namespace bedlab::lbm
