// The small LBM-DEM column several tests run: 24 spheres of 0.9 mm in a 4 x 8 x 3 d box of walls,
// the gas inlet at 0.3 m/s, 4 cells per diameter, TRT. `friction` is the material's; `split` sets
// gas.lbm.pressure_split ("feedback" or "none"); the caller adds run/output fields as it needs.
#pragma once
#include "scene/scene.h"

namespace bedlab::test {

inline Json small_lbm_bed_json(double friction, bool split) {
  return {
      {"version", 1},
      {"name", "small-lbm-bed"},
      {"domain", {{"size_m", {0.0036, 0.0072, 0.0027}}}},
      {"walls",
       {{"x_min", "wall"}, {"x_max", "wall"}, {"y_min", "wall"}, {"y_max", "wall"}, {"z_min", "wall"}, {"z_max", "wall"}}},
      {"particles",
       {{"count", 24},
        {"diameter_m", 0.0009},
        {"density_kg_per_m3", 1000},
        {"material", {{"kn_N_per_m", 100}, {"kt_N_per_m", 50}, {"restitution", 0.9}, {"friction", friction}}}}},
      {"packing", {{"kind", "random_fill"}, {"seed", 5}, {"fill_height_m", 0.005}, {"initial_speed_m_per_s", 0.02}}},
      {"effects", {{"gravity", true}, {"contacts", true}, {"friction", friction > 0}, {"rotation", true}, {"walls", true}}},
      {"gas",
       {{"model", "lbm"},
        {"density_kg_per_m3", 1.14},
        {"viscosity_Pa_s", 1.8e-5},
        {"inlet", {{"kind", "constant"}, {"velocity_m_per_s", 0.3}}},
        {"lbm",
         {{"cells_per_diameter", 4},
          {"collision", "trt"},
          {"expected_max_velocity_m_per_s", 0.6},
          {"pressure_split", split ? "feedback" : "none"}}}}},
      {"run", {{"duration_s", 1.0}, {"dt_fraction_of_collision_time", 0.05}}}};
}

}  // namespace bedlab::test
