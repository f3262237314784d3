#include "cfd/cfd_params.h"

#include <cmath>

#include "scene/fields.h"
#include "scene/scene.h"

namespace bedlab::cfd {

CfdParams parse_cfd_params(const Scene& scene) {
  CfdParams p;
  p.drag = scene.gas.drag;
  Fields f(scene.gas.cfd, "gas.cfd");
  p.cell_size_diameters = f.number("cell_size_diameters", 2.0, 6.0, 3.0);
  if (f.has("cells")) {
    if (f.has("cell_size_diameters")) f.fail("cells", "give either cells or cell_size_diameters, not both");
    std::vector<double> c = f.numbers("cells", 1, 10000, 3);
    if (c.size() != 3) f.fail("cells", "must be 3 integers [nx, ny, nz]");
    for (int a = 0; a < 3; ++a) {
      if (std::floor(c[a]) != c[a]) f.fail("cells", "entry " + std::to_string(a) + " must be an integer >= 1");
      p.cells[a] = static_cast<int>(c[a]);
    }
    if (p.cells[1] < 2) f.fail("cells", "needs at least 2 cells in y (the pressure drop is extrapolated to the inlet)");
  }
  p.mapping = f.choice("void_fraction_mapping", {"divided", "centre"}, std::string("divided"));
  p.particle_void_fraction =
      f.choice("particle_void_fraction", {"centred_box", "cell_shares"}, std::string("centred_box"));
  p.min_void_fraction = f.number("min_void_fraction", 0.1, 0.6, 0.3);
  if (f.has("fluid_dt_s") && f.has("dem_substeps"))
    f.fail("dem_substeps", "give either fluid_dt_s or dem_substeps, not both");
  p.fluid_dt_s = f.number("fluid_dt_s", 0, 0.01, 0.0, true);
  p.dem_substeps = static_cast<int>(f.integer("dem_substeps", 1, 1000000, 0));
  p.polydisperse_correction = f.boolean("polydisperse_correction", false);
  if (p.polydisperse_correction && p.drag != "beetstra")
    f.fail("polydisperse_correction", "is available for gas.drag = \"beetstra\" only (drag is \"" + p.drag + "\")");
  {
    Fields s = f.object("simple");
    p.simple.tolerance = s.number("tolerance", 1e-12, 1e-2, 1e-6);
    p.simple.max_iterations = static_cast<int>(s.integer("max_iterations", 1, 100000, 200));
    p.simple.velocity_relaxation = s.number("velocity_relaxation", 0, 1, 0.5, true, false);
    p.simple.pressure_relaxation = s.number("pressure_relaxation", 0, 1, 0.8, true, false);
    p.simple.momentum_sweeps = static_cast<int>(s.integer("momentum_sweeps", 1, 1000, 4));
    s.finish();
  }
  f.finish();
  return p;
}

}  // namespace bedlab::cfd
