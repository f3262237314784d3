#include "cfd/cfd_params.h"

#include <cmath>

#include "scene/fields.h"
#include "scene/scene.h"

namespace bedlab::cfd {

CfdParams parse_cfd_params(const Scene& scene) {
  CfdParams p;
  p.drag = scene.gas.drag;
  Fields f(scene.gas.cfd, "gas.cfd");
  f.doc("cell edge / nominal diameter (the seed: 3); not together with cells");
  p.cell_size_diameters = f.number("cell_size_diameters", 2.0, 6.0, 3.0);
  if (f.has("cells")) {
    if (f.has("cell_size_diameters")) f.fail("cells", "give either cells or cell_size_diameters, not both");
    f.doc("explicit cell counts [nx, ny, nz] (integers, ny >= 2); not together with cell_size_diameters");
    std::vector<double> c = f.numbers("cells", 1, 10000, 3);
    if (c.size() != 3) f.fail("cells", "must be 3 integers [nx, ny, nz]");
    for (int a = 0; a < 3; ++a) {
      if (std::floor(c[a]) != c[a]) f.fail("cells", "entry " + std::to_string(a) + " must be an integer >= 1");
      p.cells[a] = static_cast<int>(c[a]);
    }
    if (p.cells[1] < 2) f.fail("cells", "needs at least 2 cells in y (the pressure drop is extrapolated to the inlet)");
  }
  f.doc("divided: each particle's volume is split over the cells it overlaps; centre: it goes to the cell of its "
        "centre");
  p.mapping = f.choice("void_fraction_mapping", {"divided", "centre"}, std::string("divided"));
  f.doc("void fraction a particle's drag sees: centred_box (a box around the particle), cell_shares (its cells'), or "
        "paired_box (the box without the particle itself, also for its interstitial gas velocity)");
  p.particle_void_fraction =
      f.choice("particle_void_fraction", {"centred_box", "cell_shares", "paired_box"}, std::string("centred_box"));
  f.doc("lower clamp of the cell void fraction");
  p.min_void_fraction = f.number("min_void_fraction", 0.1, 0.6, 0.3);
  if (f.has("fluid_dt_s") && f.has("dem_substeps"))
    f.fail("dem_substeps", "give either fluid_dt_s or dem_substeps, not both");
  f.doc("fluid step, s, rounded to a whole number of DEM steps (0: from dem_substeps); not together with dem_substeps");
  p.fluid_dt_s = f.number("fluid_dt_s", 0, 0.01, 0.0, true);
  f.doc("DEM steps per fluid step (0: the most that keep the fluid step <= 1e-4 s)");
  p.dem_substeps = static_cast<int>(f.integer("dem_substeps", 1, 1000000, 0));
  f.doc("gas condition on the side (x) and front/rear (z) walls: free_slip (no shear, the seed's) or no_slip");
  p.simple.no_slip_walls = f.choice("wall", {"free_slip", "no_slip"}, std::string("free_slip")) == "no_slip";
  f.doc("Beetstra's size correction of the drag (gas.drag = beetstra only)");
  p.polydisperse_correction = f.boolean("polydisperse_correction", false);
  if (p.polydisperse_correction && p.drag != "beetstra")
    f.fail("polydisperse_correction", "is available for gas.drag = \"beetstra\" only (drag is \"" + p.drag + "\")");
  {
    f.doc("SIMPLE pressure-velocity iteration");
    Fields s = f.object("simple");
    s.doc("converged when the largest cell mass imbalance / (rho A_cell max(|U|, 1e-3 m/s)) is below this");
    p.simple.tolerance = s.number("tolerance", 1e-12, 1e-2, 1e-6);
    s.doc("SIMPLE outer iterations per fluid step at most");
    p.simple.max_iterations = static_cast<int>(s.integer("max_iterations", 1, 100000, 200));
    s.doc("under-relaxation of the velocity (alpha_u)");
    p.simple.velocity_relaxation = s.number("velocity_relaxation", 0, 1, 0.5, true, false);
    s.doc("under-relaxation of the pressure correction (alpha_p)");
    p.simple.pressure_relaxation = s.number("pressure_relaxation", 0, 1, 0.8, true, false);
    s.doc("Gauss-Seidel sweeps of each momentum equation per iteration");
    p.simple.momentum_sweeps = static_cast<int>(s.integer("momentum_sweeps", 1, 1000, 4));
    s.finish();
  }
  f.finish();
  return p;
}

}  // namespace bedlab::cfd
