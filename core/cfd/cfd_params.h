// The "gas.cfd" section of a scene: grid, void-fraction mapping, coupling step and SIMPLE
// settings of the CFD-DEM gas model. Parsed and validated here (every field named with its
// allowed range, unknown keys refused).
#pragma once
#include <array>
#include <string>

namespace bedlab {
struct Scene;
}

namespace bedlab::cfd {

struct SimpleSettings {
  double tolerance = 1e-6;         // max cell mass imbalance / (rho * A_cell * max(|U|, 1e-3 m/s))
  int max_iterations = 200;        // SIMPLE outer iterations per fluid step
  // Relaxation 0.5 / 0.8: measured fastest for fluidised Table 1 steps (8 iterations to 1e-6,
  // against 25 with the textbook 0.7 / 0.3) and stable in all tests.
  double velocity_relaxation = 0.5;  // Patankar's alpha_u
  double pressure_relaxation = 0.8;  // Patankar's alpha_p
  int momentum_sweeps = 4;         // Gauss-Seidel sweeps of each momentum equation per iteration
  // Gas condition on the x and z walls (gas.cfd.wall): full slip (the seed's), or no slip (the
  // tangential velocity 0 on the wall face, half a cell from the first velocity node).
  bool no_slip_walls = false;
};

struct CfdParams {
  double cell_size_diameters = 3.0;     // cell edge / nominal diameter (seed: 3)
  std::array<int, 3> cells{0, 0, 0};    // explicit cell counts (0: derived from cell_size_diameters)
  std::string mapping = "divided";      // void fraction: "divided" or "centre"
  // eps of a particle's drag: "centred_box", "cell_shares" or "paired_box" (particle_void_fraction.h)
  std::string particle_void_fraction = "centred_box";
  double min_void_fraction = 0.3;       // clamp (see void_fraction.h for the reason)
  double fluid_dt_s = 0;                // 0: derived (dem_substeps * DEM dt)
  int dem_substeps = 0;                 // 0: derived (largest count with fluid dt <= 1e-4 s)
  bool polydisperse_correction = false; // Beetstra's size correction (drag = beetstra only)
  std::string drag = "beetstra";        // copied from scene.gas.drag
  SimpleSettings simple;
};

// Reads scene.gas.cfd (path "gas.cfd") and scene.gas.drag. Throws InputError.
CfdParams parse_cfd_params(const Scene& scene);

// Default target of the fluid step when neither fluid_dt_s nor dem_substeps is given.
constexpr double kDefaultFluidDt_s = 1e-4;

}  // namespace bedlab::cfd
