// The seed's Figure 1 as chart series: the swept pressure drop dP(U), rising and falling
// branches as markers, and the Ergun equation dP = H * Ergun(U, eps) (common/correlations.h) as one
// curve per bed state (initial, re-packed). Used by `bedlab-cli run --png-every` and by the
// bedlab-cfd-figure1 tool for runs made without PNGs.
#pragma once
#include <string>
#include <vector>

#include "views/chart_scene.h"

namespace bedlab::views {

struct SweepPoint {
  double inlet_velocity_m_per_s = 0, pressure_drop_Pa = 0;
  bool rising = true;
};
struct ErgunBed {
  std::string label;  // "initial", "re-packed"
  double void_fraction = 0, height_m = 0;
};
struct GasAndParticle {
  double diameter_m = 0, viscosity_Pa_s = 0, density_kg_per_m3 = 0;
};

// Curves stop where they pass 2.5 x the bed weight per area (when weight_per_area_Pa > 0), so
// the axes stay on the measured range.
std::vector<Series> figure1_series(const std::vector<SweepPoint>& sweep, const std::vector<ErgunBed>& beds,
                                   const GasAndParticle& props, double weight_per_area_Pa);

}  // namespace bedlab::views
