// Bubble metric from the particles alone (gas-model independent, so CFD-DEM and LBM-DEM runs
// are measured the same way).
//
// Definition. The box is cut into columns of cell x cell (x, y) that span the whole transverse
// thickness L_z, cell = d/2 (d the nominal diameter). Each particle's volume is split over the
// columns it overlaps (sphere chord lengths on an 8 x 8 sub-grid, normalised to the exact
// sphere volume). A *window* is a block of 2 x 2 columns: a horizontal layer one diameter high,
// one diameter wide, through the full thickness; its void fraction is
//   eps_w = 1 - V_solid / (d * d * L_z).
// A window is a *void* if eps_w > void_threshold (0.8) and it lies under the bed: some window
// above it in the same x range is dense, eps_w < roof_threshold (0.6). (The freeboard is void
// but has no roof.) A horizontal void of at least one diameter that spans the full thickness
// therefore makes at least one void window; a void confined to the front or rear half of the
// thickness does not (a half-void thickness averages to ~0.7 in a packed bed).
//   bubble_present        1 if any void window exists in the frame, else 0; its time average
//                         over the summary window is the fraction of time with a bubble.
//   bubble_area_fraction  area (x, y) covered by void windows / (L_x * bed height).
#pragma once
#include "common/vec3.h"
#include "model/particles.h"

namespace bedlab {

struct BubbleMetricSettings {
  double void_threshold = 0.8;
  double roof_threshold = 0.6;
};

struct BubbleMetric {
  bool present = false;
  double area_fraction = 0;
  int void_windows = 0;
};

// d: the nominal particle diameter (sets the window size); bed_height_m: for the area fraction.
BubbleMetric bubble_metric(const Particles& p, const Vec3& box, double d, double bed_height_m,
                           const BubbleMetricSettings& s = {});

}  // namespace bedlab
